/// <reference lib="webworker" />
// The export worker: draws an export's frames on an OffscreenCanvas with the
// players' renderer and encodes them (GIF quantisation and LZW, the sprite
// sheet's and the poster's PNG), so the page's thread does none of it.
import { runExport, type Surface, type SurfaceContext } from './job';
import { planExport } from './plan';
import { fromExportWorkerSchema, sceneFromMessage, toExportWorkerSchema, type FromExportWorker } from './protocol';

const scope = self as unknown as DedicatedWorkerGlobalScope;
const PROGRESS_EVERY_MS = 100;
const send = (message: FromExportWorker) => scope.postMessage(fromExportWorkerSchema.parse(message));

function surface(width: number, height: number): Surface {
  if (typeof OffscreenCanvas === 'undefined') throw new Error('this browser has no OffscreenCanvas in workers');
  const canvas = new OffscreenCanvas(width, height);
  // Read back every frame (GIF): a canvas kept in memory reads faster than a GPU one.
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  if (!ctx) throw new Error('this browser cannot draw 2D on an OffscreenCanvas in a worker');
  return { ctx: ctx as SurfaceContext, image: canvas, png: () => canvas.convertToBlob({ type: 'image/png' }) };
}

scope.addEventListener('message', (event: MessageEvent<unknown>) => {
  void (async () => {
    try {
      const parsed = toExportWorkerSchema.safeParse(event.data);
      if (!parsed.success) throw new Error(`bad message to the export worker: ${parsed.error.issues[0]?.message ?? 'invalid'}`);
      const { scene: sceneData, options, solution } = parsed.data;
      const scene = sceneFromMessage(sceneData);
      const result = planExport({ frameCount: scene.clip.frames.length, fps: scene.clip.fps }, options);
      if (!result.ok) throw new Error(result.message);
      // Progress at most every 100 ms (and at the end): each message re-renders the page's progress bar.
      let last = -Infinity;
      const progress = (done: number, total: number) => {
        const now = performance.now();
        if (done < total && now - last < PROGRESS_EVERY_MS) return;
        last = now;
        send({ type: 'progress', done, total });
      };
      const files = await runExport(scene, result.plan, solution, { surface }, progress);
      send({ type: 'done', files });
    } catch (error) {
      send({ type: 'error', message: error instanceof Error ? error.message : String(error) });
    }
  })();
});
