import type { ExperimentConfig, Genome } from '@crowdanim/core/sim';
import { fromWorkerSchema, type ToWorker, type WorkerEvaluation } from './protocol.js';
import { formatZodIssues } from '@crowdanim/core/schema';

/** What a pool needs of one worker, whatever the platform. */
export interface WorkerHandle {
  post(message: ToWorker, transfer?: ArrayBuffer[]): void;
  terminate(): void;
}

export interface WorkerEvents {
  onMessage(data: unknown): void;
  /** The worker died (error event, exit, failed to load). */
  onFailure(reason: string): void;
}

export type WorkerFactory = (events: WorkerEvents) => WorkerHandle;

export interface PoolOptions {
  /** Number of workers (default: one). */
  workers?: number;
  /**
   * Shards per worker and generation (default 2): more shards balance
   * episodes that end early against ones that run to the end.
   */
  shardsPerWorker?: number;
  /** A shard running longer than this (ms) counts as hung: its worker is replaced and the shard re-run (default 120 000). */
  shardTimeoutMs?: number;
  /** Attempts per shard before the evaluation fails (default 3). */
  maxAttempts?: number;
}

export interface EvaluateOptions {
  recordClip?: boolean;
  signal?: AbortSignal;
}

export class PoolFailure extends Error {
  override readonly name = 'PoolFailure';
}

interface Shard {
  evaluation: PendingEvaluation;
  start: number;
  end: number;
  attempts: number;
  lastFailure?: string;
}

interface PendingEvaluation {
  genomes: readonly Genome[];
  results: (WorkerEvaluation | undefined)[];
  remaining: number;
  recordClip: boolean;
  configId: number;
  config: ExperimentConfig;
  resolve(results: WorkerEvaluation[]): void;
  reject(error: Error): void;
  settled: boolean;
}

interface Slot {
  handle: WorkerHandle;
  configuredId: number;
  shard?: Shard;
  jobId?: number;
  timer?: ReturnType<typeof setTimeout>;
  /** Loaded and listening: shards go only to ready workers, so loading time never counts as hanging. */
  ready: boolean;
  dead: boolean;
}

/**
 * Evaluates populations on a set of workers. A generation is split into
 * contiguous shards and the results are put back in order, so the outcome
 * is identical, bit for bit, whatever the number of workers. A worker that
 * crashes or hangs is replaced and its shard re-run.
 */
export class EvaluationPool {
  readonly size: number;
  private readonly factory: WorkerFactory;
  private readonly shardsPerWorker: number;
  private readonly shardTimeoutMs: number;
  private readonly maxAttempts: number;
  private readonly slots: Slot[] = [];
  private readonly queue: Shard[] = [];
  private config: ExperimentConfig | undefined;
  private configId = 0;
  private nextJobId = 1;
  private isPaused = false;
  private closed = false;
  /** Workers replaced after a crash, hang or cancel. */
  restarts = 0;

  constructor(factory: WorkerFactory, options: PoolOptions = {}) {
    this.factory = factory;
    this.size = Math.max(1, Math.floor(options.workers ?? 1));
    this.shardsPerWorker = Math.max(1, Math.floor(options.shardsPerWorker ?? 2));
    this.shardTimeoutMs = options.shardTimeoutMs ?? 120_000;
    this.maxAttempts = Math.max(1, options.maxAttempts ?? 3);
    for (let i = 0; i < this.size; i++) this.slots.push(this.spawn());
  }

  /** Sets the experiment the following evaluations belong to. */
  configure(config: ExperimentConfig): void {
    // Workers never need the seed genomes, which can be large.
    this.config = { ...config, initialPopulation: [] };
    this.configId++;
  }

  get paused(): boolean {
    return this.isPaused;
  }

  /** Stops handing out shards; running shards finish. */
  pause(): void {
    this.isPaused = true;
  }

  resume(): void {
    this.isPaused = false;
    this.dispatch();
  }

  evaluate(genomes: readonly Genome[], options: EvaluateOptions = {}): Promise<WorkerEvaluation[]> {
    if (this.closed) return Promise.reject(new PoolFailure('the pool is closed'));
    const config = this.config;
    if (!config) return Promise.reject(new PoolFailure('configure() the pool before evaluate()'));
    if (genomes.length === 0) return Promise.resolve([]);
    const signal = options.signal;
    if (signal?.aborted) return Promise.reject(abortError());
    return new Promise<WorkerEvaluation[]>((resolve, reject) => {
      const evaluation: PendingEvaluation = {
        genomes,
        results: new Array(genomes.length),
        remaining: genomes.length,
        recordClip: options.recordClip ?? false,
        configId: this.configId,
        config,
        resolve,
        reject,
        settled: false,
      };
      const shards = Math.min(genomes.length, this.size * this.shardsPerWorker);
      for (let s = 0; s < shards; s++) {
        const start = Math.floor((s * genomes.length) / shards);
        const end = Math.floor(((s + 1) * genomes.length) / shards);
        this.queue.push({ evaluation, start, end, attempts: 0 });
      }
      signal?.addEventListener('abort', () => this.fail(evaluation, abortError(), true), { once: true });
      this.dispatch();
    });
  }

  async close(): Promise<void> {
    this.closed = true;
    for (const shard of this.queue.splice(0)) this.fail(shard.evaluation, new PoolFailure('the pool was closed'), false);
    for (const slot of this.slots) {
      if (slot.shard) this.fail(slot.shard.evaluation, new PoolFailure('the pool was closed'), false);
      this.retire(slot);
    }
  }

