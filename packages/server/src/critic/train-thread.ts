/**
 * A critic-training thread: trains on the job in its workerData (core's
 * tfjs training, seconds of CPU), posts the computed critic or why it
 * failed, and exits.
 */
import { parentPort, workerData } from 'node:worker_threads';
import { trainingWorkerDataSchema, type TrainingResultMessage } from './thread-messages.js';
import { computeCritic } from './train.js';

const port = parentPort;
if (!port) throw new Error('train-thread.ts must run in a worker thread');

let message: TrainingResultMessage;
try {
  const { job } = trainingWorkerDataSchema.parse(workerData);
  const computed = await computeCritic(job);
  message = { type: 'trained', ...computed };
} catch (error) {
  message = { type: 'failed', message: error instanceof Error ? error.message : String(error) };
}
port.postMessage(message);
