import { decodeClip, encodeClip } from '@crowdanim/core/clip';
import { buildGround, scenarioSchema } from '@crowdanim/core/schema';
import { GifReader } from 'omggif';
import { describe, expect, it } from 'vitest';
import { pngSize, softwareEnvironment } from '../../test/software-canvas';
import { WALKER, walkerWorldClip } from '../../test/fixtures';
import { drawScene } from '../clip/render';
import { makeScene, skeletonForClip, type Scene } from '../clip/scene';
import { runExport } from './job';
import { DEFAULT_OPTIONS, planExport, type ExportOptions, type ExportPlan } from './plan';
import { fromExportWorkerSchema, sceneFromMessage, sceneMessage, toExportWorkerSchema } from './protocol';
import { spriteTableSchema } from './sprite-table';

/**
 * The export job end to end in Node: the players' renderer draws real clip
 * frames on a software canvas (test/software-canvas.ts), the encoders make
 * the files, and independent readers check them (omggif for GIFs, the IHDR
 * for PNGs, the table's schema).
 */

const SKY = [238, 244, 250];
const BODY_CENTRE = [31, 58, 95];
const GROUND = [217, 207, 189];

/** A walker that walks 0.05 m a frame and swings every body but the pelvis. */
function swingingWalker(frames: number): Scene {
  const names = WALKER.bodies.map((b) => b.name);
  const flat: number[] = [];
  for (let f = 0; f < frames; f++) {
    for (const body of WALKER.bodies) {
      const swing = body.name === WALKER.pelvis ? 0 : 0.6 * Math.sin(f / 3 + body.position.y);
      flat.push(body.position.x + f * 0.05, body.position.y, swing);
    }
  }
  const clip = decodeClip(encodeClip(WALKER.id, names, 30, flat, frames));
  return makeScene(clip, skeletonForClip(clip));
}

const planOf = (scene: Scene, patch: Partial<ExportOptions>): ExportPlan => {
  const result = planExport({ frameCount: scene.clip.frames.length, fps: scene.clip.fps }, { ...DEFAULT_OPTIONS, ...patch });
  if (!result.ok) throw new Error(result.message);
  return result.plan;
};

const bytesOf = async (blob: Blob) => new Uint8Array(await blob.arrayBuffer());
const near = (a: ArrayLike<number>, b: ArrayLike<number>, tolerance = 8) => [0, 1, 2].every((i) => Math.abs(a[i]! - b[i]!) <= tolerance);

function gifFrames(reader: GifReader): Uint8Array[] {
  return Array.from({ length: reader.numFrames() }, (_, i) => {
    const pixels = new Uint8Array(reader.width * reader.height * 4);
    reader.decodeAndBlitFrameRGBA(i, pixels);
    return pixels;
  });
}

const countColour = (rgba: Uint8Array, colour: number[]) => {
  let n = 0;
  for (let o = 0; o < rgba.length; o += 4) if (near(rgba.subarray(o, o + 3), colour, 6)) n++;
  return n;
};

describe('a GIF of rendered clip frames', () => {
  it('decodes with omggif to the planned frames at the chosen size, drawn as the player draws them', async () => {
    const scene = swingingWalker(60);
    const plan = planOf(scene, { format: 'gif', width: 160, height: 90, fps: 15, plays: 0 });
    expect(plan.frames).toHaveLength(30);
    const progress: [number, number][] = [];
    const env = softwareEnvironment();
    const files = await runExport(scene, plan, 12, env, (done, total) => progress.push([done, total]));
    expect(files.map((f) => [f.name, f.type])).toEqual([['crowdanim-12.gif', 'image/gif']]);
    expect(progress).toHaveLength(30);
    expect(progress.at(-1)).toEqual([30, 30]);

    const bytes = await bytesOf(files[0]!.blob);
    expect(new TextDecoder().decode(bytes.subarray(0, 6))).toBe('GIF89a');
    const reader = new GifReader(Buffer.from(bytes));
    expect([reader.width, reader.height, reader.numFrames(), reader.loopCount()]).toEqual([160, 90, 30, 0]);
    const frames = gifFrames(reader);
    // The sky at the top, the ground at the bottom, the character's dark bodies in between.
    expect(near(frames[0]!.subarray(0, 3), SKY)).toBe(true);
    expect(near(frames[0]!.subarray((89 * 160 + 80) * 4, (89 * 160 + 80) * 4 + 3), GROUND)).toBe(true);
    for (const frame of frames) expect(countColour(frame, BODY_CENTRE)).toBeGreaterThan(20);
    // The limbs swing: consecutive frames differ.
    const differs = (a: Uint8Array, b: Uint8Array) => a.some((v, i) => v !== b[i]);
    expect(differs(frames[0]!, frames[3]!)).toBe(true);

    // Each decoded frame is the frame drawScene draws alone, within the palette's rounding.
    const alone = env.surface(160, 90);
    drawScene(alone.ctx, 160, 90, scene, plan.frames[7]!.source);
    let off = 0;
    for (let o = 0; o < alone.data.length; o += 4) if (!near(alone.data.subarray(o, o + 3), frames[7]!.subarray(o, o + 3), 10)) off++;
    expect(off).toBe(0);
  });

  it('draws the trail: earlier poses faded behind the frame', async () => {
    const scene = swingingWalker(30);
    const plain = softwareEnvironment();
    await runExport(scene, planOf(scene, { format: 'poster', width: 200, height: 100, posterTime: 0.5 }), 1, plain);
    const trail = softwareEnvironment();
    await runExport(scene, planOf(scene, { format: 'poster', width: 200, height: 100, posterTime: 0.5, fps: 10, trail: 3 }), 1, trail);
    // Three faded poses and the frame's own: four times the body fills.
    const bodyFills = [...trail.made[0]!.fills.entries()].filter(([colour]) => ['#9bbbe0', '#1f3a5f', '#2f6da3'].includes(colour)).reduce((n, [, c]) => n + c, 0);
    expect(bodyFills).toBe(4 * WALKER.bodies.length);
    // More of the picture is character (neither sky nor ground) with the trail, all of it faded but the frame's own.
    const figure = (rgba: Uint8ClampedArray) => {
      let n = 0;
      for (let o = 0; o < rgba.length; o += 4) if (!near(rgba.subarray(o, o + 3), SKY, 2) && !near(rgba.subarray(o, o + 3), GROUND, 2)) n++;
      return n;
    };
    expect(figure(trail.made[0]!.data)).toBeGreaterThan(figure(plain.made[0]!.data) * 1.2);
  });
});

