import { setImmediate } from 'node:timers';

/** One unit's outcome in a batch: its value, or the error it alone rejects with. */
export type Settled<T> = { ok: true; value: T } | { ok: false; error: unknown };

export const settledValue = <T>(value: T): Settled<T> => ({ ok: true, value });
export const settledError = <T>(error: unknown): Settled<T> => ({ ok: false, error });

export interface BatcherOptions {
  /** Batches under way at once (default 2): while they are, new units wait and join the next one. */
  maxInFlight?: number;
  /** Most units in one batch (default 256). */
  maxUnits?: number;
}

interface Unit<I, O> {
  input: I;
  resolve: (value: O) => void;
  reject: (error: unknown) => void;
}

/**
 * Group commit for PostgreSQL: the units queued during one turn of the
 * event loop go to the database together, as one statement of `execute`
 * (one round trip, one transaction, however many units), in arrival order.
 * At most `maxInFlight` batches are under way; units that arrive meanwhile
 * wait and form the next batch, so batches grow with the load and the
 * database sees a few large statements instead of many small ones. Each
 * unit settles with its own outcome once its batch's statement has
 * returned (committed); should `execute` throw, every unit of that batch
 * rejects with its error.
 *
 * setImmediate comes from node:timers, so tests that fake the global timers
 * do not stall the writes.
 */
export class PgBatcher<I, O> {
  private readonly queue: Unit<I, O>[] = [];
  private scheduled = false;
  private inFlight = 0;
  private readonly maxInFlight: number;
  private readonly maxUnits: number;
  private idleWaiters: (() => void)[] = [];

  constructor(
    private readonly execute: (inputs: I[]) => Promise<Settled<O>[]>,
    options: BatcherOptions = {},
  ) {
    this.maxInFlight = options.maxInFlight ?? 2;
    this.maxUnits = options.maxUnits ?? 256;
    if (!Number.isInteger(this.maxInFlight) || this.maxInFlight < 1) throw new RangeError(`maxInFlight must be a positive integer, got ${this.maxInFlight}`);
    if (!Number.isInteger(this.maxUnits) || this.maxUnits < 1) throw new RangeError(`maxUnits must be a positive integer, got ${this.maxUnits}`);
  }

  /** Queues `input`; settles with its outcome in the batch it joins. */
  run(input: I): Promise<O> {
    return new Promise<O>((resolve, reject) => {
      this.queue.push({ input, resolve, reject });
      this.schedule();
    });
  }

  /** Resolves once no unit is waiting or under way. */
  idle(): Promise<void> {
    if (this.queue.length === 0 && this.inFlight === 0) return Promise.resolve();
    return new Promise((resolve) => this.idleWaiters.push(resolve));
  }

  private schedule(): void {
    if (this.scheduled || this.queue.length === 0 || this.inFlight >= this.maxInFlight) return;
    this.scheduled = true;
    setImmediate(this.flush);
  }

  private readonly flush = (): void => {
    this.scheduled = false;
    if (this.inFlight >= this.maxInFlight || this.queue.length === 0) return;
    const units = this.queue.splice(0, this.maxUnits);
    this.inFlight++;
    void this.runBatch(units).finally(() => {
      this.inFlight--;
      this.schedule();
      if (this.inFlight === 0 && this.queue.length === 0) {
        const waiters = this.idleWaiters;
        this.idleWaiters = [];
        for (const resolve of waiters) resolve();
      }
    });
    this.schedule();
  };

  private async runBatch(units: Unit<I, O>[]): Promise<void> {
    let results: Settled<O>[];
    try {
      results = await this.execute(units.map((unit) => unit.input));
      if (results.length !== units.length) throw new Error(`a batch of ${units.length} units settled ${results.length}`);
    } catch (error) {
      for (const unit of units) unit.reject(error);
      return;
    }
    units.forEach((unit, i) => {
      const result = results[i]!;
      if (result.ok) unit.resolve(result.value);
      else unit.reject(result.error);
    });
  }
}
