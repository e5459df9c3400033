import type { Logger } from 'pino';
import { fitReliability, type ReliabilityVote } from '../domain/reliability.js';
import type { Repositories } from '../repositories/index.js';

export interface ReliabilitySettings {
  /** Gold accuracy or reliability below this down-weights a rater (0..1). */
  threshold: number;
  /** Refit at most this often while votes arrive, in ms; 0: only on demand. */
  refitMs: number;
}

export interface RefitSummary {
  votes: number;
  raters: number;
  solutions: number;
  goldSolutions: number;
  downWeighted: number;
  iterations: number;
  ms: number;
}

/**
 * Keeps the stored reliability-weighted estimates (solutions.weighted) and
 * rater reliabilities (raters.reliability, raters.down_weighted) in step
 * with the votes: a full Dawid–Skene fit over every vote, run on demand and,
 * while votes arrive, at most every `refitMs` on a background timer. A fit
 * of 100 000 votes takes tens of milliseconds, so the vote path itself only
 * marks the fit stale.
 */
export class ReliabilityService {
  private stale = true;
  private timer: NodeJS.Timeout | undefined;

  constructor(
    private readonly repos: Repositories,
    private readonly settings: ReliabilitySettings,
    private readonly logger?: Logger,
  ) {}

  markStale(): void {
    this.stale = true;
  }

  get isStale(): boolean {
    return this.stale;
  }

  refit(): RefitSummary {
    const started = performance.now();
    const { ratings, solutions, raters, db } = this.repos;
    const stale = this.stale;
    this.stale = false; // votes arriving during the fit mark it stale again
    let rows: ReturnType<typeof ratings.allForFit>;
    let goldLabels: Map<number, 0 | 1>;
    let bannedIds: Set<string>;
    try {
      // One read transaction: one snapshot of votes, gold and bans (another process may write meanwhile).
      [rows, goldLabels, bannedIds] = db.transaction(() => [ratings.allForFit(), solutions.goldLabels(), raters.bannedIds()] as const)();
    } catch (error) {
      this.stale = stale;
      throw error;
    }
    const raterIndex = new Map<string, number>();
    const itemIndex = new Map<number, number>();
    const raterIds: string[] = [];
    const itemIds: number[] = [];
    const votes: ReliabilityVote[] = rows.map(([raterId, solutionId, value]) => {
      let rater = raterIndex.get(raterId);
      if (rater === undefined) raterIndex.set(raterId, (rater = raterIds.push(raterId) - 1));
      let item = itemIndex.get(solutionId);
      if (item === undefined) itemIndex.set(solutionId, (item = itemIds.push(solutionId) - 1));
      return { rater, item, value: value === 1 ? 1 : 0 };
    });
    const gold = new Map<number, 0 | 1>();
    for (const [solutionId, label] of goldLabels) {
      const item = itemIndex.get(solutionId);
      if (item !== undefined) gold.set(item, label);
    }
    const banned = new Set<number>();
    for (const id of bannedIds) {
      const rater = raterIndex.get(id);
      if (rater !== undefined) banned.add(rater);
    }
    const fit = fitReliability({ raters: raterIds.length, items: itemIds.length, votes, gold, banned }, { threshold: this.settings.threshold });
    db.transaction(() => {
      if (votes.length === 0) {
        solutions.clearWeighted();
        raters.clearFit();
      }
      itemIds.forEach((id, item) => {
        const p = fit.posterior[item]!;
        solutions.setWeighted(id, Number.isNaN(p) ? null : p);
      });
      raterIds.forEach((id, rater) => raters.setFit(id, fit.raters[rater]!.reliability, fit.raters[rater]!.downWeighted));
    })();
    const summary: RefitSummary = {
      votes: votes.length,
      raters: raterIds.length,
      solutions: itemIds.length,
      goldSolutions: gold.size,
      downWeighted: fit.raters.filter((r) => r.downWeighted).length,
      iterations: fit.iterations,
      ms: performance.now() - started,
    };
    this.logger?.debug(summary, 'reliability refit');
    return summary;
  }

  /** Refits in the background while votes arrive (no-op when refitMs is 0). */
  start(): void {
    if (this.settings.refitMs <= 0 || this.timer) return;
    this.timer = setInterval(() => {
      if (!this.stale || !this.repos.db.open) return;
      try {
        this.refit();
      } catch (error) {
        this.logger?.error({ err: error }, 'reliability refit failed');
      }
    }, this.settings.refitMs);
    this.timer.unref();
  }

  stop(): void {
    clearInterval(this.timer);
    this.timer = undefined;
  }
}
