// worker_threads entry: connects core's evaluator to the parent port.
import { parentPort } from 'node:worker_threads';
import { createEvaluatorHandler } from '../evaluator.js';

if (!parentPort) throw new Error('evaluator-thread.ts must run in a worker thread');
const port = parentPort;
const handle = createEvaluatorHandler((message, transfer) => port.postMessage(message, transfer ?? []));
port.on('message', handle);
port.postMessage({ type: 'ready' });
