import type { Worker } from 'node:worker_threads';
import { spawnTsWorker } from '../threads/spawn.js';
import { ResimBusyError, ResimFailedError, ResimRejectedError, ResimTimeoutError } from './errors.js';
import { workerMessageSchema, type JobMessage, type WorkerData } from './messages.js';

export interface ResimJob {
  /** An ExperimentConfig (validated again in the worker by core). */
  config: unknown;
  /** Little-endian float32 bytes. */
  genome: Uint8Array;
}

export interface ResimResult {
  fitness: number;
  terms: Record<string, number>;
  clip: Uint8Array;
  steps: number;
  /** Episode time in the worker (ms). */
  ms: number;
}

export interface ResimPoolOptions {
  /** Worker threads (default 1). */
  size?: number;
  /** Longest a job may run once a worker has it (ms, default 10 000). */
  timeoutMs?: number;
  /** Jobs waiting for a worker beyond which new jobs are refused (default 32). */
  maxQueue?: number;
  /** Warm-up episodes each worker runs before it takes jobs (default 0). */
  warmup?: number;
  /** Called with a worker's unexpected error (for logging). */
  onWorkerError?: (error: Error) => void;
}

interface Pending {
  id: number;
  job: ResimJob;
  resolve: (result: ResimResult) => void;
  reject: (error: Error) => void;
}

interface Slot {
  worker: Worker;
  ready: boolean;
  current: Pending | undefined;
  timer: NodeJS.Timeout | undefined;
}

const ENTRY = new URL('./worker.ts', import.meta.url);
/** A worker that dies this many times in a row before it is ready means the pool cannot work. */
const MAX_FAILED_STARTS = 3;

/**
 * A small fixed pool of worker threads that re-simulate genomes with core,
 * off the event loop: a FIFO queue, one job per worker at a time, and a time
 * limit per job (an overrunning worker is terminated and replaced).
 */
export class ResimPool {
  readonly size: number;
  readonly timeoutMs: number;
  readonly maxQueue: number;
  private readonly warmup: number;
  private readonly onWorkerError: ((error: Error) => void) | undefined;
  private readonly slots = new Set<Slot>();
  private readonly queue: Pending[] = [];
  private nextId = 0;
  private failedStarts = 0;
  private closed = false;
  private broken: Error | undefined;
  private readyWaiters: { resolve: () => void; reject: (error: Error) => void }[] = [];

  constructor(options: ResimPoolOptions = {}) {
    this.size = options.size ?? 1;
    this.timeoutMs = options.timeoutMs ?? 10_000;
    this.maxQueue = options.maxQueue ?? 32;
    this.warmup = options.warmup ?? 0;
    this.onWorkerError = options.onWorkerError;
    if (!Number.isInteger(this.size) || this.size < 1) throw new Error(`pool size must be a positive integer, got ${this.size}`);
    for (let i = 0; i < this.size; i++) this.spawn();
  }

  /** Resolves once every worker has loaded core and warmed up. */
  ready(): Promise<void> {
    if (this.broken) return Promise.reject(this.broken);
    if (this.allReady()) return Promise.resolve();
    return new Promise((resolve, reject) => this.readyWaiters.push({ resolve, reject }));
  }

  /** Jobs waiting plus jobs running. */
  get load(): number {
    let running = 0;
    for (const slot of this.slots) if (slot.current) running++;
    return running + this.queue.length;
  }

  run(job: ResimJob): Promise<ResimResult> {
    if (this.closed) return Promise.reject(new ResimFailedError('the re-simulation pool is closed'));
    if (this.broken) return Promise.reject(new ResimFailedError(this.broken.message));
    if (this.queue.length >= this.maxQueue) {
      return Promise.reject(new ResimBusyError(`${this.queue.length} re-simulations are already waiting; try again shortly`));
    }
    return new Promise<ResimResult>((resolve, reject) => {
      this.queue.push({ id: this.nextId++, job, resolve, reject });
      this.dispatch();
    });
  }

