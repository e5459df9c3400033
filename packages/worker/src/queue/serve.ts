import { hostname } from 'node:os';
import { parseExperimentConfig } from '@crowdanim/core/sim';
import { UnrecoverableError, Worker, type Job } from 'bullmq';
import type { Redis } from 'ioredis';
import { createNodePool } from '../node/node-pool.js';
import type { EvaluationPool } from '../pool.js';
import { checkRedis, redisClient } from './connection.js';
import { runKeyOf } from './queue-pool.js';
import {
  decodeGenomes,
  DEFAULT_QUEUE_NAME,
  encodeResults,
  hashConfig,
  QUEUE_PROTOCOL_VERSION,
  shardJobSchema,
  type ShardResult,
} from './protocol.js';
import { formatZodIssues } from '@crowdanim/core/schema';

export interface ServeOptions {
  /** redis://HOST:PORT */
  url: string;
  /** Shards evaluated at once, each on its own worker thread (default 1). */
  concurrency?: number;
  queueName?: string;
  /**
   * BullMQ's job lock (ms, default 10 000), renewed every half of it while a
   * shard runs: a worker that dies loses its jobs' locks after this long, and
   * the stalled-job check (every half of it, by any worker) puts them back.
   */
  lockMs?: number;
  /** How often a job may stall (its worker dying) before BullMQ fails it (default 2). */
  maxStalledCount?: number;
  /** Where it says what it does (default: stderr). */
  log?: (line: string) => void;
  /** The worker's name in logs, results and Redis' client list (default host:pid). */
  name?: string;
}

export interface QueueServer {
  readonly name: string;
  /** Resolves when BullMQ's worker is connected and taking jobs. */
  readonly ready: Promise<void>;
  /** Shards being evaluated now. */
  running(): number;
  /**
   * Stops taking jobs. Without `force`, the running shards are finished and
   * their results returned first; with it they are left at once, and BullMQ's
   * stalled-job check gives them to another worker when their lock expires.
   */
  close(force?: boolean): Promise<void>;
}

interface Slot {
  pool: EvaluationPool;
  configHash?: string;
  busy: boolean;
}

/** A long-running evaluation worker: takes shard jobs from the queue, evaluates them with core on worker threads, returns the results. */
export async function serveQueue(options: ServeOptions): Promise<QueueServer> {
  const concurrency = Math.max(1, Math.floor(options.concurrency ?? 1));
  const queueName = options.queueName ?? DEFAULT_QUEUE_NAME;
  const lockMs = options.lockMs ?? 10_000;
  const log = options.log ?? ((line: string) => console.error(line));
  const name = options.name ?? `${hostname()}:${process.pid}`;
  await checkRedis(options.url);
  const slots: Slot[] = Array.from({ length: concurrency }, () => ({ pool: createNodePool({ workers: 1, shardsPerWorker: 1 }), busy: false }));
  const connection: Redis = redisClient(options.url);
  let active = 0;

  const processor = async (job: Job): Promise<ShardResult> => {
    const parsed = shardJobSchema.safeParse(job.data);
    if (!parsed.success) throw new UnrecoverableError(`job ${job.id}: not a shard job (${formatZodIssues(parsed.error)}); refused`);
    const data = parsed.data;
    const label = `run ${data.runId} generation ${data.generation} shard ${data.shard}`;
    if (hashConfig(data.config) !== data.configHash) throw new UnrecoverableError(`${label}: the config does not match its hash; refused`);
    if ((await connection.exists(runKeyOf(queueName, data.runId))) === 0) {
      log(`serve: ${label}: no batch waits for this run any more; dropped`);
      throw new UnrecoverableError(`${label}: the run is gone (no batch waits for it); dropped`);
    }
    const slot = slots.find((s) => !s.busy);
    if (!slot) throw new Error(`${label}: no free thread (concurrency ${concurrency})`);
    slot.busy = true;
    active++;
    try {
      if (slot.configHash !== data.configHash) {
        slot.pool.configure(parseExperimentConfig(JSON.parse(data.config)));
        slot.configHash = data.configHash;
      }
      const genomes = decodeGenomes(data.genomes, data.count);
      log(`serve: ${label}: evaluating ${data.count} genomes`);
      const started = performance.now();
      const results = await slot.pool.evaluate(genomes, { recordClip: data.recordClip });
      const evaluationMs = performance.now() - started;
      log(`serve: ${label}: ${data.count} genomes in ${(evaluationMs / 1000).toFixed(2)} s${job.attemptsMade > 0 || job.stalledCounter > 0 ? ` (attempt ${job.attemptsMade + job.stalledCounter + 1})` : ''}`);
      return {
        v: QUEUE_PROTOCOL_VERSION,
        runId: data.runId,
        generation: data.generation,
        shard: data.shard,
        configHash: data.configHash,
        worker: name,
        evaluationMs,
        results: encodeResults(results),
      };
    } finally {
      slot.busy = false;
      active--;
    }
  };

  const workerConnection = redisClient(options.url);
  const worker = new Worker(queueName, processor, {
    connection: workerConnection,
    concurrency,
    name,
    lockDuration: lockMs,
    stalledInterval: Math.max(500, Math.floor(lockMs / 2)),
    maxStalledCount: options.maxStalledCount ?? 2,
    autorun: true,
  });
  worker.on('failed', (job, error) => {
    if (job && !(error instanceof UnrecoverableError) && !/dropped|refused/.test(error.message)) {
      log(`serve: job ${job.id} failed (attempt ${job.attemptsMade} of ${job.opts.attempts ?? 1}): ${error.message}`);
    } else if (job && /refused/.test(error.message)) {
      log(`serve: ${error.message}`);
    }
  });
  worker.on('stalled', (jobId) => log(`serve: job ${jobId} stalled (its worker stopped answering); back in the queue for another worker`));
  worker.on('error', (error) => log(`serve: ${error.message}`));
  const ready = worker.waitUntilReady().then(() => log(`serve: ${name} serving queue ${queueName} at ${options.url} with ${concurrency} thread${concurrency === 1 ? '' : 's'}`));

  let closing: Promise<void> | undefined;
  return {
    name,
    ready,
    running: () => active,
    close: (force = false) =>
      (closing ??= (async () => {
        await worker.close(force);
        await Promise.all(slots.map((s) => s.pool.close()));
        connection.disconnect();
        // BullMQ leaves a connection it was given open.
        workerConnection.disconnect();
      })()),
  };
}
