import { Worker } from 'node:worker_threads';

const BOOTSTRAP = new URL('./bootstrap.mjs', import.meta.url);

/**
 * Starts a TypeScript module as a worker thread (through bootstrap.mjs).
 * `entry` is the module's URL; `data` joins it in workerData. execArgv is
 * empty so the parent's --import flags stay out: bootstrap registers tsx.
 */
export function spawnTsWorker(entry: URL, data: Record<string, unknown>): Worker {
  return new Worker(BOOTSTRAP, { workerData: { ...data, entry: entry.href }, execArgv: [] });
}
