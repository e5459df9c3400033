import type { Logger } from 'pino';
import { fitReliability, type ReliabilityVote } from '../domain/reliability.js';
import type { Store } from '../repositories/store.js';

/** meta key: the newest rating id the last fit saw (any instance's), so another instance's votes make the fit stale here too. */
export const FIT_WATERMARK_KEY = 'reliability_fit_watermark';
/** meta key: how many fits have been stored (a check that background fits of several instances never run twice at once). */
export const FIT_COUNT_KEY = 'reliability_fits';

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
 * of 100 000 votes takes tens of milliseconds, so the vote path does
 * nothing for it: a fit is due when the newest rating is not the one the
 * last fit (on any instance, stored in meta) saw, or after an admin action
 * here. With several instances on one database the background fit runs on
 * one of them at a time (Store.exclusive: an advisory lock on PostgreSQL),
 * and the next one finds the watermark current, so each batch of votes is
 * fitted once, not once per instance.
 */
export class ReliabilityService {
  /** Changed here other than by votes (an admin action): votes are seen through the rating watermark, on every instance. */
  private stale = false;
  private timer: NodeJS.Timeout | undefined;

  constructor(
    private readonly repos: Store,
    private readonly settings: ReliabilitySettings,
    private readonly logger?: Logger,
  ) {}

  markStale(): void {
    this.stale = true;
  }

  get isStale(): boolean {
    return this.stale;
  }

  async refit(): Promise<RefitSummary> {
    const started = performance.now();
    const stale = this.stale;
    this.stale = false; // votes arriving during the fit mark it stale again
    let snapshot: Awaited<ReturnType<Store['fitSnapshot']>>;
    let watermark: number;
    try {
      watermark = await this.repos.critics.ratingWatermark();
      // One read transaction: one snapshot of votes, gold and bans (another process may write meanwhile).
      snapshot = await this.repos.fitSnapshot();
    } catch (error) {
      this.stale = stale;
      throw error;
    }
    const { votes: rows, goldLabels, bannedIds } = snapshot;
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
    // A rater who answered only gold pairs still gets a gold accuracy.
    const goldPairs = snapshot.goldPairAnswers.map(([raterId, correct]) => {
      let rater = raterIndex.get(raterId);
      if (rater === undefined) raterIndex.set(raterId, (rater = raterIds.push(raterId) - 1));
      return { rater, correct: correct === 1 };
    });
    const banned = new Set<number>();
    for (const id of bannedIds) {
      const rater = raterIndex.get(id);
      if (rater !== undefined) banned.add(rater);
    }
    const fit = fitReliability({ raters: raterIds.length, items: itemIds.length, votes, gold, goldPairs, banned }, { threshold: this.settings.threshold });
    await this.repos.storeFit({
      clear: votes.length === 0,
      weighted: itemIds.map((id, item) => {
        const p = fit.posterior[item]!;
        return [id, Number.isNaN(p) ? null : p];
      }),
      raters: raterIds.map((id, rater) => [id, fit.raters[rater]!.reliability, fit.raters[rater]!.downWeighted]),
    });
    await this.repos.meta.set(FIT_WATERMARK_KEY, String(watermark));
    await this.repos.meta.set(FIT_COUNT_KEY, String(Number((await this.repos.meta.get(FIT_COUNT_KEY)) ?? 0) + 1));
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
      this.refitIfDue().catch((error: unknown) => this.logger?.error({ err: error }, 'reliability refit failed'));
    }, this.settings.refitMs);
    this.timer.unref();
  }

  /** The background fit: on one instance at a time, when votes arrived here or anywhere since the last fit. */
  async refitIfDue(): Promise<RefitSummary | undefined> {
    if (!this.repos.open) return undefined;
    return this.repos.exclusive('reliability-refit', async () => {
      if (!this.stale) {
        const [newest, fitted] = await Promise.all([this.repos.critics.ratingWatermark(), this.repos.meta.get(FIT_WATERMARK_KEY)]);
        if (String(newest) === fitted) return undefined;
      }
      return this.refit();
    });
  }

  stop(): void {
    clearInterval(this.timer);
    this.timer = undefined;
  }
}
