/**
 * A re-simulation worker: runs core's single-genome path for each job it is
 * sent and posts the result (or why core refused) back.
 */
import { parentPort, workerData } from 'node:worker_threads';
import { bytesToGenome, parseExperimentConfig, resolveExperiment, runEpisode } from '@crowdanim/core/sim';
import { jobMessageSchema, workerDataSchema, type WorkerMessage } from './messages.js';

const port = parentPort;
if (!port) throw new Error('worker.ts must run in a worker thread');
const data = workerDataSchema.parse(workerData);

function post(message: WorkerMessage, transfer: ArrayBuffer[] = []): void {
  port!.postMessage(message, transfer);
}

// Warm-up: walker episodes without termination, so the JIT has compiled the
// hot paths before the first upload is timed.
// Both config versions: the paper's torque network and version 2's servo joints.
if (data.warmup > 0) {
  for (const version of [1, 2]) {
    const config = parseExperimentConfig({ version, skeleton: 'walker', fitness: { terminate: false }, episodeSeconds: 10 });
    const length = resolveExperiment(config).layout.genomeLength;
    const genome = new Float32Array(length);
    for (let i = 0; i < length; i++) genome[i] = ((i * 7919) % 200) / 1000 - 0.1;
    for (let i = 0; i < data.warmup; i++) runEpisode(config, genome);
  }
}

port.on('message', (raw: unknown) => {
  const parsed = jobMessageSchema.safeParse(raw);
  if (!parsed.success) {
    const id = typeof raw === 'object' && raw !== null && 'id' in raw && typeof raw.id === 'number' ? raw.id : 0;
    post({ type: 'failure', id, message: `malformed job: ${parsed.error.issues.map((i) => i.message).join('; ')}` });
    return;
  }
  const job = parsed.data;
  const start = performance.now();
  try {
    const result = runEpisode(job.config, bytesToGenome(job.genome));
    const clip = result.clip;
    post(
      { type: 'result', id: job.id, fitness: result.fitness, terms: { ...result.terms }, clip, steps: result.steps, ms: performance.now() - start },
      [clip.buffer as ArrayBuffer],
    );
  } catch (error) {
    post({ type: 'failure', id: job.id, message: error instanceof Error ? error.message : String(error) });
  }
});

post({ type: 'ready' });