  /** Terminates the workers; queued and running jobs fail. */
  async close(): Promise<void> {
    if (this.closed) return;
    this.closed = true;
    const error = new ResimFailedError('the re-simulation pool is closed');
    for (const pending of this.queue.splice(0)) pending.reject(error);
    const terminations: Promise<number>[] = [];
    for (const slot of this.slots) {
      if (slot.timer) clearTimeout(slot.timer);
      slot.current?.reject(error);
      slot.current = undefined;
      terminations.push(slot.worker.terminate());
    }
    this.slots.clear();
    for (const waiter of this.readyWaiters.splice(0)) waiter.reject(error);
    await Promise.all(terminations);
  }

  private allReady(): boolean {
    if (this.slots.size < this.size) return false;
    for (const slot of this.slots) if (!slot.ready) return false;
    return true;
  }

  private spawn(): void {
    const data: Omit<WorkerData, 'entry'> = { warmup: this.warmup };
    const worker: Worker = spawnTsWorker(ENTRY, data);
    const slot: Slot = { worker, ready: false, current: undefined, timer: undefined };
    this.slots.add(slot);
    worker.on('message', (raw: unknown) => this.onMessage(slot, raw));
    worker.on('error', (error: Error) => {
      this.onWorkerError?.(error);
      this.retire(slot, new ResimFailedError(`the re-simulation worker failed: ${error.message}`));
    });
    worker.on('exit', (code) => this.retire(slot, new ResimFailedError(`the re-simulation worker exited with code ${code}`)));
  }

  private onMessage(slot: Slot, raw: unknown): void {
    const parsed = workerMessageSchema.safeParse(raw);
    if (!parsed.success) {
      this.onWorkerError?.(new Error(`malformed message from a re-simulation worker: ${parsed.error.message}`));
      return;
    }
    const message = parsed.data;
    if (message.type === 'ready') {
      slot.ready = true;
      this.failedStarts = 0;
      if (this.allReady()) for (const waiter of this.readyWaiters.splice(0)) waiter.resolve();
      this.dispatch();
      return;
    }
    const pending = slot.current;
    if (!pending || pending.id !== message.id) return;
    if (slot.timer) clearTimeout(slot.timer);
    slot.current = undefined;
    slot.timer = undefined;
    if (message.type === 'result') {
      pending.resolve({ fitness: message.fitness, terms: message.terms, clip: message.clip, steps: message.steps, ms: message.ms });
    } else {
      pending.reject(new ResimRejectedError(message.message));
    }
    this.dispatch();
  }

  /** A worker is gone (error, exit, or terminated on a timeout): fail its job and start another. */
  private retire(slot: Slot, error: Error): void {
    if (!this.slots.delete(slot)) return;
    if (slot.timer) clearTimeout(slot.timer);
    slot.current?.reject(error);
    slot.current = undefined;
    if (this.closed) return;
    if (!slot.ready && ++this.failedStarts >= MAX_FAILED_STARTS) {
      this.broken = new Error(`re-simulation workers failed to start ${MAX_FAILED_STARTS} times: ${error.message}`);
      for (const pending of this.queue.splice(0)) pending.reject(new ResimFailedError(this.broken.message));
      for (const waiter of this.readyWaiters.splice(0)) waiter.reject(this.broken);
      return;
    }
    this.spawn();
  }

  private dispatch(): void {
    for (const slot of this.slots) {
      if (this.queue.length === 0) return;
      if (!slot.ready || slot.current) continue;
      const pending = this.queue.shift()!;
      slot.current = pending;
      slot.timer = setTimeout(() => {
        slot.current = undefined;
        slot.timer = undefined;
        pending.reject(new ResimTimeoutError(`re-simulation took longer than ${this.timeoutMs} ms`));
        // Out of the pool at once (a replacement starts), then stopped.
        this.retire(slot, new ResimFailedError('terminated after a timeout'));
        void slot.worker.terminate();
      }, this.timeoutMs);
      const message: JobMessage = { type: 'job', id: pending.id, config: pending.job.config, genome: pending.job.genome };
      slot.worker.postMessage(message);
    }
  }
}
