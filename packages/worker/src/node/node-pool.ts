import { availableParallelism } from 'node:os';
import { Worker } from 'node:worker_threads';
import { EvaluationPool, type PoolOptions, type WorkerFactory } from '../pool.js';

const EVALUATOR_ENTRY = new URL('./evaluator-thread.ts', import.meta.url).href;
const TSX_BOOTSTRAP = new URL('./tsx-bootstrap.mjs', import.meta.url);

export interface NodePoolOptions extends PoolOptions {
  /** The worker's module (default: core's evaluator); tests substitute faulty ones. */
  entry?: string;
}

/** A worker_threads factory running a TypeScript entry through tsx. */
export function nodeWorkerFactory(entry: string = EVALUATOR_ENTRY): WorkerFactory {
  return (events) => {
    const worker = new Worker(TSX_BOOTSTRAP, { workerData: { entry } });
    let alive = true;
    worker.on('message', (data: unknown) => events.onMessage(data));
    worker.on('error', (error) => {
      if (alive) events.onFailure(`worker error: ${error.message}`);
    });
    worker.on('exit', (code) => {
      if (alive) events.onFailure(`worker exited with code ${code}`);
      alive = false;
    });
    return {
      post: (message, transfer) => worker.postMessage(message, transfer ?? []),
      terminate: () => {
        alive = false;
        void worker.terminate();
      },
    };
  };
}

/** A pool of worker_threads; default one per core. */
export function createNodePool(options: NodePoolOptions = {}): EvaluationPool {
  return new EvaluationPool(nodeWorkerFactory(options.entry), { workers: availableParallelism(), ...options });
}
