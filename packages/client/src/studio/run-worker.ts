/// <reference lib="webworker" />
// The studio's run worker: owns the ExperimentRun and starts the evaluation
// workers (one per core the browser reports, minus one) from here, so that
// no optimiser work lands on the page's thread.
import { createBrowserPool, defaultBrowserWorkers } from '@crowdanim/worker/browser';
import { RunEngine } from './engine';
import type { ToRunWorker } from './protocol';

const scope = self as unknown as DedicatedWorkerGlobalScope;
const engine = new RunEngine(
  () => createBrowserPool({ workers: defaultBrowserWorkers() }),
  (message, transfer) => scope.postMessage(message, transfer ?? []),
);
scope.addEventListener('message', (event: MessageEvent<ToRunWorker>) => engine.handle(event.data));
