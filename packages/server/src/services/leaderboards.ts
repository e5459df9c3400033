import { createHmac, randomBytes } from 'node:crypto';
import type { Leaderboards } from '@crowdanim/core/schema';
import type { Repositories } from '../repositories/index.js';
import type { ContributorBoardRow, RaterBoardRow } from '../repositories/raters.js';

export type { Leaderboards };

/**
 * Top contributors (by the fair ranking of their published solutions: the
 * best 95% Wilson lower bound, then how many are rated good) and top raters
 * (by useful votes: counted votes that side with the reliability-weighted
 * class of their solution, from raters who are neither banned nor
 * down-weighted). A rater without a display name appears as "anonymous"
 * with a short tag, an HMAC under a key of its own so it cannot be linked to
 * the export's pseudonyms. Recomputed at most every LEADERBOARD_TTL_MS.
 */
/** The boards are recomputed at most this often (each is a scan of the ratings). */
export const LEADERBOARD_TTL_MS = 10_000;

export class LeaderboardService {
  private readonly tagKey: Buffer;
  private readonly cache = new Map<number, { at: number; contributors: ContributorBoardRow[]; raters: RaterBoardRow[] }>();

  constructor(
    private readonly repos: Repositories,
    private readonly now: () => number = Date.now,
  ) {
    this.tagKey = Buffer.from(repos.meta.getOrInsert('leaderboard_tag_key', randomBytes(32).toString('hex')), 'hex');
  }

  private name(id: string, displayName: string | null): { name: string; anonymous: boolean } {
    if (displayName !== null) return { name: displayName, anonymous: false };
    return { name: `anonymous ${createHmac('sha256', this.tagKey).update(id).digest('hex').slice(0, 6)}`, anonymous: true };
  }

  private rows(limit: number): { contributors: ContributorBoardRow[]; raters: RaterBoardRow[] } {
    const now = this.now();
    let cached = this.cache.get(limit);
    if (!cached || now - cached.at >= LEADERBOARD_TTL_MS || now < cached.at) {
      cached = { at: now, contributors: this.repos.raters.topContributors(limit), raters: this.repos.raters.topRaters(limit) };
      this.cache.set(limit, cached);
    }
    return cached;
  }

  /** Forgets the cached boards (a display name changed). */
  invalidate(): void {
    this.cache.clear();
  }

  get(limit: number, viewer?: string): Leaderboards {
    const rows = this.rows(limit);
    return {
      contributors: rows.contributors.map((row, i) => ({
        rank: i + 1,
        ...this.name(row.id, row.display_name),
        you: row.id === viewer,
        solutions: row.solutions,
        rated: row.rated,
        good: row.good,
        bestScore: row.best_score,
      })),
      raters: rows.raters.map((row, i) => ({
        rank: i + 1,
        ...this.name(row.id, row.display_name),
        you: row.id === viewer,
        usefulVotes: row.useful,
        votes: row.votes,
      })),
    };
  }
}
