import { randomBytes } from 'node:crypto';
import type { ExperimentConfig, Genome } from '@crowdanim/core/sim';
import { Queue, QueueEvents, type Job } from 'bullmq';
import type { Redis } from 'ioredis';
import { PoolFailure, type EvaluateOptions } from '../pool.js';
import type { WorkerEvaluation } from '../protocol.js';
import { checkRedis, redisClient } from './connection.js';
import {
  decodeResults,
  DEFAULT_QUEUE_NAME,
  encodeGenomes,
  hashConfig,
  jobIdOf,
  QUEUE_PROTOCOL_VERSION,
  SHARD_JOB_NAME,
  shardResultSchema,
  type ShardJob,
} from './protocol.js';
import { formatZodIssues } from '@crowdanim/core/schema';

export interface QueuePoolOptions {
  /** redis://HOST:PORT */
  url: string;
  /** BullMQ queue name (default crowdanim-eval; `worker:serve` serves the same). */
  queueName?: string;
  /** Genomes per shard (default 8): a job is one shard. */
  shardSize?: number;
  /** Attempts per shard before the evaluation fails (default 3). */
  maxAttempts?: number;
  /** The generation of the first evaluate() call (default 0); each call is the next. Named in the jobs. */
  firstGeneration?: number;
  /** The run's id in job ids and results (default: random, one per pool). */
  runId?: string;
  /** How long a run's liveness key lives without renewal (ms, default 30 000); workers drop jobs of runs whose key is gone. */
  livenessMs?: number;
}

/** One shard's round trip as the pool saw it. */
export interface ShardTiming {
  /** From adding the job to reading its result (ms). */
  roundTripMs: number;
  /** The worker's own evaluation time (ms). */
  evaluationMs: number;
  worker: string;
}

/** The Redis key whose presence tells workers a run still waits for its shards. */
export const runKeyOf = (queueName: string, runId: string) => `crowdanim:${queueName}:run:${runId}`;

/**
 * Evaluates populations through a BullMQ queue served by `pnpm worker:serve`
 * processes on any number of machines: the same evaluate / configure / close
 * as the local EvaluationPool, results in order, identical bit for bit.
 * One job per shard carries the config (JSON + SHA-256), the genomes
 * (base64 float32), the run id, the generation and the shard index; a result
 * naming another run, generation, shard or config is refused. A worker that
 * dies mid-shard leaves its job to BullMQ's stalled-job check, which hands it
 * to another worker; a shard that fails `maxAttempts` times fails the
 * evaluation with PoolFailure.
 */
export class QueuePool {
  readonly url: string;
  readonly queueName: string;
  readonly runId: string;
  readonly shardSize: number;
  readonly maxAttempts: number;
  /** Round trips of the shards of the last evaluate() call. */
  lastTimings: ShardTiming[] = [];
  private readonly queue: Queue;
  private readonly events: QueueEvents;
  private readonly clients: Redis[];
  /** Plain commands (the run's liveness key). */
  private readonly control: Redis;
  private readonly livenessMs: number;
  private readonly heartbeat: ReturnType<typeof setInterval>;
  private generation: number;
  private configJson: string | undefined;
  private configHash: string | undefined;
  private closed = false;

  private constructor(options: QueuePoolOptions, clients: Redis[]) {
    this.url = options.url;
    this.queueName = options.queueName ?? DEFAULT_QUEUE_NAME;
    this.runId = options.runId ?? `r${randomBytes(6).toString('hex')}`;
    this.shardSize = Math.max(1, Math.floor(options.shardSize ?? 8));
    this.maxAttempts = Math.max(1, Math.floor(options.maxAttempts ?? 3));
    this.generation = options.firstGeneration ?? 0;
    this.livenessMs = options.livenessMs ?? 30_000;
    this.clients = clients;
    const [forQueue, forEvents, control] = clients as [Redis, Redis, Redis];
    this.control = control;
    this.queue = new Queue(this.queueName, { connection: forQueue });
    this.events = new QueueEvents(this.queueName, { connection: forEvents });
    this.heartbeat = setInterval(() => void this.touch().catch(() => {}), Math.max(100, this.livenessMs / 3));
    this.heartbeat.unref();
  }

  /** Connects (failing fast with a clear message if Redis is unreachable) and marks the run live. */
  static async connect(options: QueuePoolOptions): Promise<QueuePool> {
    await checkRedis(options.url);
    const pool = new QueuePool(options, [redisClient(options.url), redisClient(options.url), redisClient(options.url)]);
    await Promise.all([pool.queue.waitUntilReady(), pool.events.waitUntilReady()]);
    await pool.touch();
    return pool;
  }

  private get key(): string {
    return runKeyOf(this.queueName, this.runId);
  }

  private async touch(): Promise<void> {
    await this.control.set(this.key, '1', 'PX', this.livenessMs);
  }

  /** The number of `worker:serve` processes connected to the queue now. */
  async workersServing(): Promise<number> {
    return this.queue.getWorkersCount();
  }

