import { drawScene, type Draw2D } from '../clip/render';
import type { Scene } from '../clip/scene';
import { createGifWriter } from './gif';
import { exportFileNames, type ExportPlan } from './plan';
import { spriteTable } from './sprite-table';

/**
 * Runs an export plan: draws every planned frame of the scene with the
 * players' renderer (drawScene: sky or none, the ground or the clip's
 * world, the trail, the character, push arrows) on a surface of the frame's
 * size, and encodes the frames: a GIF from their RGBA, a sprite sheet by
 * copying each onto the sheet, a poster from the one frame. Surfaces come
 * from the caller: OffscreenCanvas in the export worker, a page canvas in
 * the fallback, a software raster in the tests. WebM is not here: it needs
 * the page's MediaRecorder (webm.ts).
 */

/** What the job needs of a 2D context beyond drawing the scene. */
export type SurfaceContext = Draw2D & CanvasImageData & CanvasDrawImage;

export interface Surface {
  readonly ctx: SurfaceContext;
  /** The surface as an image, to copy onto another surface's context. */
  readonly image: CanvasImageSource;
  /** The surface as a PNG file. */
  png(): Promise<Blob>;
}

export interface ExportEnvironment {
  /** A surface of width × height pixels, transparent black. */
  surface(width: number, height: number): Surface;
  /** Called between frames: the page fallback yields to the event loop there, a worker does not need to. */
  between?(): Promise<void>;
}

export interface ExportFile {
  name: string;
  type: string;
  blob: Blob;
}

export type ExportProgress = (done: number, total: number) => void;

export async function runExport(
  scene: Scene,
  plan: ExportPlan,
  solution: number | string,
  env: ExportEnvironment,
  progress: ExportProgress = () => undefined,
): Promise<ExportFile[]> {
  const { format, width, height, background } = plan.options;
  if (format === 'webm') throw new Error('WebM is recorded on the page (MediaRecorder), not by runExport');
  const names = exportFileNames(solution, format);
  const frame = env.surface(width, height);
  const total = plan.frames.length;
  const draw = (i: number) => {
    const planned = plan.frames[i]!;
    // The transform is the identity here: one canvas pixel per CSS pixel of the drawing.
    frame.ctx.setTransform(1, 0, 0, 1, 0, 0);
    frame.ctx.clearRect(0, 0, width, height);
    drawScene(frame.ctx, width, height, scene, planned.source, { background, trail: planned.trail });
  };

  if (format === 'gif') {
    const gif = createGifWriter({ width, height, fps: plan.options.fps, plays: plan.options.plays });
    for (let i = 0; i < total; i++) {
      draw(i);
      gif.addFrame(frame.ctx.getImageData(0, 0, width, height).data);
      progress(i + 1, total);
      await env.between?.();
    }
    const bytes = gif.finish();
    return [{ name: names[0]!, type: 'image/gif', blob: new Blob([bytes as Uint8Array<ArrayBuffer>], { type: 'image/gif' }) }];
  }

  if (format === 'poster') {
    draw(0);
    progress(1, 1);
    return [{ name: names[0]!, type: 'image/png', blob: await frame.png() }];
  }

  const sheet = plan.sheet!;
  const target = env.surface(sheet.width, sheet.height);
  for (let i = 0; i < total; i++) {
    draw(i);
    const cell = sheet.cells[i]!;
    target.ctx.drawImage(frame.image, cell.x, cell.y);
    progress(i + 1, total);
    await env.between?.();
  }
  const png = await target.png();
  const table = spriteTable(plan, solution, names[0]!, scene.clip.fps);
  return [
    { name: names[0]!, type: 'image/png', blob: png },
    { name: names[1]!, type: 'application/json', blob: new Blob([`${JSON.stringify(table, null, 2)}\n`], { type: 'application/json' }) },
  ];
}
