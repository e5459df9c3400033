import type { Logger } from 'pino';
import { fitBradleyTerry, type PairVote } from '../domain/bradley-terry.js';
import type { ComparisonScoreRow } from '../repositories/pair-votes.js';
import type { Store } from '../repositories/store.js';

/** meta key: the newest pair vote id the last fit saw (any instance's), so another instance's pair votes make the fit stale here too. */
export const COMPARISON_WATERMARK_KEY = 'comparison_fit_watermark';

export interface ComparisonSettings {
  /** Refit at most this often while pair votes arrive, in ms; 0: only on demand. */
  refitMs: number;
}

export interface ComparisonFitSummary {
  pairVotes: number;
  solutions: number;
  skeletons: number;
  ms: number;
}

/**
 * Keeps each solution's Bradley–Terry score (solutions.bt_score, bt_sd) in
 * step with the pair votes: a fit per skeleton (pairs never cross
 * skeletons) over every pair vote but gold pairs, run on demand and, while
 * pair votes arrive, at most every `refitMs` on a background timer, on one
 * instance at a time, as the reliability fit does (services/reliability.ts).
 * A fit of 10 000 pair votes takes milliseconds, so the vote path does
 * nothing for it.
 */
export class ComparisonService {
  private timer: NodeJS.Timeout | undefined;

  constructor(
    private readonly repos: Store,
    private readonly settings: ComparisonSettings,
    private readonly logger?: Logger,
  ) {}

  async refit(): Promise<ComparisonFitSummary> {
    const started = performance.now();
    const watermark = await this.repos.pairVotes.watermark();
    const votes = await this.repos.pairVotes.allForFit();
    const bySkeleton = new Map<string, { ids: number[]; index: Map<number, number>; votes: PairVote[] }>();
    for (const vote of votes) {
      let group = bySkeleton.get(vote.skeleton);
      if (!group) bySkeleton.set(vote.skeleton, (group = { ids: [], index: new Map(), votes: [] }));
      const indexOf = (id: number) => {
        let i = group.index.get(id);
        if (i === undefined) group.index.set(id, (i = group.ids.push(id) - 1));
        return i;
      };
      group.votes.push({ left: indexOf(Number(vote.left_id)), right: indexOf(Number(vote.right_id)), choice: vote.choice });
    }
    const scores: ComparisonScoreRow[] = [];
    for (const group of bySkeleton.values()) {
      const fit = fitBradleyTerry(group.ids.length, group.votes);
      group.ids.forEach((id, i) => scores.push([id, fit.scores[i]!, fit.uncertainty[i]!]));
    }
    await this.repos.pairVotes.storeScores(scores);
    await this.repos.meta.set(COMPARISON_WATERMARK_KEY, String(watermark));
    const summary = { pairVotes: votes.length, solutions: scores.length, skeletons: bySkeleton.size, ms: performance.now() - started };
    this.logger?.debug(summary, 'comparison refit');
    return summary;
  }

  /** The background fit: on one instance at a time, when pair votes arrived here or anywhere since the last fit. */
  async refitIfDue(): Promise<ComparisonFitSummary | undefined> {
    if (!this.repos.open) return undefined;
    return this.repos.exclusive('comparison-refit', async () => {
      const [newest, fitted] = await Promise.all([this.repos.pairVotes.watermark(), this.repos.meta.get(COMPARISON_WATERMARK_KEY)]);
      if (String(newest) === (fitted ?? '0')) return undefined;
      return this.refit();
    });
  }

  /** Refits in the background while pair votes arrive (no-op when refitMs is 0). */
  start(): void {
    if (this.settings.refitMs <= 0 || this.timer) return;
    this.timer = setInterval(() => {
      this.refitIfDue().catch((error: unknown) => this.logger?.error({ err: error }, 'comparison refit failed'));
    }, this.settings.refitMs);
    this.timer.unref();
  }

  stop(): void {
    clearInterval(this.timer);
    this.timer = undefined;
  }
}