describe('a sprite sheet and a poster', () => {
  it('lays the frames on a PNG whose size is the table\'s columns × w by rows × h', async () => {
    const scene = swingingWalker(45);
    const plan = planOf(scene, { format: 'sprites', width: 64, height: 36, fps: 10, background: 'transparent' });
    const env = softwareEnvironment();
    const files = await runExport(scene, plan, 12, env);
    expect(files.map((f) => [f.name, f.type])).toEqual([
      ['crowdanim-12-sprites.png', 'image/png'],
      ['crowdanim-12-sprites.json', 'application/json'],
    ]);
    const table = spriteTableSchema.parse(JSON.parse(await files[1]!.blob.text()));
    expect(table.frameCount).toBe(15);
    expect(table.frames).toHaveLength(15);
    expect(table.image).toBe('crowdanim-12-sprites.png');
    expect(pngSize(await bytesOf(files[0]!.blob))).toEqual({ width: table.columns * 64, height: table.rows * 36 });
    expect([table.columns, table.rows]).toEqual([3, 5]);

    // Transparent background: the sky's place is clear; each cell has the character; the empty cell stays empty.
    const sheet = env.made[1]!;
    expect(sheet.pixel(0, 0)[3]).toBe(0);
    for (const cell of table.frames) {
      let body = 0;
      for (let y = cell.y; y < cell.y + cell.h; y++) for (let x = cell.x; x < cell.x + cell.w; x++) if (near(sheet.pixel(x, y), BODY_CENTRE, 6) && sheet.pixel(x, y)[3] === 255) body++;
      expect(body, `cell ${cell.index}`).toBeGreaterThan(3);
    }
  });

  it('draws the poster with the sky, or with nothing behind it', async () => {
    const scene = swingingWalker(30);
    const sky = softwareEnvironment();
    const [file] = await runExport(scene, planOf(scene, { format: 'poster', width: 120, height: 63 }), 3, sky);
    expect(file!.name).toBe('crowdanim-3-poster.png');
    expect(pngSize(await bytesOf(file!.blob))).toEqual({ width: 120, height: 63 });
    expect(sky.made[0]!.pixel(0, 0)).toEqual([...SKY, 255]);
    const clear = softwareEnvironment();
    await runExport(scene, planOf(scene, { format: 'poster', width: 120, height: 63, background: 'transparent' }), 3, clear);
    expect(clear.made[0]!.pixel(0, 0)).toEqual([0, 0, 0, 0]);
  });
});

describe('the export worker\'s messages', () => {
  it('carry the scene (its clip in core\'s format and how its bodies look) and give it back as it was, world included', () => {
    const ground = buildGround(scenarioSchema.parse({ terrain: { kind: 'stairs' } }).terrain);
    const clip = decodeClip(walkerWorldClip({ terrain: 'stairs', ground: ground.pieces, pushes: [{ time: 0.5, body: 0, x: 30, y: 0 }] }, 40, (f) => f * 0.05));
    const scene = makeScene(clip, skeletonForClip(clip));
    const message = toExportWorkerSchema.parse({ type: 'start', solution: 4, scene: sceneMessage(scene), options: DEFAULT_OPTIONS });
    const back = sceneFromMessage(message.scene);
    expect(back.clip).toEqual(scene.clip);
    expect(back.bodies).toEqual(scene.bodies);
    expect(back.world?.base).toEqual(scene.world?.base);
    expect(back.world?.pushes).toEqual(scene.world?.pushes);
  });

  it('are refused when they are not the protocol\'s', () => {
    const scene = swingingWalker(5);
    const good = { type: 'start', solution: 4, scene: sceneMessage(scene), options: DEFAULT_OPTIONS };
    expect(toExportWorkerSchema.safeParse({ ...good, scene: { ...good.scene, clip: [1, 2, 3] } }).success).toBe(false);
    expect(toExportWorkerSchema.safeParse({ ...good, options: { ...DEFAULT_OPTIONS, width: 10_000 } }).success).toBe(false);
    expect(toExportWorkerSchema.safeParse({ ...good, solution: '../x' }).success).toBe(false);
    expect(() => sceneFromMessage({ ...good.scene, pelvis: 99 })).toThrow('a body index outside the clip');
    expect(fromExportWorkerSchema.safeParse({ type: 'done', files: [{ name: 'a.gif', type: 'image/gif', blob: 'not a blob' }] }).success).toBe(false);
    expect(fromExportWorkerSchema.safeParse({ type: 'progress', done: 1, total: 2 }).success).toBe(true);
  });
});
