import { useEffect, useId, useMemo, useRef, useState } from 'react';
import type { Scene } from '../clip/scene';
import { plural } from '../text/plural';
import { ExportCancelled, startExport, type RunningExport } from './exporter';
import type { ExportFile } from './job';
import {
  EXPORT_FORMATS,
  FORMAT_DEFAULTS,
  FORMAT_LABELS,
  FRAME_RATES,
  MAX_HEIGHT,
  MAX_PLAYS,
  MAX_TRAIL,
  MAX_WIDTH,
  MIN_SIDE,
  planExport,
  SIZE_PRESETS,
  type ExportFormat,
  type ExportOptions,
  type PlanResult,
} from './plan';
import { webmSupport } from './webm';

/**
 * The solution page's "Export" section: format, size, frame rate,
 * background, loop, trail (and the sprite sheet's columns, the poster's
 * time), the plan's summary or why it is refused (before any work), Export,
 * a progress bar, and the files as download links.
 */

interface Draft {
  format: ExportFormat;
  /** "480x270" or "custom". */
  size: string;
  width: string;
  height: string;
  fps: string;
  background: 'sky' | 'transparent';
  loop: 'forever' | 'count';
  plays: string;
  trail: string;
  columns: string;
  posterTime: string;
}

const sizeKey = (w: number, h: number) => `${w}x${h}`;

function draftFor(format: ExportFormat, previous?: Draft): Draft {
  const { width, height, fps } = FORMAT_DEFAULTS[format];
  const pngOnly = format === 'sprites' || format === 'poster';
  return {
    loop: 'forever',
    plays: '2',
    trail: '0',
    columns: '',
    posterTime: '',
    ...previous,
    format,
    size: sizeKey(width, height),
    width: String(width),
    height: String(height),
    fps: String(fps),
    background: pngOnly ? (previous?.background ?? 'sky') : 'sky',
  };
}

const wholeIn = (text: string, min: number, max: number): number | null => {
  if (!/^\s*\d+\s*$/.test(text)) return null;
  const n = Number(text);
  return n >= min && n <= max ? n : null;
};

/** The draft as export options, or the first field that is wrong and why. */
function draftOptions(draft: Draft): { options: ExportOptions } | { message: string } {
  let width: number | null;
  let height: number | null;
  if (draft.size === 'custom') {
    width = wholeIn(draft.width, MIN_SIDE, MAX_WIDTH);
    if (width === null) return { message: `Width: a whole number of pixels from ${MIN_SIDE} to ${MAX_WIDTH}.` };
    height = wholeIn(draft.height, MIN_SIDE, MAX_HEIGHT);
    if (height === null) return { message: `Height: a whole number of pixels from ${MIN_SIDE} to ${MAX_HEIGHT}.` };
  } else {
    [width, height] = draft.size.split('x').map(Number) as [number, number];
  }
  const plays = draft.loop === 'forever' ? 0 : wholeIn(draft.plays, 1, MAX_PLAYS);
  if (plays === null) return { message: `Plays: a whole number from 1 to ${MAX_PLAYS}.` };
  const trail = wholeIn(draft.trail, 0, MAX_TRAIL);
  if (trail === null) return { message: `Trail: a whole number of earlier poses from 0 to ${MAX_TRAIL}.` };
  let columns: number | null = null;
  if (draft.format === 'sprites' && draft.columns.trim() !== '') {
    columns = wholeIn(draft.columns, 1, 10_000);
    if (columns === null) return { message: 'Columns: a whole number from 1, or blank for about square.' };
  }
  let posterTime: number | null = null;
  if (draft.format === 'poster' && draft.posterTime.trim() !== '') {
    posterTime = Number(draft.posterTime);
    if (!Number.isFinite(posterTime) || posterTime < 0) return { message: 'Frame at: seconds from 0, or blank for a third of the way in.' };
  }
  return {
    options: { format: draft.format, width, height, fps: Number(draft.fps), background: draft.background, plays, trail, columns, posterTime },
  };
}

const formatBytes = (n: number) => (n >= 1024 * 1024 ? `${(n / 1024 / 1024).toFixed(1)} MB` : `${Math.max(1, Math.round(n / 1024))} kB`);

function describePlan(result: PlanResult): string {
  if (!result.ok) return result.message;
  const { plan } = result;
  const { width, height, fps, format } = plan.options;
  if (format === 'poster') return `One frame of ${width} × ${height} (clip frame ${plan.frames[0]!.source}, t = ${plan.frames[0]!.time} s).`;
  const base = `${plural(plan.frames.length, 'frame')} of ${width} × ${height} at ${fps} fps (${Number(plan.duration.toFixed(2))} s)`;
  if (format === 'sprites' && plan.sheet) return `${base} on a ${plan.sheet.columns} × ${plan.sheet.rows} sheet of ${plan.sheet.width} × ${plan.sheet.height} px.`;
  if (format === 'webm') return `${base}; recording takes as long as the clip: keep this tab in front.`;
  return `${base}.`;
}

