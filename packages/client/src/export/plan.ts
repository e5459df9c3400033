import { z } from 'zod';

/**
 * What an export of a clip is: its format and options (zod-checked, they
 * cross to the export worker), and the plan made of them before any work
 * is done: which clip frame each output frame shows and when, the sprite
 * sheet's layout, and the refusal of an export beyond the caps. Pure, so it
 * is tested without a canvas.
 */

export const EXPORT_FORMATS = ['gif', 'webm', 'sprites', 'poster'] as const;
export type ExportFormat = (typeof EXPORT_FORMATS)[number];

export const FORMAT_LABELS: Record<ExportFormat, string> = {
  gif: 'Animated GIF',
  webm: 'WebM video',
  sprites: 'PNG sprite sheet + JSON',
  poster: 'PNG poster frame',
};

/** Size bounds of one frame (px). */
export const MIN_SIDE = 32;
export const MAX_WIDTH = 1920;
export const MAX_HEIGHT = 1080;

export const SIZE_PRESETS = [
  { width: 240, height: 135 },
  { width: 320, height: 180 },
  { width: 480, height: 270 },
  { width: 640, height: 360 },
  { width: 960, height: 540 },
  { width: 1200, height: 630 },
  { width: 1280, height: 720 },
  { width: 1920, height: 1080 },
] as const;

/** The frame rates offered (those up to the clip's own; clips are recorded at 30). */
export const FRAME_RATES = [10, 15, 30] as const;

/**
 * The cap on an export's work: frames × width × height. 100 million pixels
 * is 10 s at 15 fps of 960 × 540, or at 10 fps of 1280 × 720 (about 400 MB of
 * pixels drawn and read back one frame at a time, a few tens of seconds of
 * GIF quantisation); beyond it an export is refused before it starts.
 */
export const MAX_EXPORT_PIXELS = 100_000_000;
/** A sprite sheet is one image: at most this many pixels (4096², 64 MB as RGBA) and this long a side. */
export const MAX_SHEET_PIXELS = 4096 * 4096;
export const MAX_SHEET_SIDE = 8192;
/** Onion-skin poses at most. */
export const MAX_TRAIL = 8;
/** GIF: plays at most (0 = forever). */
export const MAX_PLAYS = 100;

export const exportOptionsSchema = z.object({
  format: z.enum(EXPORT_FORMATS),
  width: z.number().int().min(MIN_SIDE).max(MAX_WIDTH),
  height: z.number().int().min(MIN_SIDE).max(MAX_HEIGHT),
  /** Output frames per second (at most the clip's). */
  fps: z.number().int().min(1).max(60),
  /** 'transparent' only for the PNG formats (sprites, poster). */
  background: z.enum(['sky', 'transparent']),
  /** GIF: how many times it plays; 0 = forever. */
  plays: z.number().int().min(0).max(MAX_PLAYS),
  /** Onion skin: how many earlier poses (one output frame apart) are drawn faded behind each frame. */
  trail: z.number().int().min(0).max(MAX_TRAIL),
  /** Sprite sheet columns; null = about square. */
  columns: z.number().int().min(1).max(10_000).nullable(),
  /** Poster: the time (s) of the frame; null = a third of the way in (as the server's poster.png). */
  posterTime: z.number().min(0).nullable(),
});
export type ExportOptions = z.infer<typeof exportOptionsSchema>;

export const DEFAULT_OPTIONS: ExportOptions = {
  format: 'gif',
  width: 480,
  height: 270,
  fps: 15,
  background: 'sky',
  plays: 0,
  trail: 0,
  columns: null,
  posterTime: null,
};

/**
 * What choosing a format sets (the rest of the options stay): sizes and
 * rates that make a 10 s clip an export of sensible weight in that format
 * (a sprite sheet of 100 frames of 240 × 135 is 1920 × 1755 px; a poster
 * the size of a link preview).
 */
