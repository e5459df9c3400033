import { describe, expect, it } from 'vitest';
import { Playback } from '../clip/playback';
import {
  autoColumns,
  DEFAULT_OPTIONS,
  exportFileNames,
  FORMAT_DEFAULTS,
  MAX_EXPORT_PIXELS,
  MAX_SHEET_PIXELS,
  planExport,
  resampleFrames,
  spriteLayout,
  type ExportOptions,
  type ExportPlan,
} from './plan';
import { spriteTable, spriteTableSchema } from './sprite-table';

/** A 10 s clip at 30 fps, as the episodes record. */
const CLIP = { frameCount: 300, fps: 30 };
const options = (patch: Partial<ExportOptions>): ExportOptions => ({ ...DEFAULT_OPTIONS, ...patch });
const planOf = (patch: Partial<ExportOptions>, clip = CLIP): ExportPlan => {
  const result = planExport(clip, options(patch));
  if (!result.ok) throw new Error(result.message);
  return result.plan;
};

describe('frame resampling', () => {
  it('takes every third frame of a 30 fps clip at 10 fps, every second at 15, all at 30', () => {
    const ten = resampleFrames(CLIP, 10);
    expect(ten).toHaveLength(100);
    expect(ten.slice(0, 4)).toEqual([
      { index: 0, source: 0, time: 0 },
      { index: 1, source: 3, time: 0.1 },
      { index: 2, source: 6, time: 0.2 },
      { index: 3, source: 9, time: 0.3 },
    ]);
    expect(ten.at(-1)).toEqual({ index: 99, source: 297, time: 9.9 });
    const fifteen = resampleFrames(CLIP, 15);
    expect(fifteen).toHaveLength(150);
    expect(fifteen.map((f) => f.source)).toEqual(Array.from({ length: 150 }, (_, i) => 2 * i));
    expect(resampleFrames(CLIP, 30).map((f) => f.source)).toEqual(Array.from({ length: 300 }, (_, i) => i));
  });

  it('keeps every output frame inside the clip (the player shows the same frame at that time)', () => {
    // 301 frames last 10.033 s: a 101st frame at 10 fps (t = 10 s) still shows clip frame 300.
    const odd = resampleFrames({ frameCount: 301, fps: 30 }, 10);
    expect(odd).toHaveLength(101);
    expect(odd.at(-1)).toEqual({ index: 100, source: 300, time: 10 });
    // A clip that ended early (a fall): 31 frames at 15 fps.
    const short = resampleFrames({ frameCount: 31, fps: 30 }, 15);
    expect(short).toHaveLength(16);
    expect(short.at(-1)!.source).toBe(30);
    expect(resampleFrames({ frameCount: 1, fps: 30 }, 10)).toEqual([{ index: 0, source: 0, time: 0 }]);
    expect(resampleFrames({ frameCount: 0, fps: 30 }, 10)).toEqual([]);
    const clock = new Playback(97, 30, false);
    for (const fps of [10, 15, 30]) {
      for (const f of resampleFrames({ frameCount: 97, fps: 30 }, fps)) {
        clock.time = f.index / fps;
        expect(f.source).toBe(clock.frame);
        expect(f.time).toBeCloseTo(f.index / fps, 6);
        expect(f.source).toBeLessThan(97);
      }
    }
  });

  it('repeats frames for a rate above the clip\'s', () => {
    expect(resampleFrames({ frameCount: 3, fps: 10 }, 20).map((f) => f.source)).toEqual([0, 0, 1, 1, 2, 2]);
  });
});

