import { EvaluationPool, type PoolOptions, type WorkerFactory } from '../pool.js';

/** Web Workers as module workers; bundlers (Vite) follow the URL. */
export const browserWorkerFactory: WorkerFactory = (events) => {
  const worker = new Worker(new URL('./evaluator-worker.ts', import.meta.url), { type: 'module' });
  let alive = true;
  worker.addEventListener('message', (event: MessageEvent) => events.onMessage(event.data));
  worker.addEventListener('error', (event: ErrorEvent) => {
    if (alive) events.onFailure(`worker error: ${event.message || 'failed to load'}`);
  });
  worker.addEventListener('messageerror', () => {
    if (alive) events.onFailure('a message from the worker could not be read');
  });
  return {
    post: (message, transfer) => worker.postMessage(message, transfer ?? []),
    terminate: () => {
      alive = false;
      worker.terminate();
    },
  };
};

/**
 * Workers for the page: one per core the browser reports, minus one for the
 * page itself, except on one or two cores, where the page's own work
 * (drawing a replay, a chart per generation) is too little to keep a core
 * from the search: there, one per core.
 */
export function defaultBrowserWorkers(): number {
  const cores = typeof navigator !== 'undefined' ? navigator.hardwareConcurrency || 2 : 2;
  return cores <= 2 ? Math.max(1, cores) : cores - 1;
}

export function createBrowserPool(options: PoolOptions = {}): EvaluationPool {
  return new EvaluationPool(browserWorkerFactory, { workers: defaultBrowserWorkers(), ...options });
}
