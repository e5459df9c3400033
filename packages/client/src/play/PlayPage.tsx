import type { DecodedClip } from '@crowdanim/core/clip';
import { base64ToBytes, buildGround, groundHeightAt, parseExperimentConfig, resolveExperiment, TERRAIN_KINDS, terrainSchema, type Ground, type Terrain, type TerrainKind } from '@crowdanim/core/schema';
import { useEffect, useRef, useState, type PointerEvent as ReactPointerEvent } from 'react';
import { ApiError, getGenomeBytes, getSolution } from '../api/client';
import { drawScene, fitCanvas, observeSize, type Draw2D, type FrameView } from '../clip/render';
import { makeScene, type Scene } from '../clip/scene';
import { pushArrow } from '../clip/world';
import { Link } from '../router';
import { readJson, STORAGE_KEYS } from '../storage';
import { z } from 'zod';
import { bodyAt, dragImpulse } from './view';
import { fromPlayWorkerSchema, type PlayStatus, type ToPlayWorker } from './protocol';
import { statusText, tallyText } from './view';

/** How long (s) a push's arrow stays drawn at the body after the drag. */
const ARROW_SHOW_S = 0.6;
const SLOW_RATE = 0.25;
const PUSH_COLOUR = '#d9480f';

interface Loaded {
  config: unknown;
  genome: Uint8Array;
  scene: Scene;
  /** The config's first scenario's terrain: the clip's ground. */
  clipTerrain: Terrain;
}

interface Frame {
  poses: Float32Array;
  boxes: Float32Array;
  status: PlayStatus;
  stepsPerSecond: number;
  replayMatches: boolean | undefined;
}

/** `/play/studio`: the studio's last run (crowdanim.studio.run), its best, unpublished. */
export const STUDIO_PLAY_ID = 'studio';
const storedBestSchema = z.object({
  checkpoint: z.object({ config: z.unknown(), hallOfFame: z.array(z.object({ genome: z.string() })) }).nullable(),
  summary: z.object({ config: z.unknown(), best: z.object({ genome: z.string() }).nullable() }).optional(),
});

/** The studio's best, from the page's storage: its config and genome, or why there is none. */
function studioBest(): { config: unknown; genome: Uint8Array } {
  const stored = storedBestSchema.safeParse(readJson(STORAGE_KEYS.studioRun));
  if (!stored.success) throw new Error('The studio has no run in this browser yet: start one in the studio, then press Play live there.');
  const { checkpoint, summary } = stored.data;
  const genome = checkpoint?.hallOfFame[0]?.genome ?? summary?.best?.genome;
  const config = checkpoint?.config ?? summary?.config;
  if (genome === undefined || config === undefined) throw new Error("The studio's run has no best yet: let it finish a generation first.");
  return { config, genome: base64ToBytes(genome) };
}

async function load(id: string, signal: AbortSignal): Promise<Loaded> {
  const [detail, genome] = id === STUDIO_PLAY_ID ? (() => {
    const best = studioBest();
    return [{ config: best.config }, best.genome] as const;
  })() : await Promise.all([getSolution(id, signal), getGenomeBytes(id, signal)]);
  const config = parseExperimentConfig(detail.config);
  const { skeleton } = resolveExperiment(config);
  const clipTerrain = config.scenarios?.[0]?.terrain ?? { kind: 'flat' };
  // One frame, the spawn pose, refreshed from the worker's poses: the players' renderer draws it.
  const spawn = skeleton.bodies.map((b): [number, number, number] => [b.position.x, b.position.y, 0]);
  const clip: DecodedClip = { version: 2, skeleton: skeleton.id, fps: 60, bodyNames: skeleton.bodies.map((b) => b.name), frames: [spawn] };
  return { config: detail.config, genome, scene: makeScene(clip, skeleton), clipTerrain };
}

function groundOf(terrain: Terrain): Ground | undefined {
  return terrain.kind === 'flat' ? undefined : buildGround(terrain);
}

/** A line with a head at (x1, y1), in canvas pixels. */
function drawArrow(ctx: Draw2D, x0: number, y0: number, x1: number, y1: number): void {
  const angle = Math.atan2(y1 - y0, x1 - x0);
  const head = 10;
  ctx.save();
  ctx.strokeStyle = PUSH_COLOUR;
  ctx.fillStyle = PUSH_COLOUR;
  ctx.lineWidth = 3;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x1, y1);
  ctx.lineTo(x1 - head * Math.cos(angle - 0.45), y1 - head * Math.sin(angle - 0.45));
  ctx.lineTo(x1 - head * Math.cos(angle + 0.45), y1 - head * Math.sin(angle + 0.45));
  ctx.closePath();
  ctx.fill();
  ctx.restore();
}

