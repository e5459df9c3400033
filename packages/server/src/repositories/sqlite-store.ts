import type { Db } from '../db/open.js';
import { voteStanding } from '../domain/wilson.js';
import { notFound } from '../errors.js';
import { createRepositories, type Repositories } from './index.js';
import type { AdminChange, AdminLogEntryInput, Async, FitResult, FitSnapshot, NewCritic, Store } from './store.js';
import type { NewSolutionRow } from './solutions.js';

/**
 * The synchronous repository's methods as promises. A thrown error becomes a
 * rejection. The statement has run by the time the promise exists, so the
 * engine's work stays synchronous (and cheap) under the async interface.
 */
function asAsync<T extends object>(target: T): Async<T> {
  return new Proxy(target, {
    get(object, key, receiver) {
      const value: unknown = Reflect.get(object, key, receiver);
      if (typeof value !== 'function') return value;
      return (...args: unknown[]) => {
        try {
          return Promise.resolve((value as (...a: unknown[]) => unknown).apply(object, args));
        } catch (error) {
          return Promise.reject(error instanceof Error ? error : new Error(String(error)));
        }
      };
    },
  }) as unknown as Async<T>;
}

/** Runs a synchronous function and answers with a promise of its result or error. */
function settle<T>(work: () => T): Promise<T> {
  try {
    return Promise.resolve(work());
  } catch (error) {
    return Promise.reject(error instanceof Error ? error : new Error(String(error)));
  }
}

/** The SQLite store: one connection, the prepared statements of this folder, each multi-statement operation one IMMEDIATE transaction. */
export class SqliteStore implements Store {
  readonly engine = 'sqlite' as const;
  /** The synchronous repositories (the rating loop's group commit, commands, tests). */
  readonly repos: Repositories;
  readonly meta;
  readonly raters;
  readonly solutions;
  readonly ratings;
  readonly tasks;
  readonly critics;
  readonly adminLog;
  readonly pairVotes;
  private readonly running = new Set<string>();

  constructor(readonly db: Db) {
    this.repos = createRepositories(db);
    this.meta = asAsync(this.repos.meta);
    this.raters = asAsync(this.repos.raters);
    this.solutions = asAsync(this.repos.solutions);
    this.ratings = asAsync(this.repos.ratings);
    this.tasks = asAsync(this.repos.tasks);
    this.critics = asAsync(this.repos.critics);
    this.adminLog = asAsync(this.repos.adminLog);
    this.pairVotes = asAsync(this.repos.pairVotes);
  }

  get open(): boolean {
    return this.db.open;
  }

  adminAct(change: AdminChange, entry: AdminLogEntryInput): Promise<number> {
    const { solutions, ratings, raters, adminLog } = this.repos;
    return settle(() =>
      this.db
        .transaction(() => {
          if (change.kind === 'ban') {
            if (raters.isBanned(change.raterId) === undefined) throw notFound(`no rater ${change.raterId}`);
            raters.setBanned(change.raterId, change.banned);
          } else {
            if (!solutions.exists(change.solutionId)) throw notFound(`no solution ${change.solutionId}`);
            if (change.kind === 'hidden') solutions.setHidden(change.solutionId, change.hidden);
            else {
              solutions.setGold(change.solutionId, change.gold);
              ratings.setGoldForSolution(change.solutionId, change.gold !== null);
              const { counted, gold } = ratings.sumsForSolution(change.solutionId);
              solutions.setAggregates(change.solutionId, counted, gold, voteStanding(counted.sum, counted.count));
            }
          }
          return adminLog.insert(entry.at, entry.via, entry.action, entry.target, entry.detail);
        })
        .immediate(),
    );
  }

  fitSnapshot(): Promise<FitSnapshot> {
    const { ratings, solutions, raters, pairVotes } = this.repos;
    // One read transaction: one snapshot of votes, gold and bans (another process may write meanwhile).
    return settle(() =>
      this.db.transaction(() => ({
        votes: ratings.allForFit(),
        goldPairAnswers: pairVotes.goldAnswers(),
        goldLabels: solutions.goldLabels(),
        bannedIds: raters.bannedIds(),
      }))(),
    );
  }

  storeFit(result: FitResult): Promise<void> {
    const { solutions, raters } = this.repos;
    return settle(() =>
      this.db.transaction(() => {
        if (result.clear) {
          solutions.clearWeighted();
          raters.clearFit();
        }
        for (const [id, weighted] of result.weighted) solutions.setWeighted(id, weighted);
        for (const [id, reliability, downWeighted] of result.raters) raters.setFit(id, reliability, downWeighted);
      })(),
    );
  }

  storeDemo(rows: { row: NewSolutionRow; gold: 0 | 1 | undefined }[], marker: { key: string; value: string }): Promise<number> {
    const { meta, solutions } = this.repos;
    return settle(() =>
      this.db
        .transaction(() => {
          if (meta.get(marker.key) !== undefined) return 0;
          for (const { row, gold } of rows) {
            const id = solutions.insert(row);
            if (gold !== undefined) solutions.setGold(id, gold);
          }
          meta.set(marker.key, marker.value);
          return rows.length;
        })
        .immediate(),
    );
  }

  storeCritic(critic: NewCritic): Promise<number> {
    const { critics } = this.repos;
    return settle(() =>
      this.db
        .transaction(() => {
          const id = critics.insert({ ...critic, model: '{}' });
          const { model, tfjsModel } = critic.named(id);
          critics.rename(id, model, tfjsModel);
          for (const [solutionId, score, margin] of critic.views) critics.setView(solutionId, id, { score, margin });
          return id;
        })
        .immediate(),
    );
  }

  async exclusive<T>(name: string, work: () => Promise<T>): Promise<T | undefined> {
    if (this.running.has(name)) return undefined;
    this.running.add(name);
    try {
      return await work();
    } finally {
      this.running.delete(name);
    }
  }

  ping(): Promise<void> {
    return settle(() => void this.db.prepare('SELECT 1').get());
  }

  close(): Promise<void> {
    return settle(() => void this.db.close());
  }
}
