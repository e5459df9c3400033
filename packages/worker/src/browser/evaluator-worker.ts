/// <reference lib="webworker" />
// Web Worker entry: connects core's evaluator to the worker's global scope.
import { createEvaluatorHandler } from '../evaluator.js';

const scope = self as unknown as DedicatedWorkerGlobalScope;
const handle = createEvaluatorHandler((message, transfer) => scope.postMessage(message, transfer ?? []));
scope.addEventListener('message', (event: MessageEvent) => handle(event.data));
scope.postMessage({ type: 'ready' });