export const FORMAT_DEFAULTS: Record<ExportFormat, Pick<ExportOptions, 'width' | 'height' | 'fps'>> = {
  gif: { width: 480, height: 270, fps: 15 },
  webm: { width: 640, height: 360, fps: 30 },
  sprites: { width: 240, height: 135, fps: 10 },
  poster: { width: 1200, height: 630, fps: 30 },
};

/** One output frame: its index, the clip frame it shows, its time (s), the clip frames of its trail (oldest first). */
export interface PlannedFrame {
  index: number;
  source: number;
  time: number;
  trail: number[];
}

/** A frame's cell on a sprite sheet (px). */
export interface SpriteCell {
  index: number;
  x: number;
  y: number;
  w: number;
  h: number;
  time: number;
}

export interface SpriteLayout {
  columns: number;
  rows: number;
  width: number;
  height: number;
  cells: SpriteCell[];
}

export interface ExportPlan {
  options: ExportOptions;
  frames: PlannedFrame[];
  /** Output seconds (frames / fps; 0 for a poster). */
  duration: number;
  /** frames × width × height. */
  pixels: number;
  /** Sprite sheets only. */
  sheet?: SpriteLayout;
}

export type PlanResult = { ok: true; plan: ExportPlan } | { ok: false; message: string };

/** The clip as far as planning goes. */
export interface ClipTiming {
  frameCount: number;
  fps: number;
}

/** A time in seconds rounded to the microsecond (so 3 / 10 is 0.3, not 0.30000000000000004). */
const seconds = (t: number) => Math.round(t * 1e6) / 1e6;

/**
 * Resamples a clip to `fps` output frames per second: output frame i is at
 * t = i / fps and shows the clip frame the player shows then,
 * floor(t × clip fps) (Playback's rule); every output frame lies within the
 * clip's duration (frameCount / clip fps), so there are
 * ceil(frameCount × fps / clip fps) of them. 30 → 10 fps takes frames 0, 3,
 * 6, …; 30 → 15 takes 0, 2, 4, …; an fps above the clip's repeats frames.
 */
export function resampleFrames(clip: ClipTiming, fps: number): { index: number; source: number; time: number }[] {
  if (clip.frameCount <= 0 || !(fps > 0) || !(clip.fps > 0)) return [];
  const count = Math.max(1, Math.ceil((clip.frameCount * fps) / clip.fps - 1e-9));
  const frames = [];
  for (let i = 0; i < count; i++) {
    const time = i / fps;
    frames.push({ index: i, source: Math.min(clip.frameCount - 1, Math.floor(time * clip.fps + 1e-9)), time: seconds(time) });
  }
  return frames;
}

/** Columns for n cells of w × h that make the sheet about square: ceil(sqrt(n × h / w)), at most n. */
export function autoColumns(n: number, w: number, h: number): number {
  return Math.max(1, Math.min(n, Math.ceil(Math.sqrt((n * h) / w) - 1e-9)));
}

/**
 * A sprite sheet's layout: n cells of w × h, row-major (left to right, then
 * top to bottom), `columns` across (autoColumns when not given, at most n),
 * rows = ceil(n / columns); frame i at (i mod columns × w, floor(i / columns) × h).
 */
export function spriteLayout(frames: readonly { index: number; time: number }[], w: number, h: number, columns?: number | null): SpriteLayout {
  const n = frames.length;
  const cols = Math.max(1, Math.min(n, columns ?? autoColumns(n, w, h)));
  const rows = Math.max(1, Math.ceil(n / cols));
  const cells = frames.map((f, i) => ({ index: f.index, x: (i % cols) * w, y: Math.floor(i / cols) * h, w, h, time: f.time }));
  return { columns: cols, rows, width: cols * w, height: rows * h, cells };
}

const millions = (n: number) => (n / 1e6).toFixed(n < 1e7 ? 1 : 0);

/**
 * The plan of an export of a clip, or why it is refused: options outside
 * their bounds, a transparent background for a GIF or a video, a frame rate
 * above the clip's, frames × width × height over MAX_EXPORT_PIXELS, a sprite
 * sheet over MAX_SHEET_PIXELS or MAX_SHEET_SIDE. Refusals say what to change.
 */
