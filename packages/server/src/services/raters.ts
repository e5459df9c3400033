import { randomUUID } from 'node:crypto';
import type { Store } from '../repositories/store.js';
import { ApiError } from '../errors.js';
import { hashToken, looksLikeToken, newToken } from './tokens.js';

import type { NewRater, RaterProfile } from '@crowdanim/core/schema';
import { forbidden, notFound } from '../errors.js';

export type { NewRater, RaterProfile };

const DAY_MS = 86_400_000;

/** The current run of consecutive UTC days with a vote (ending today or yesterday), and the longest. */
export function streaks(days: readonly number[], today: number): { current: number; best: number } {
  let best = 0;
  let run = 0;
  for (let i = 0; i < days.length; i++) {
    run = i > 0 && days[i] === days[i - 1]! + 1 ? run + 1 : 1;
    best = Math.max(best, run);
  }
  const last = days[days.length - 1];
  const current = last !== undefined && today - last <= 1 ? run : 0;
  return { current, best };
}

/** Tokens remembered after a successful lookup (they never change or expire). */
const CACHE_SIZE = 10_000;

/** How often a server re-reads the banned raters (bans made by `pnpm crowd:admin` on the database). */
export const BAN_REFRESH_MS = 5000;

export class RaterService {
  private readonly known = new Map<string, string>();
  /** Banned rater ids, re-read every BAN_REFRESH_MS and at once after an admin action here: no query per request. */
  private banned = new Set<string>();
  private banTimer: NodeJS.Timeout | undefined;
  private loaded: Promise<void> | undefined;

  constructor(
    private readonly repos: Store,
    private readonly now: () => number,
    /** A simulated-crowd server admits simulated raters only; any other admits none. */
    private readonly simulation = false,
    /** Called after a display name changes (the leaderboards' cache). */
    private readonly onNameChange: () => void = () => {},
  ) {}

  /** Resolves once the bans have been read the first time. */
  ready(): Promise<void> {
    return (this.loaded ??= this.refreshBans());
  }

  async refreshBans(): Promise<void> {
    if (this.repos.open) this.banned = await this.repos.raters.bannedIds();
  }

  /** Re-reads the bans in the background (bans made on the database by the admin command or another instance). */
  start(): void {
    if (this.banTimer) return;
    this.banTimer = setInterval(() => {
      // A failed read keeps the previous list; the next tick tries again.
      this.refreshBans().catch(() => undefined);
    }, BAN_REFRESH_MS);
    this.banTimer.unref();
  }

  stop(): void {
    clearInterval(this.banTimer);
    this.banTimer = undefined;
  }

  async create(options: { simulated?: boolean } = {}): Promise<NewRater> {
    const simulated = options.simulated ?? false;
    if (simulated && !this.simulation) {
      throw new ApiError(403, 'simulation_disabled', 'simulated raters exist only on a server started with CROWDANIM_SIMULATION=1');
    }
    if (!simulated && this.simulation) {
      throw new ApiError(403, 'simulation_server', 'this server hosts a simulated crowd only; create raters with { "simulated": true }');
    }
    const raterId = randomUUID();
    const token = newToken();
    await this.repos.raters.insert(raterId, hashToken(token), this.now(), simulated);
    return { raterId, token };
  }

  /** 403 `banned` for a banned rater (they may still read their own page). */
  assertActive(raterId: string): void {
    if (this.banned.has(raterId)) {
      throw new ApiError(403, 'banned', 'this rater has been banned by an admin: it can no longer rate or publish');
    }
  }

  /** The rater's own page: votes, gold accuracy, reliability, streak and agreement with the crowd. */
  async profile(raterId: string): Promise<RaterProfile> {
    const { raters, ratings } = this.repos;
    const row = await raters.get(raterId);
    if (!row) throw notFound(`no rater ${raterId}`);
    const [votes, goldPairs, days, published] = await Promise.all([
      ratings.countsForRater(raterId),
      this.repos.pairVotes.goldCountsForRater(raterId),
      ratings.daysForRater(raterId),
      raters.published(raterId),
    ]);
    // Gold pairs are gold checks too.
    const counts = { ...votes, goldVotes: votes.goldVotes + goldPairs.goldVotes, goldCorrect: votes.goldCorrect + goldPairs.goldCorrect };
    const today = Math.floor(this.now() / DAY_MS);
    return {
      raterId,
      displayName: row.display_name,
      createdAt: new Date(row.created_at).toISOString(),
      simulated: row.simulated === 1,
      banned: row.banned === 1,
      votes: counts.votes,
      goldVotes: counts.goldVotes,
      goldAccuracy: counts.goldVotes > 0 ? counts.goldCorrect / counts.goldVotes : null,
      reliability: row.reliability,
      downWeighted: row.down_weighted === 1,
      glitchFlags: counts.glitchFlags,
      streak: streaks(days, today),
      agreement: { compared: counts.compared, agreed: counts.agreed, rate: counts.compared > 0 ? counts.agreed / counts.compared : null },
      published,
    };
  }

  async setDisplayName(raterId: string, name: string | null): Promise<RaterProfile> {
    if (this.simulation && name !== null) throw forbidden('simulated raters have no display names');
    await this.repos.raters.setDisplayName(raterId, name);
    this.onNameChange();
    return this.profile(raterId);
  }

  /** The rater a token belongs to, or undefined for an unknown or malformed token. */
  /** The rater of a token seen before, without a query (undefined: not in the cache). */
  cached(token: string): string | undefined {
    return this.known.get(token);
  }

  async authenticate(token: string): Promise<string | undefined> {
    const cached = this.known.get(token);
    if (cached !== undefined) return cached;
    if (!looksLikeToken(token)) return undefined;
    const raterId = await this.repos.raters.idByTokenHash(hashToken(token));
    if (raterId !== undefined) {
      if (this.known.size >= CACHE_SIZE) this.known.delete(this.known.keys().next().value!);
      this.known.set(token, raterId);
    }
    return raterId;
  }
}