describe('the sprite sheet layout and its JSON table', () => {
  it('lays 100 frames of 240 × 135 on an about square sheet, row-major', () => {
    const frames = resampleFrames(CLIP, 10);
    expect(autoColumns(100, 240, 135)).toBe(8);
    const sheet = spriteLayout(frames, 240, 135);
    expect(sheet).toMatchObject({ columns: 8, rows: 13, width: 1920, height: 1755 });
    expect(sheet.cells).toHaveLength(100);
    expect(sheet.cells[0]).toEqual({ index: 0, x: 0, y: 0, w: 240, h: 135, time: 0 });
    expect(sheet.cells[7]).toEqual({ index: 7, x: 1680, y: 0, w: 240, h: 135, time: 0.7 });
    expect(sheet.cells[9]).toEqual({ index: 9, x: 240, y: 135, w: 240, h: 135, time: 0.9 });
    expect(sheet.cells[99]).toEqual({ index: 99, x: 3 * 240, y: 12 * 135, w: 240, h: 135, time: 9.9 });
  });

  it('takes given columns (at most the frames), and lays one frame alone', () => {
    const frames = resampleFrames(CLIP, 10);
    expect(spriteLayout(frames, 100, 50, 10)).toMatchObject({ columns: 10, rows: 10, width: 1000, height: 500 });
    expect(spriteLayout(frames.slice(0, 3), 100, 50, 10)).toMatchObject({ columns: 3, rows: 1, width: 300, height: 50 });
    expect(spriteLayout(frames.slice(0, 1), 64, 64)).toMatchObject({ columns: 1, rows: 1, width: 64, height: 64 });
    expect(spriteLayout(frames.slice(0, 7), 100, 100, 3)).toMatchObject({ columns: 3, rows: 3, width: 300, height: 300 });
  });

  it('writes the table: the sheet, the cells, each frame\'s time and clip frame', () => {
    const plan = planOf({ format: 'sprites', width: 240, height: 135, fps: 15, background: 'transparent' }, { frameCount: 90, fps: 30 });
    const table = spriteTable(plan, 12, 'crowdanim-12-sprites.png', 30);
    expect(spriteTableSchema.parse(JSON.parse(JSON.stringify(table)))).toEqual(table);
    expect(table).toMatchObject({
      format: 'crowdanim-sprites',
      version: 1,
      image: 'crowdanim-12-sprites.png',
      solution: 12,
      frameWidth: 240,
      frameHeight: 135,
      columns: 6,
      rows: 8,
      width: 6 * 240,
      height: 8 * 135,
      fps: 15,
      duration: 3,
      frameCount: 45,
      loop: true,
      background: 'transparent',
      clipFps: 30,
    });
    expect(table.frames).toHaveLength(45);
    expect(table.frames[7]).toEqual({ index: 7, x: 240, y: 135, w: 240, h: 135, time: 0.466667, clipFrame: 14 });
    for (const f of table.frames) {
      expect(f.x + f.w).toBeLessThanOrEqual(table.width);
      expect(f.y + f.h).toBeLessThanOrEqual(table.height);
    }
  });
});

