import { setImmediate } from 'node:timers';
import type { Db } from './open.js';

export interface GroupCommitOptions {
  /** Most units in one transaction; the rest wait for the next one (default 256). */
  maxUnits?: number;
}

interface Unit {
  work: () => unknown;
  resolve: (value: unknown) => void;
  reject: (error: unknown) => void;
}

/** Transactions and units committed so far (the benchmark prints units per transaction). */
export interface GroupCommitStats {
  transactions: number;
  units: number;
}

/**
 * Group commit: the write units queued during one turn of the event loop
 * run together at its end (setImmediate), in arrival order, in one
 * BEGIN IMMEDIATE transaction, each inside its own savepoint; every unit's
 * promise settles once that transaction has committed.
 *
 * Why: under load most of a rating's database time is the commit itself
 * (locks, WAL frame headers and writes), not its statements, and the pages
 * a rating touches (the task table's last leaf, the queue index, the
 * sequence row) are the same for the requests that arrive together. A
 * unit that throws is rolled back to its savepoint alone and rejects with
 * its error; the others still commit. Should the commit fail, every unit
 * of that transaction rejects and nothing of it is stored. So a caller
 * answers only after its change is durable (what the SIGKILL test checks),
 * and no transaction stays open between turns, so other writes on the
 * connection run as before.
 *
 * The work must be synchronous and must not start or end a transaction of
 * its own other than through better-sqlite3's db.transaction (which nests
 * as a savepoint). setImmediate comes from node:timers, so tests that fake
 * the global timers do not stall every write.
 */
export class GroupCommit {
  private readonly queue: Unit[] = [];
  private scheduled = false;
  private readonly maxUnits: number;
  private readonly begin;
  private readonly commit;
  private readonly rollback;
  private readonly savepoint;
  private readonly release;
  private readonly rollbackTo;
  private readonly rollbackListeners: (() => void)[] = [];
  private idleWaiters: (() => void)[] = [];
  readonly stats: GroupCommitStats = { transactions: 0, units: 0 };

  constructor(
    private readonly db: Db,
    options: GroupCommitOptions = {},
  ) {
    this.maxUnits = options.maxUnits ?? 256;
    if (!Number.isInteger(this.maxUnits) || this.maxUnits < 1) throw new RangeError(`maxUnits must be a positive integer, got ${this.maxUnits}`);
    this.begin = db.prepare('BEGIN IMMEDIATE');
    this.commit = db.prepare('COMMIT');
    this.rollback = db.prepare('ROLLBACK');
    this.savepoint = db.prepare('SAVEPOINT group_commit_unit');
    this.release = db.prepare('RELEASE group_commit_unit');
    this.rollbackTo = db.prepare('ROLLBACK TO group_commit_unit');
  }

  /** Queues `work`; resolves with its result once committed, rejects with its error or the commit's. */
  run<T>(work: () => T): Promise<T> {
    return new Promise<T>((resolve, reject) => {
      this.queue.push({ work, resolve: resolve as (value: unknown) => void, reject });
      if (!this.scheduled) {
        this.scheduled = true;
        setImmediate(this.flush);
      }
    });
  }

  /**
   * Calls `listener` synchronously whenever work that ran is undone (a
   * unit rolled back to its savepoint, or a whole transaction rolled back),
   * before the next unit runs: for state kept in memory beside the database.
   */
  onRollback(listener: () => void): void {
    this.rollbackListeners.push(listener);
  }

  /** Units waiting for their transaction. */
  get pending(): number {
    return this.queue.length;
  }

  /** Resolves once no unit is waiting (before closing the database). */
  idle(): Promise<void> {
    if (!this.scheduled) return Promise.resolve();
    return new Promise((resolve) => this.idleWaiters.push(resolve));
  }

  private rolledBack(): void {
    for (const listener of this.rollbackListeners) listener();
  }

  private readonly flush = (): void => {
    const units = this.queue.splice(0, this.maxUnits);
    this.scheduled = this.queue.length > 0;
    if (this.scheduled) setImmediate(this.flush);
    try {
      this.runTransaction(units);
    } finally {
      if (!this.scheduled) {
        const waiters = this.idleWaiters;
        this.idleWaiters = [];
        for (const resolve of waiters) resolve();
      }
    }
  };

  private runTransaction(units: Unit[]): void {
    if (this.db.inTransaction) {
      // Someone left a transaction open: committing it here would make their changes ours.
      const error = new Error('group commit found a transaction already open on the connection');
      for (const unit of units) unit.reject(error);
      return;
    }
    let done: Array<[Unit, unknown]> = [];
    let open = false;
    let next = 0;
    try {
      for (; next < units.length; next++) {
        const unit = units[next]!;
        if (!open) {
          this.begin.run(); // e.g. SQLITE_BUSY after the busy timeout: the catch below fails this unit and the rest
          open = true;
        }
        this.savepoint.run();
        let value: unknown;
        try {
          value = unit.work();
          if (isThenable(value)) {
            value.then(undefined, () => {}); // its own rejection is answered by ours
            throw new TypeError('group commit work must be synchronous');
          }
          this.release.run();
        } catch (error) {
          if (this.db.inTransaction) {
            this.rollbackTo.run();
            this.release.run();
          } else {
            // SQLite rolled the whole transaction back (e.g. SQLITE_FULL): the units before this one are gone too.
            for (const [earlier] of done) earlier.reject(error);
            done = [];
            open = false;
          }
          this.rolledBack();
          unit.reject(error);
          continue;
        }
        done.push([unit, value]);
      }
      if (!open) return;
      this.commit.run();
    } catch (error) {
      // BEGIN, a savepoint statement or COMMIT failed: nothing of this transaction stays.
      if (this.db.open && this.db.inTransaction) {
        try {
          this.rollback.run();
        } catch {
          // the connection is beyond rolling back; SQLite discards the transaction when it closes
        }
      }
      this.rolledBack();
      for (const [unit] of done) unit.reject(error);
      for (const unit of units.slice(next)) unit.reject(error); // units[next] had not finished: it is never in `done`
      return;
    }
    this.stats.transactions++;
    this.stats.units += done.length;
    for (const [unit, value] of done) unit.resolve(value);
  }
}

function isThenable(value: unknown): value is PromiseLike<unknown> {
  return (typeof value === 'object' || typeof value === 'function') && value !== null && typeof (value as { then?: unknown }).then === 'function';
}