  private spawn(): Slot {
    const slot: Slot = { handle: undefined as unknown as WorkerHandle, configuredId: -1, ready: false, dead: false };
    slot.handle = this.factory({
      onMessage: (data) => this.onMessage(slot, data),
      onFailure: (reason) => this.onWorkerFailure(slot, reason),
    });
    return slot;
  }

  private dispatch(): void {
    if (this.isPaused || this.closed || !this.config) return;
    for (const slot of this.slots) {
      if (slot.shard || slot.dead || !slot.ready) continue;
      const shard = this.queue.shift();
      if (!shard) return;
      this.start(slot, shard);
    }
  }

  private start(slot: Slot, shard: Shard): void {
    const evaluation = shard.evaluation;
    const length = evaluation.genomes[shard.start]!.length;
    const count = shard.end - shard.start;
    const packed = new Float32Array(count * length);
    for (let i = 0; i < count; i++) packed.set(evaluation.genomes[shard.start + i]!, i * length);
    if (slot.configuredId !== evaluation.configId) {
      // The evaluation's own config: configure() may have moved on while it waited in the queue.
      slot.handle.post({ type: 'configure', config: evaluation.config, configId: evaluation.configId });
      slot.configuredId = evaluation.configId;
    }
    const jobId = this.nextJobId++;
    slot.shard = shard;
    slot.jobId = jobId;
    shard.attempts++;
    slot.timer = setTimeout(() => this.replace(slot, `a shard ran longer than ${this.shardTimeoutMs} ms`), this.shardTimeoutMs);
    slot.handle.post(
      { type: 'evaluate', jobId, configId: evaluation.configId, count, genomes: packed, recordClip: evaluation.recordClip },
      [packed.buffer],
    );
  }

  private onMessage(slot: Slot, data: unknown): void {
    if (slot.dead) return;
    const parsed = fromWorkerSchema.safeParse(data);
    if (!parsed.success) {
      this.replace(slot, `invalid message from worker: ${formatZodIssues(parsed.error)}`);
      return;
    }
    const message = parsed.data;
    if (message.type === 'ready') {
      slot.ready = true;
      this.dispatch();
      return;
    }
    if (message.type === 'configured') return;
    if (message.jobId !== slot.jobId || !slot.shard) return;
    const shard = slot.shard;
    this.finish(slot);
    if (message.type === 'failed') {
      // An exception inside an episode is deterministic: running it again cannot help.
      this.fail(shard.evaluation, new PoolFailure(`evaluation failed in a worker: ${message.message}`), false);
    } else if (message.results.length !== shard.end - shard.start) {
      this.fail(shard.evaluation, new PoolFailure(`a worker returned ${message.results.length} results for ${shard.end - shard.start} genomes`), false);
    } else {
      const evaluation = shard.evaluation;
      if (!evaluation.settled) {
        message.results.forEach((result, i) => (evaluation.results[shard.start + i] = result));
        evaluation.remaining -= message.results.length;
        if (evaluation.remaining === 0) {
          evaluation.settled = true;
          evaluation.resolve(evaluation.results as WorkerEvaluation[]);
        }
      }
    }
    this.dispatch();
  }

  private onWorkerFailure(slot: Slot, reason: string): void {
    if (slot.dead) return;
    this.replace(slot, reason);
  }

  /** Terminates a crashed or hung worker, starts a new one and re-queues its shard. */
  private replace(slot: Slot, reason: string): void {
    const shard = slot.shard;
    this.finish(slot);
    this.retire(slot);
    if (this.closed) return;
    this.restarts++;
    const index = this.slots.indexOf(slot);
    if (index >= 0) this.slots[index] = this.spawn();
    if (shard && !shard.evaluation.settled) {
      shard.lastFailure = reason;
      if (shard.attempts >= this.maxAttempts) {
        this.fail(
          shard.evaluation,
          new PoolFailure(`genomes ${shard.start}..${shard.end - 1} failed ${shard.attempts} times (last: ${reason}); stopping`),
          true,
        );
      } else {
        this.queue.unshift(shard);
      }
    }
    this.dispatch();
  }

  private finish(slot: Slot): void {
    if (slot.timer !== undefined) clearTimeout(slot.timer);
    slot.timer = undefined;
    slot.shard = undefined;
    slot.jobId = undefined;
  }

  private retire(slot: Slot): void {
    slot.dead = true;
    try {
      slot.handle.terminate();
    } catch {
      // Already gone.
    }
  }

  /** Rejects an evaluation, drops its queued shards and, if asked, stops its running ones at once. */
  private fail(evaluation: PendingEvaluation, error: Error, stopRunning: boolean): void {
    if (evaluation.settled) return;
    evaluation.settled = true;
    for (let i = this.queue.length - 1; i >= 0; i--) if (this.queue[i]!.evaluation === evaluation) this.queue.splice(i, 1);
    if (stopRunning) {
      for (const slot of [...this.slots]) {
        if (slot.shard?.evaluation !== evaluation) continue;
        slot.shard = undefined;
        this.replace(slot, 'cancelled');
      }
    }
    evaluation.reject(error);
  }
}

function abortError(): Error {
  const error = new Error('the evaluation was cancelled');
  error.name = 'AbortError';
  return error;
}