describe('planning an export', () => {
  it('plans a GIF at the chosen rate and size', () => {
    const plan = planOf({ format: 'gif', width: 320, height: 180, fps: 10 });
    expect(plan.frames).toHaveLength(100);
    expect(plan.duration).toBe(10);
    expect(plan.pixels).toBe(100 * 320 * 180);
    expect(plan.sheet).toBeUndefined();
  });

  it('refuses an export over the pixel cap before any work, saying what fits', () => {
    // 300 frames of 1280 × 720 is 276 million pixels.
    const result = planExport(CLIP, options({ format: 'gif', width: 1280, height: 720, fps: 30 }));
    expect(result.ok).toBe(false);
    if (result.ok) return;
    expect(result.message).toBe(
      'Too large: 300 frames of 1280 × 720 is 276 million pixels; the limit is 100 million (at most 108 frames at this size). Choose a smaller size or a lower frame rate.',
    );
    // Just at the cap is fine; one frame more is not.
    const side = { width: 1000, height: 1000 };
    expect(planExport({ frameCount: MAX_EXPORT_PIXELS / 1e6, fps: 30 }, options({ ...side, fps: 30 })).ok).toBe(true);
    expect(planExport({ frameCount: MAX_EXPORT_PIXELS / 1e6 + 1, fps: 30 }, options({ ...side, fps: 30 })).ok).toBe(false);
    // The same size at a lower rate fits.
    expect(planExport(CLIP, options({ format: 'gif', width: 1280, height: 720, fps: 10 })).ok).toBe(true);
  });

  it('refuses a sprite sheet over the sheet cap', () => {
    const result = planExport(CLIP, options({ format: 'sprites', width: 480, height: 270, fps: 15 }));
    expect(result).toEqual({
      ok: false,
      message:
        'Sprite sheet too large: 10 × 15 frames of 480 × 270 make a 4800 × 4050 image; the limit is 8192 px a side and 17 million pixels. Choose a smaller size, a lower frame rate or other columns.',
    });
    // One row of 150 frames: too wide.
    expect(planExport(CLIP, options({ format: 'sprites', width: 64, height: 64, fps: 15, columns: 150 })).ok).toBe(false);
    const fits = planOf({ format: 'sprites', ...FORMAT_DEFAULTS.sprites });
    expect(fits.sheet!.width * fits.sheet!.height).toBeLessThanOrEqual(MAX_SHEET_PIXELS);
  });

  it('refuses options out of bounds, transparency for GIF and video, a rate above the clip\'s', () => {
    expect(planExport(CLIP, options({ width: 4000 }))).toMatchObject({ ok: false, message: expect.stringMatching(/^width: /) });
    expect(planExport(CLIP, options({ height: 8 }))).toMatchObject({ ok: false, message: expect.stringMatching(/^height: /) });
    expect(planExport(CLIP, options({ trail: 99 }))).toMatchObject({ ok: false, message: expect.stringMatching(/^trail: /) });
    expect(planExport(CLIP, { ...options({}), format: 'avi' })).toMatchObject({ ok: false, message: expect.stringMatching(/^format: /) });
    expect(planExport(CLIP, options({ format: 'gif', background: 'transparent' }))).toMatchObject({ ok: false, message: expect.stringContaining('transparent background is for the PNG') });
    expect(planExport(CLIP, options({ format: 'webm', background: 'transparent' })).ok).toBe(false);
    expect(planExport(CLIP, options({ format: 'poster', background: 'transparent' })).ok).toBe(true);
    expect(planExport({ frameCount: 100, fps: 15 }, options({ fps: 30 }))).toEqual({ ok: false, message: "Frame rate 30 fps is above the clip's 15 fps." });
    expect(planExport({ frameCount: 0, fps: 30 }, options({}))).toEqual({ ok: false, message: 'The clip has no frames.' });
  });

  it('takes the poster a third of the way in unless told a time', () => {
    const poster = planOf({ format: 'poster', width: 1200, height: 630 });
    expect(poster.frames).toEqual([{ index: 0, source: 100, time: 3.333333, trail: [] }]);
    expect(poster.duration).toBe(0);
    expect(planOf({ format: 'poster', posterTime: 2.5 }).frames[0]!.source).toBe(75);
    expect(planExport(CLIP, options({ format: 'poster', posterTime: 11 })).ok).toBe(false);
  });

  it('gives each frame its trail: the K earlier output frames, oldest first, none before the start', () => {
    const plan = planOf({ fps: 10, trail: 3 });
    expect(plan.frames[0]!.trail).toEqual([]);
    expect(plan.frames[1]!.trail).toEqual([0]);
    expect(plan.frames[5]!.trail).toEqual([6, 9, 12]);
    expect(plan.frames[5]!.source).toBe(15);
    expect(planOf({ format: 'poster', fps: 30, trail: 2 }).frames[0]!.trail).toEqual([98, 99]);
  });

  it('names the files after the solution', () => {
    expect(exportFileNames(12, 'gif')).toEqual(['crowdanim-12.gif']);
    expect(exportFileNames(12, 'webm')).toEqual(['crowdanim-12.webm']);
    expect(exportFileNames(12, 'sprites')).toEqual(['crowdanim-12-sprites.png', 'crowdanim-12-sprites.json']);
    expect(exportFileNames(12, 'poster')).toEqual(['crowdanim-12-poster.png']);
  });
});