type Status =
  | { phase: 'idle' }
  | { phase: 'running'; done: number; total: number }
  | { phase: 'done'; files: (ExportFile & { url: string })[]; seconds: number }
  | { phase: 'failed'; message: string };

export function ExportPanel({ scene, solution }: { scene: Scene | null; solution: number }) {
  const id = useId();
  const [draft, setDraft] = useState<Draft>(() => draftFor('gif'));
  const [status, setStatus] = useState<Status>({ phase: 'idle' });
  const running = useRef<RunningExport | null>(null);
  const urls = useRef<string[]>([]);
  const webm = useMemo(() => webmSupport(), []);

  const revoke = () => {
    for (const url of urls.current) URL.revokeObjectURL(url);
    urls.current = [];
  };
  // Leaving the page stops an export and frees its files (the solution page keys the panel by solution).
  useEffect(
    () => () => {
      running.current?.cancel();
      running.current = null;
      revoke();
    },
    [],
  );

  const parsed = useMemo(() => draftOptions(draft), [draft]);
  const result: PlanResult | null = useMemo(() => {
    if ('message' in parsed) return { ok: false, message: parsed.message };
    return scene ? planExport({ frameCount: scene.clip.frames.length, fps: scene.clip.fps }, parsed.options) : null;
  }, [parsed, scene]);

  const set = (patch: Partial<Draft>) => setDraft((d) => ({ ...d, ...patch }));
  const busy = status.phase === 'running';
  const webmMissing = draft.format === 'webm' && !('type' in webm);

  const run = async () => {
    if (!scene || !result?.ok || busy || webmMissing) return;
    running.current?.cancel();
    revoke();
    const started = performance.now();
    const job = startExport(scene, result.plan, solution, (done, total) => setStatus({ phase: 'running', done, total }));
    running.current = job;
    setStatus({ phase: 'running', done: 0, total: result.plan.frames.length });
    try {
      const files = await job.done;
      if (running.current !== job) return;
      const withUrls = files.map((file) => ({ ...file, url: URL.createObjectURL(file.blob) }));
      urls.current = withUrls.map((f) => f.url);
      setStatus({ phase: 'done', files: withUrls, seconds: (performance.now() - started) / 1000 });
    } catch (error) {
      if (running.current !== job) return;
      setStatus(error instanceof ExportCancelled ? { phase: 'idle' } : { phase: 'failed', message: error instanceof Error ? error.message : String(error) });
    } finally {
      if (running.current === job) running.current = null;
    }
  };

  const cancel = () => {
    const job = running.current;
    running.current = null;
    job?.cancel();
    setStatus({ phase: 'idle' });
  };

  const pngOnly = draft.format === 'sprites' || draft.format === 'poster';
  const rates = FRAME_RATES.filter((r) => !scene || r <= scene.clip.fps);
  const field = (name: string) => `${id}-${name}`;

  return (
    <section className="export" aria-labelledby={field('title')}>
      <h2 id={field('title')}>Export</h2>
      <p className="hint">
        Drawn as the player draws it, in your browser, off the page&apos;s thread: an animated GIF, a WebM video, a PNG sprite sheet with its JSON frame
        table, or one PNG frame.
      </p>
      <div className="export-options">
        <div className="field">
          <label htmlFor={field('format')}>Format</label>
          <select id={field('format')} value={draft.format} disabled={busy} onChange={(e) => {
              const format = e.currentTarget.value as ExportFormat;
              setDraft((d) => draftFor(format, d));
            }}>
            {EXPORT_FORMATS.filter((f) => f !== 'webm' || 'type' in webm).map((f) => (
              <option key={f} value={f}>
                {FORMAT_LABELS[f]}
              </option>
            ))}
          </select>
          {'reason' in webm ? <span className="hint">No WebM here: {webm.reason}.</span> : null}
        </div>
        <div className="field">
          <label htmlFor={field('size')}>Size</label>
          <select id={field('size')} value={draft.size} disabled={busy} onChange={(e) => set({ size: e.currentTarget.value })}>
            {SIZE_PRESETS.map((p) => (
              <option key={sizeKey(p.width, p.height)} value={sizeKey(p.width, p.height)}>
                {p.width} × {p.height}
              </option>
            ))}
            <option value="custom">Custom…</option>
          </select>
        </div>
        {draft.size === 'custom' ? (
          <>
            <div className="field">
              <label htmlFor={field('width')}>Width (px)</label>
              <input id={field('width')} type="number" inputMode="numeric" min={MIN_SIDE} max={MAX_WIDTH} step={1} value={draft.width} disabled={busy} onChange={(e) => set({ width: e.currentTarget.value })} />
            </div>
            <div className="field">
              <label htmlFor={field('height')}>Height (px)</label>
              <input id={field('height')} type="number" inputMode="numeric" min={MIN_SIDE} max={MAX_HEIGHT} step={1} value={draft.height} disabled={busy} onChange={(e) => set({ height: e.currentTarget.value })} />
            </div>
          </>
        ) : null}
        {draft.format !== 'poster' ? (
          <div className="field">
            <label htmlFor={field('fps')}>Frame rate</label>
            <select id={field('fps')} value={draft.fps} disabled={busy} onChange={(e) => set({ fps: e.currentTarget.value })}>
              {rates.map((r) => (
                <option key={r} value={String(r)}>
                  {r} fps
                </option>
              ))}
            </select>
          </div>
        ) : (
          <div className="field">
            <label htmlFor={field('poster-time')}>Frame at (s)</label>
            <input id={field('poster-time')} type="number" min={0} step={0.1} placeholder="a third of the way" value={draft.posterTime} disabled={busy} onChange={(e) => set({ posterTime: e.currentTarget.value })} />
          </div>
        )}
        <div className="field">
          <label htmlFor={field('background')}>Background</label>
          <select id={field('background')} value={draft.background} disabled={busy} onChange={(e) => set({ background: e.currentTarget.value as Draft['background'] })}>
            <option value="sky">Sky (as the player)</option>
            {pngOnly ? <option value="transparent">Transparent</option> : null}
          </select>
        </div>
        {draft.format === 'gif' ? (
          <>
            <div className="field">
              <label htmlFor={field('loop')}>Loop</label>
              <select id={field('loop')} value={draft.loop} disabled={busy} onChange={(e) => set({ loop: e.currentTarget.value as Draft['loop'] })}>
                <option value="forever">Forever</option>
                <option value="count">A number of times</option>
              </select>
            </div>
            {draft.loop === 'count' ? (
              <div className="field">
                <label htmlFor={field('plays')}>Plays</label>
                <input id={field('plays')} type="number" min={1} max={MAX_PLAYS} step={1} value={draft.plays} disabled={busy} onChange={(e) => set({ plays: e.currentTarget.value })} />
              </div>
            ) : null}
          </>
        ) : null}
        {draft.format === 'sprites' ? (
          <div className="field">
            <label htmlFor={field('columns')}>Columns</label>
            <input id={field('columns')} type="number" min={1} step={1} placeholder="about square" value={draft.columns} disabled={busy} onChange={(e) => set({ columns: e.currentTarget.value })} />
          </div>
        ) : null}
        <div className="field">
          <label htmlFor={field('trail')}>Trail (earlier poses)</label>
          <input id={field('trail')} type="number" min={0} max={MAX_TRAIL} step={1} value={draft.trail} disabled={busy} onChange={(e) => set({ trail: e.currentTarget.value })} />
        </div>
      </div>
      {result ? (
        result.ok ? (
          <p className="export-plan" aria-label="Export plan">
            {describePlan(result)}
          </p>
        ) : (
          <p className="error" role="alert" aria-label="Export refused">
            {result.message}
          </p>
        )
      ) : null}
      <div className="actions">
        <button type="button" className="primary" onClick={() => void run()} disabled={!scene || !result?.ok || busy || webmMissing}>
          Export
        </button>
        {busy ? (
          <button type="button" onClick={cancel}>
            Cancel
          </button>
        ) : null}
      </div>
      {status.phase === 'running' ? (
        <div className="export-progress">
          <progress aria-label="Export progress" max={Math.max(1, status.total)} value={status.done} />
          <span aria-hidden="true">
            {status.done} / {status.total} frames
          </span>
        </div>
      ) : null}
      <div role="status" aria-label="Export status" className="export-status">
        {status.phase === 'done' ? `Exported ${status.files.map((f) => `${f.name} (${formatBytes(f.blob.size)})`).join(' and ')} in ${status.seconds.toFixed(1)} s.` : null}
        {status.phase === 'failed' ? `Export failed: ${status.message}` : null}
      </div>
      {status.phase === 'done' ? (
        <>
          <ul className="inline-list export-files" aria-label="Exported files">
            {status.files.map((file) => (
              <li key={file.name}>
                <a className="button" href={file.url} download={file.name}>
                  Download {file.name}
                </a>
              </li>
            ))}
          </ul>
          {status.files.length === 1 && status.files[0]!.type.startsWith('image/') ? (
            <img className="export-preview" src={status.files[0]!.url} alt={`The exported ${status.files[0]!.name}`} />
          ) : null}
        </>
      ) : null}
    </section>
  );
}

export default ExportPanel;
