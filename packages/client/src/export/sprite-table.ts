import { z } from 'zod';
import type { ExportPlan } from './plan';

/**
 * The JSON frame table that goes with a sprite sheet PNG
 * (crowdanim-<id>-sprites.json beside crowdanim-<id>-sprites.png), format
 * "crowdanim-sprites" version 1:
 *
 * ```json
 * {
 *   "format": "crowdanim-sprites", "version": 1,
 *   "image": "crowdanim-12-sprites.png",
 *   "solution": 12,
 *   "width": 1920, "height": 1755,        // the sheet (px)
 *   "frameWidth": 240, "frameHeight": 135,
 *   "columns": 8, "rows": 13,             // row-major: left to right, then top to bottom
 *   "fps": 10, "duration": 10,            // output frames per second; frames / fps (s)
 *   "frameCount": 100,
 *   "loop": true, "background": "sky",    // or "transparent" (alpha 0 outside the scene)
 *   "clipFps": 30,
 *   "frames": [ { "index": 0, "x": 0, "y": 0, "w": 240, "h": 135, "time": 0, "clipFrame": 0 }, … ]
 * }
 * ```
 *
 * `frames[i]` is output frame i: its cell (x, y, w, h in sheet pixels, the
 * cell's top-left corner), the time it is shown from (i / fps, seconds),
 * and the clip frame it shows. Cells after the last frame in the last row
 * are empty (transparent).
 */
export const SPRITE_TABLE_FORMAT = 'crowdanim-sprites';

const frameSchema = z.object({
  index: z.number().int().min(0),
  x: z.number().int().min(0),
  y: z.number().int().min(0),
  w: z.number().int().positive(),
  h: z.number().int().positive(),
  time: z.number().min(0),
  clipFrame: z.number().int().min(0),
});

export const spriteTableSchema = z.object({
  format: z.literal(SPRITE_TABLE_FORMAT),
  version: z.literal(1),
  image: z.string(),
  solution: z.union([z.number(), z.string()]),
  width: z.number().int().positive(),
  height: z.number().int().positive(),
  frameWidth: z.number().int().positive(),
  frameHeight: z.number().int().positive(),
  columns: z.number().int().positive(),
  rows: z.number().int().positive(),
  fps: z.number().positive(),
  duration: z.number().min(0),
  frameCount: z.number().int().positive(),
  loop: z.boolean(),
  background: z.enum(['sky', 'transparent']),
  clipFps: z.number().positive(),
  frames: z.array(frameSchema),
});
export type SpriteTable = z.infer<typeof spriteTableSchema>;

/** The frame table of a sprite sheet plan. */
export function spriteTable(plan: ExportPlan, solution: number | string, image: string, clipFps: number): SpriteTable {
  const sheet = plan.sheet;
  if (!sheet) throw new Error('spriteTable: not a sprite sheet plan');
  return {
    format: SPRITE_TABLE_FORMAT,
    version: 1,
    image,
    solution,
    width: sheet.width,
    height: sheet.height,
    frameWidth: plan.options.width,
    frameHeight: plan.options.height,
    columns: sheet.columns,
    rows: sheet.rows,
    fps: plan.options.fps,
    duration: plan.duration,
    frameCount: plan.frames.length,
    loop: true,
    background: plan.options.background,
    clipFps,
    frames: sheet.cells.map((cell, i) => ({ ...cell, clipFrame: plan.frames[i]!.source })),
  };
}
