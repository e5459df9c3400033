import { createHmac, randomBytes } from 'node:crypto';
import type { Leaderboards } from '@crowdanim/core/schema';
import type { Repositories } from '../repositories/index.js';

export type { Leaderboards };

/**
 * Top contributors (by the fair ranking of their published solutions: the
 * best 95% Wilson lower bound, then how many are rated good) and top raters
 * (by useful votes: counted votes that side with the reliability-weighted
 * class of their solution, from raters who are neither banned nor
 * down-weighted). A rater without a display name appears as "anonymous"
 * with a short tag, an HMAC under a key of its own so it cannot be linked to
 * the export's pseudonyms.
 */
export class LeaderboardService {
  private readonly tagKey: Buffer;

  constructor(private readonly repos: Repositories) {
    this.tagKey = Buffer.from(repos.meta.getOrInsert('leaderboard_tag_key', randomBytes(32).toString('hex')), 'hex');
  }

  private name(id: string, displayName: string | null): { name: string; anonymous: boolean } {
    if (displayName !== null) return { name: displayName, anonymous: false };
    return { name: `anonymous ${createHmac('sha256', this.tagKey).update(id).digest('hex').slice(0, 6)}`, anonymous: true };
  }

  get(limit: number, viewer?: string): Leaderboards {
    const { raters } = this.repos;
    return {
      contributors: raters.topContributors(limit).map((row, i) => ({
        rank: i + 1,
        ...this.name(row.id, row.display_name),
        you: row.id === viewer,
        solutions: row.solutions,
        rated: row.rated,
        good: row.good,
        bestScore: row.best_score,
      })),
      raters: raters.topRaters(limit).map((row, i) => ({
        rank: i + 1,
        ...this.name(row.id, row.display_name),
        you: row.id === viewer,
        usefulVotes: row.useful,
        votes: row.votes,
      })),
    };
  }
}