/**
 * /play/:id: the solution's controller running live in a worker (core's
 * LiveEpisode at 60 Hz), drawn by the players' renderer. Dragging on a body
 * pushes it along the drag; boxes, reset, replay, slow motion and the ground
 * are buttons.
 */
export default function PlayPage({ id }: { id: string }) {
  const [loaded, setLoaded] = useState<Loaded | null>(null);
  const [error, setError] = useState<string | null>(null);
  const [status, setStatus] = useState<PlayStatus | null>(null);
  const [replay, setReplay] = useState<{ replaying: boolean; matches: boolean | undefined; events: number }>({ replaying: false, matches: undefined, events: 0 });
  const [slow, setSlow] = useState(false);
  const [paused, setPaused] = useState(false);
  const [ground, setGround] = useState<'clip' | TerrainKind>('clip');
  const [lastPush, setLastPush] = useState<string>('');
  const canvasRef = useRef<HTMLCanvasElement>(null);
  const workerRef = useRef<Worker | null>(null);
  const frameRef = useRef<Frame | null>(null);
  const viewRef = useRef<FrameView | null>(null);
  const sizeRef = useRef({ width: 640, height: 320 });
  const groundRef = useRef<Ground | undefined>(undefined);
  const baseRef = useRef(0);
  /** A drag in canvas CSS pixels (the camera follows the character, so world points under a still pointer move). */
  const dragRef = useRef<{ pointer: number; body: number; x0: number; y0: number; x1: number; y1: number } | null>(null);
  const shownRef = useRef<{ body: number; x: number; y: number; until: number } | null>(null);
  const statusKey = useRef('');

  useEffect(() => {
    const abort = new AbortController();
    setLoaded(null);
    setError(null);
    load(id, abort.signal)
      .then(setLoaded)
      .catch((e: unknown) => {
        if (abort.signal.aborted) return;
        setError(e instanceof ApiError ? e.summary : e instanceof Error ? e.message : String(e));
      });
    return () => abort.abort();
  }, [id]);

  const send = (message: ToPlayWorker) => workerRef.current?.postMessage(message);

  // The worker: started once the solution is here, and again (a new run) when the ground changes.
  useEffect(() => {
    if (!loaded) return;
    const worker = new Worker(new URL('./play-worker.ts', import.meta.url), { type: 'module', name: 'crowdanim-play' });
    workerRef.current = worker;
    worker.onmessage = (event: MessageEvent<unknown>) => {
      const parsed = fromPlayWorkerSchema.safeParse(event.data);
      if (!parsed.success) return;
      const message = parsed.data;
      if (message.type === 'error') setError(message.message);
      else if (message.type === 'started') {
        setReplay({ replaying: message.replaying, matches: message.replaying ? true : undefined, events: message.events });
        shownRef.current = null;
        if (!message.replaying) setLastPush('');
      } else {
        frameRef.current = { poses: message.poses, boxes: message.boxes, status: message.status, stepsPerSecond: message.stepsPerSecond, replayMatches: message.replayMatches };
        // React state only when the words change, not 60 times a second.
        const key = `${statusText(message.status)}|${tallyText(message.status)}|${message.replayMatches}`;
        if (key !== statusKey.current) {
          statusKey.current = key;
          setStatus(message.status);
          if (message.replayMatches !== undefined) setReplay((r) => ({ ...r, matches: message.replayMatches }));
        }
      }
    };
    return () => {
      worker.terminate();
      workerRef.current = null;
    };
  }, [loaded]);

  useEffect(() => {
    if (!loaded || !workerRef.current) return;
    const terrain = ground === 'clip' ? loaded.clipTerrain : terrainSchema.parse({ kind: ground });
    groundRef.current = groundOf(terrain);
    const scene = loaded.scene;
    if (groundRef.current) scene.world = { terrain: terrain.kind, ground: groundRef.current, pushes: [], base: new Float32Array(1) };
    else delete scene.world;
    frameRef.current = null;
    statusKey.current = '';
    workerRef.current.postMessage({ type: 'start', config: loaded.config, genome: loaded.genome, ...(ground === 'clip' ? {} : { terrain }) } satisfies ToPlayWorker);
  }, [loaded, ground]);

  useEffect(() => send({ type: 'speed', rate: slow ? SLOW_RATE : 1 }), [slow, loaded]);
  useEffect(() => send({ type: 'pause', paused }), [paused, loaded]);

  // Drawing: every animation frame, the latest poses the worker sent.
  useEffect(() => {
    if (!loaded) return;
    const canvas = canvasRef.current;
    if (!canvas) return;
    const stopSize = observeSize(canvas, sizeRef.current, (next) => {
      sizeRef.current = next;
    });
    const scene = loaded.scene;
    let handle = 0;
    let last = performance.now();
    const draw = (now: number) => {
      handle = requestAnimationFrame(draw);
      const frame = frameRef.current;
      const dt = Math.min(0.1, (now - last) / 1000);
      last = now;
      if (!frame) return;
      const { width, height } = sizeRef.current;
      const ctx = fitCanvas(canvas, width, height);
      if (!ctx) return;
      const poses = frame.poses;
      const tuples = scene.clip.frames[0]!;
      for (let b = 0; b < tuples.length; b++) tuples[b] = [poses[b * 3]!, poses[b * 3 + 1]!, poses[b * 3 + 2]!];
      const pelvisX = poses[scene.pelvis * 3]!;
      if (scene.world && groundRef.current) {
        // The camera's height eases towards the ground under the character.
        baseRef.current += (groundHeightAt(groundRef.current, pelvisX) - baseRef.current) * Math.min(1, dt / 0.4);
        scene.world.base[0] = baseRef.current;
      }
      const view = drawScene(ctx, width, height, scene, 0);
      viewRef.current = view;
      const toX = (x: number) => view.originX + x * view.scale;
      const toY = (y: number) => view.originY - y * view.scale;
      // Boxes.
      const boxes = frame.boxes;
      for (let i = 0; i < boxes.length; i += 4) {
        const size = boxes[i + 3]! * view.scale;
        ctx.save();
        ctx.translate(toX(boxes[i]!), toY(boxes[i + 1]!));
        ctx.rotate(-boxes[i + 2]!);
        ctx.fillStyle = '#c9a66b';
        ctx.strokeStyle = '#6b5d48';
        ctx.lineWidth = 1.5;
        ctx.fillRect(-size / 2, -size / 2, size, size);
        ctx.strokeRect(-size / 2, -size / 2, size, size);
        ctx.restore();
      }
      let arrows = 0;
      const drag = dragRef.current;
      if (drag) {
        drawArrow(ctx, drag.x0, drag.y0, drag.x1, drag.y1);
        arrows++;
      }
      const shown = shownRef.current;
      if (shown && now / 1000 < shown.until) {
        const body = scene.bodies[shown.body];
        const reach = body ? Math.min(body.width, body.height) / 2 : 0;
        const arrow = pushArrow(shown.x, shown.y, poses[shown.body * 3]!, poses[shown.body * 3 + 1]!, reach);
        if (arrow) {
          drawArrow(ctx, toX(arrow.tailX), toY(arrow.tailY), toX(arrow.tipX), toY(arrow.tipY));
          arrows++;
        }
      }
      // For tests and tools: where the pelvis is drawn (CSS px), and how many push arrows are on screen.
      const pelvisAt = `${Math.round(toX(pelvisX))} ${Math.round(toY(poses[scene.pelvis * 3 + 1]!))}`;
      if (canvas.dataset.pelvis !== pelvisAt) canvas.dataset.pelvis = pelvisAt;
      if (canvas.dataset.arrows !== String(arrows)) canvas.dataset.arrows = String(arrows);
      const step = String(frame.status.step);
      canvas.dataset.step = step;
      canvas.dataset.stepsPerSecond = String(frame.stepsPerSecond);
    };
    handle = requestAnimationFrame(draw);
    return () => {
      cancelAnimationFrame(handle);
      stopSize();
    };
  }, [loaded]);

  const onCanvas = (event: ReactPointerEvent<HTMLCanvasElement>): { x: number; y: number } => {
    const rect = event.currentTarget.getBoundingClientRect();
    return { x: event.clientX - rect.left, y: event.clientY - rect.top };
  };

  const onPointerDown = (event: ReactPointerEvent<HTMLCanvasElement>) => {
    const frame = frameRef.current;
    const view = viewRef.current;
    if (!frame || !view || !loaded) return;
    const at = onCanvas(event);
    const body = bodyAt(loaded.scene.bodies, loaded.scene.paintOrder, frame.poses, (at.x - view.originX) / view.scale, (view.originY - at.y) / view.scale);
    if (body < 0) return;
    event.preventDefault();
    event.currentTarget.setPointerCapture(event.pointerId);
    dragRef.current = { pointer: event.pointerId, body, x0: at.x, y0: at.y, x1: at.x, y1: at.y };
  };
  const onPointerMove = (event: ReactPointerEvent<HTMLCanvasElement>) => {
    const drag = dragRef.current;
    if (!drag || drag.pointer !== event.pointerId) return;
    const at = onCanvas(event);
    drag.x1 = at.x;
    drag.y1 = at.y;
  };
  const onPointerUp = (event: ReactPointerEvent<HTMLCanvasElement>) => {
    const drag = dragRef.current;
    if (!drag || drag.pointer !== event.pointerId) return;
    dragRef.current = null;
    const at = onCanvas(event);
    const scale = viewRef.current?.scale ?? 1;
    // Pixels to metres at the drawn scale; canvas y points down.
    const impulse = dragImpulse((at.x - drag.x0) / scale, -(at.y - drag.y0) / scale);
    if (!impulse) return;
    send({ type: 'push', body: drag.body, x: impulse.x, y: impulse.y });
    shownRef.current = { body: drag.body, x: impulse.x, y: impulse.y, until: performance.now() / 1000 + ARROW_SHOW_S };
    const name = loaded?.scene.bodies[drag.body]?.name ?? 'a body';
    setLastPush(`Pushed ${name} with ${Math.hypot(impulse.x, impulse.y).toFixed(0)} N·s ${impulse.x >= 0 ? 'forward' : 'backward'}`);
  };
  const onPointerCancel = () => {
    dragRef.current = null;
  };

  const subject = id === STUDIO_PLAY_ID ? "the studio's best" : `solution ${id}`;
  const back = id === STUDIO_PLAY_ID ? '/studio' : `/solutions/${id}`;
  if (error) {
    return (
      <section className="page">
        <h1>Play {subject}</h1>
        <p className="error" role="alert">
          {error}
        </p>
        <p>
          Back to the <Link to={back}>{id === STUDIO_PLAY_ID ? 'studio' : 'solution'}</Link>.
        </p>
      </section>
    );
  }

  const words = status ? statusText(status) : 'Loading the controller…';
  const tally = status ? tallyText(status) : '';
  const clipGround = loaded ? `The clip's (${loaded.clipTerrain.kind})` : "The clip's";
  return (
    <section className="page play-page" aria-labelledby="play-title">
      <h1 id="play-title">Play {subject} live</h1>
      <p className="muted">
        Its controller runs here in real time (60 steps a second, in a worker). Drag on a body to push it; the arrow shows the push. <Link to={back}>Back to the {id === STUDIO_PLAY_ID ? 'studio' : 'solution'}</Link>.
      </p>
      <div className="play-stage">
        <canvas
          ref={canvasRef}
          className="player-canvas play-canvas"
          role="img"
          aria-label={`Live character of ${subject}: drag a body to push it`}
          onPointerDown={onPointerDown}
          onPointerMove={onPointerMove}
          onPointerUp={onPointerUp}
          onPointerCancel={onPointerCancel}
        />
      </div>
      <div className="play-info">
        <p role="status" aria-label="What happened" className="play-status">
          {words}
        </p>
        <p aria-label="Pushes survived">{tally}</p>
        <p aria-live="polite" aria-label="Last push">
          {lastPush}
        </p>
        {replay.replaying && <p aria-label="Replay">{replay.matches === false ? 'Replay differs from the recorded run' : `Replaying the recorded session (${replay.events} events): identical so far`}</p>}
      </div>
      <div className="toolbar play-controls" role="toolbar" aria-label="Play controls">
        <button type="button" onClick={() => send({ type: 'reset' })} disabled={!loaded}>
          Reset
        </button>
        <button type="button" onClick={() => send({ type: 'replay' })} disabled={!loaded}>
          Replay session
        </button>
        <button type="button" aria-pressed={slow} onClick={() => setSlow((s) => !s)} disabled={!loaded}>
          Slow motion
        </button>
        <button type="button" aria-pressed={paused} onClick={() => setPaused((p) => !p)} disabled={!loaded}>
          Pause
        </button>
        <button type="button" onClick={() => send({ type: 'box', where: 'on' })} disabled={!loaded}>
          Drop a box on it
        </button>
        <button type="button" onClick={() => send({ type: 'box', where: 'ahead' })} disabled={!loaded}>
          Box in its way
        </button>
        <label>
          Ground{' '}
          <select value={ground} onChange={(e) => setGround(e.currentTarget.value as 'clip' | TerrainKind)} disabled={!loaded}>
            <option value="clip">{clipGround}</option>
            {TERRAIN_KINDS.map((kind) => (
              <option key={kind} value={kind}>
                {kind}
              </option>
            ))}
          </select>
        </label>
      </div>
    </section>
  );
}
