import { createHmac, randomBytes } from 'node:crypto';
import type { Leaderboards } from '@crowdanim/core/schema';
import type { Store } from '../repositories/store.js';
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
 * The cache is this instance's own (several instances each keep one), so
 * an answer says when its boards were computed: `get` returns `computedAt`,
 * which the handler sends as the `Age` header (seconds) and
 * `X-Computed-At` (ISO time).
 */
/** The boards are recomputed at most this often (each is a scan of the ratings). */
export const LEADERBOARD_TTL_MS = 10_000;

export class LeaderboardService {
  private tagKey: Promise<Buffer> | undefined;
  private readonly cache = new Map<number, { at: number; contributors: ContributorBoardRow[]; raters: RaterBoardRow[] }>();
  /** Bumped by invalidate(), so a computation that started before it is not cached. */
  private generation = 0;

  constructor(
    private readonly repos: Store,
    private readonly now: () => number = Date.now,
  ) {}

  private key(): Promise<Buffer> {
    const key = (this.tagKey ??= this.repos.meta.getOrInsert('leaderboard_tag_key', randomBytes(32).toString('hex')).then((hex) => Buffer.from(hex, 'hex')));
    key.catch(() => (this.tagKey = undefined));
    return key;
  }

  private name(tagKey: Buffer, id: string, displayName: string | null): { name: string; anonymous: boolean } {
    if (displayName !== null) return { name: displayName, anonymous: false };
    return { name: `anonymous ${createHmac('sha256', tagKey).update(id).digest('hex').slice(0, 6)}`, anonymous: true };
  }

  private async rows(limit: number): Promise<{ at: number; contributors: ContributorBoardRow[]; raters: RaterBoardRow[] }> {
    const now = this.now();
    const cached = this.cache.get(limit);
    if (cached && now - cached.at < LEADERBOARD_TTL_MS && now >= cached.at) return cached;
    const generation = this.generation;
    const [contributors, raters] = await Promise.all([this.repos.raters.topContributors(limit), this.repos.raters.topRaters(limit)]);
    const fresh = { at: now, contributors, raters };
    if (generation === this.generation) this.cache.set(limit, fresh);
    return fresh;
  }

  /** Forgets the cached boards (a display name changed). */
  invalidate(): void {
    this.generation++;
    this.cache.clear();
  }

  /** The boards and when they were computed (ms since the epoch): up to LEADERBOARD_TTL_MS ago. */
  async get(limit: number, viewer?: string): Promise<{ boards: Leaderboards; computedAt: number }> {
    const [rows, tagKey] = await Promise.all([this.rows(limit), this.key()]);
    const boards: Leaderboards = {
      contributors: rows.contributors.map((row, i) => ({
        rank: i + 1,
        ...this.name(tagKey, row.id, row.display_name),
        you: row.id === viewer,
        solutions: row.solutions,
        rated: row.rated,
        good: row.good,
        bestScore: row.best_score,
      })),
      raters: rows.raters.map((row, i) => ({
        rank: i + 1,
        ...this.name(tagKey, row.id, row.display_name),
        you: row.id === viewer,
        usefulVotes: row.useful,
        votes: row.votes,
      })),
    };
    return { boards, computedAt: rows.at };
  }
}
