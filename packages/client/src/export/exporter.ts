import type { Scene } from '../clip/scene';
import { ExportCancelled } from './cancel';
import type { ExportEnvironment, ExportFile, ExportProgress, Surface, SurfaceContext } from './job';
import type { ExportOptions, ExportPlan } from './plan';
import { fromExportWorkerSchema, sceneMessage, type ToExportWorker } from './protocol';
import { recordWebm } from './webm';

/**
 * The page's side of an export. GIF, sprite sheet and poster run in a
 * dedicated worker (export-worker.ts: OffscreenCanvas + the same renderer +
 * the encoders), one worker per export, terminated when it ends or is
 * cancelled. A browser without OffscreenCanvas runs the same job on the
 * page, one frame per task (each well under 100 ms at the size cap's
 * frame sizes), with a page canvas. WebM is recorded on the page
 * (MediaRecorder needs a page canvas's captureStream), in real time.
 */
export interface RunningExport {
  done: Promise<ExportFile[]>;
  cancel(): void;
}

export { ExportCancelled };

/** Whether this page can run the job in a worker (module workers and OffscreenCanvas). */
export const canExportInWorker = (): boolean => typeof Worker !== 'undefined' && typeof OffscreenCanvas !== 'undefined';

export function startExport(scene: Scene, plan: ExportPlan, solution: number | string, progress: ExportProgress): RunningExport {
  if (plan.options.format === 'webm') return recordWebm(scene, plan, solution, progress);
  if (canExportInWorker()) return inWorker(scene, plan.options, solution, progress);
  return onPage(scene, plan, solution, progress);
}

function inWorker(scene: Scene, options: ExportOptions, solution: number | string, progress: ExportProgress): RunningExport {
  const worker = new Worker(new URL('./export-worker.ts', import.meta.url), { type: 'module', name: 'crowdanim-export' });
  let settle: { resolve(files: ExportFile[]): void; reject(error: Error): void } | undefined;
  const done = new Promise<ExportFile[]>((resolve, reject) => (settle = { resolve, reject }));
  const finish = (error?: Error, files?: ExportFile[]) => {
    worker.terminate();
    if (error) settle?.reject(error);
    else settle?.resolve(files ?? []);
    settle = undefined;
  };
  worker.addEventListener('message', (event: MessageEvent<unknown>) => {
    const parsed = fromExportWorkerSchema.safeParse(event.data);
    if (!parsed.success) return finish(new Error(`unexpected message from the export worker: ${parsed.error.issues[0]?.message ?? 'invalid'}`));
    const message = parsed.data;
    if (message.type === 'progress') progress(message.done, message.total);
    else if (message.type === 'done') finish(undefined, message.files);
    else finish(new Error(message.message));
  });
  worker.addEventListener('error', (event) => finish(new Error(`the export worker failed: ${event.message || 'it could not start'}`)));
  const start: ToExportWorker = { type: 'start', solution, scene: sceneMessage(scene), options };
  worker.postMessage(start, [start.scene.clip.buffer]);
  return { done, cancel: () => finish(new ExportCancelled()) };
}

/** One macrotask later (a message to ourselves: not clamped like nested timeouts). */
const nextTask = () =>
  new Promise<void>((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      resolve();
    };
    channel.port2.postMessage(null);
  });

function pageSurface(width: number, height: number): Surface {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  if (!ctx) throw new Error('this browser cannot draw on a canvas');
  return {
    ctx: ctx as SurfaceContext,
    image: canvas,
    png: () => new Promise((resolve, reject) => canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('the browser made no PNG'))), 'image/png')),
  };
}

function onPage(scene: Scene, plan: ExportPlan, solution: number | string, progress: ExportProgress): RunningExport {
  let cancelled = false;
  const env: ExportEnvironment = {
    surface: pageSurface,
    between: async () => {
      await nextTask();
      if (cancelled) throw new ExportCancelled();
    },
  };
  // The encoders (gifenc) load only now, as on the worker's side.
  const done = import('./job').then(({ runExport }) => runExport(scene, plan, solution, env, progress));
  return { done, cancel: () => (cancelled = true) };
}