  configure(config: ExperimentConfig): void {
    // Workers never need the seed genomes, which can be large.
    this.configJson = JSON.stringify({ ...config, initialPopulation: [] });
    this.configHash = hashConfig(this.configJson);
  }

  async evaluate(genomes: readonly Genome[], options: EvaluateOptions = {}): Promise<WorkerEvaluation[]> {
    if (this.closed) throw new PoolFailure('the pool is closed');
    const config = this.configJson;
    const configHash = this.configHash;
    if (config === undefined || configHash === undefined) throw new PoolFailure('configure() the pool before evaluate()');
    const generation = this.generation++;
    if (genomes.length === 0) return [];
    const signal = options.signal;
    if (signal?.aborted) throw abortError();
    const shards = Math.ceil(genomes.length / this.shardSize);
    const jobs: ShardJob[] = [];
    for (let s = 0; s < shards; s++) {
      const start = Math.floor((s * genomes.length) / shards);
      const end = Math.floor(((s + 1) * genomes.length) / shards);
      jobs.push({
        v: QUEUE_PROTOCOL_VERSION,
        runId: this.runId,
        generation,
        shard: s,
        start,
        count: end - start,
        config,
        configHash,
        genomes: encodeGenomes(genomes, start, end),
        recordClip: options.recordClip ?? false,
      });
    }
    const added = performance.now();
    const queued = await this.queue.addBulk(
      jobs.map((data) => ({
        name: SHARD_JOB_NAME,
        data,
        opts: {
          jobId: jobIdOf(data.runId, data.generation, data.shard),
          attempts: this.maxAttempts,
          removeOnComplete: { age: 600 },
          removeOnFail: { age: 24 * 3600 },
        },
      })),
    );
    const results: WorkerEvaluation[] = new Array(genomes.length);
    const timings: ShardTiming[] = [];
    const waits = queued.map(async (job, s) => {
      const data = jobs[s]!;
      let value: unknown;
      try {
        value = await job.waitUntilFinished(this.events);
      } catch (error) {
        throw new PoolFailure(
          `shard ${s} of generation ${generation} (genomes ${data.start}..${data.start + data.count - 1}) failed on the queue after ${await attemptsOf(this.queue, job, this.maxAttempts)} attempts (last: ${(error as Error).message.replace(/\s*\n\s*/g, ' ')}); stopping`,
        );
      }
      const roundTripMs = performance.now() - added;
      const parsed = shardResultSchema.safeParse(typeof value === 'string' ? JSON.parse(value) : value);
      if (!parsed.success) throw new PoolFailure(`shard ${s} of generation ${generation}: invalid result from the queue: ${formatZodIssues(parsed.error)}`);
      const result = parsed.data;
      if (result.runId !== this.runId || result.generation !== generation || result.shard !== s || result.configHash !== configHash) {
        throw new PoolFailure(
          `shard ${s} of generation ${generation}: a result for run ${result.runId} generation ${result.generation} shard ${result.shard} came back; refused`,
        );
      }
      let evaluations: WorkerEvaluation[];
      try {
        evaluations = decodeResults(result.results);
      } catch (error) {
        throw new PoolFailure(`shard ${s} of generation ${generation}: invalid results from ${result.worker}: ${(error as Error).message}`);
      }
      if (evaluations.length !== data.count) throw new PoolFailure(`a worker returned ${evaluations.length} results for ${data.count} genomes`);
      evaluations.forEach((evaluation, i) => (results[data.start + i] = evaluation));
      timings[s] = { roundTripMs, evaluationMs: result.evaluationMs, worker: result.worker };
    });
    const all = Promise.all(waits);
    if (signal === undefined) {
      await all;
    } else {
      await new Promise<void>((resolve, reject) => {
        const onAbort = () => {
          void this.drop(queued);
          reject(abortError());
        };
        signal.addEventListener('abort', onAbort, { once: true });
        all.then(() => resolve(), reject).finally(() => signal.removeEventListener('abort', onAbort));
      });
    }
    this.lastTimings = timings;
    return results;
  }

  /** Removes what is still waiting of these jobs (active ones finish on their workers; their results are never read). */
  private async drop(jobs: Job[]): Promise<void> {
    await Promise.all(jobs.map((job) => job.remove().catch(() => {})));
  }

  async close(): Promise<void> {
    if (this.closed) return;
    this.closed = true;
    clearInterval(this.heartbeat);
    try {
      await this.control.del(this.key);
    } catch {
      // Redis gone: the key expires by itself.
    }
    await this.events.close().catch(() => {});
    await this.queue.close().catch(() => {});
    for (const client of this.clients) client.disconnect();
  }
}

async function attemptsOf(queue: Queue, job: Job, fallback: number): Promise<number> {
  try {
    const state = job.id === undefined ? undefined : await queue.getJob(job.id);
    return state?.attemptsMade ?? fallback;
  } catch {
    return fallback;
  }
}

function abortError(): Error {
  const error = new Error('the evaluation was cancelled');
  error.name = 'AbortError';
  return error;
}