export function planExport(clip: ClipTiming, input: unknown): PlanResult {
  const parsed = exportOptionsSchema.safeParse(input);
  if (!parsed.success) {
    const issue = parsed.error.issues[0]!;
    return { ok: false, message: `${issue.path.join('.') || 'options'}: ${issue.message}` };
  }
  const options = parsed.data;
  if (clip.frameCount <= 0) return { ok: false, message: 'The clip has no frames.' };
  if (options.background === 'transparent' && (options.format === 'gif' || options.format === 'webm')) {
    return { ok: false, message: 'A transparent background is for the PNG exports (sprite sheet, poster frame); a GIF or video gets the sky.' };
  }
  if (options.fps > clip.fps) return { ok: false, message: `Frame rate ${options.fps} fps is above the clip's ${clip.fps} fps.` };

  const sampled = resampleFrames(clip, options.fps);
  let chosen = sampled;
  if (options.format === 'poster') {
    const duration = clip.frameCount / clip.fps;
    const time = options.posterTime ?? Math.floor(clip.frameCount / 3) / clip.fps;
    if (time > duration) return { ok: false, message: `Poster time ${time} s is past the clip's end (${seconds(duration)} s).` };
    const source = Math.min(clip.frameCount - 1, Math.floor(time * clip.fps + 1e-9));
    chosen = [{ index: 0, source, time: seconds(source / clip.fps) }];
  }
  const frameStep = clip.fps / options.fps;
  const frames: PlannedFrame[] = chosen.map((f) => {
    const trail: number[] = [];
    for (let k = options.trail; k >= 1; k--) {
      const source = Math.floor(f.source - k * frameStep + 1e-9);
      if (source >= 0 && source !== f.source && trail[trail.length - 1] !== source) trail.push(source);
    }
    return { ...f, trail };
  });

  const { width, height } = options;
  const pixels = frames.length * width * height;
  if (pixels > MAX_EXPORT_PIXELS) {
    const fit = Math.floor(MAX_EXPORT_PIXELS / (width * height));
    return {
      ok: false,
      message:
        `Too large: ${frames.length} frames of ${width} × ${height} is ${millions(pixels)} million pixels; the limit is ${MAX_EXPORT_PIXELS / 1e6} million ` +
        `(at most ${fit} frames at this size). Choose a smaller size or a lower frame rate.`,
    };
  }
  const plan: ExportPlan = { options, frames, duration: options.format === 'poster' ? 0 : seconds(frames.length / options.fps), pixels };
  if (options.format === 'sprites') {
    const sheet = spriteLayout(frames, width, height, options.columns);
    if (sheet.width > MAX_SHEET_SIDE || sheet.height > MAX_SHEET_SIDE || sheet.width * sheet.height > MAX_SHEET_PIXELS) {
      return {
        ok: false,
        message:
          `Sprite sheet too large: ${sheet.columns} × ${sheet.rows} frames of ${width} × ${height} make a ${sheet.width} × ${sheet.height} image; ` +
          `the limit is ${MAX_SHEET_SIDE} px a side and ${millions(MAX_SHEET_PIXELS)} million pixels. Choose a smaller size, a lower frame rate or other columns.`,
      };
    }
    plan.sheet = sheet;
  }
  return { ok: true, plan };
}

/** Download names: crowdanim-12.gif, crowdanim-12.webm, crowdanim-12-sprites.png + .json, crowdanim-12-poster.png. */
export function exportFileNames(solution: number | string, format: ExportFormat): string[] {
  const base = `crowdanim-${solution}`;
  switch (format) {
    case 'gif':
      return [`${base}.gif`];
    case 'webm':
      return [`${base}.webm`];
    case 'sprites':
      return [`${base}-sprites.png`, `${base}-sprites.json`];
    case 'poster':
      return [`${base}-poster.png`];
  }
}
