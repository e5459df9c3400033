import { randomUUID } from 'node:crypto';
import type { Repositories } from '../repositories/index.js';
import { ApiError } from '../errors.js';
import { hashToken, looksLikeToken, newToken } from './tokens.js';

import type { NewRater } from '@crowdanim/core/schema';

export type { NewRater };

/** Tokens remembered after a successful lookup (they never change or expire). */
const CACHE_SIZE = 10_000;

export class RaterService {
  private readonly known = new Map<string, string>();

  constructor(
    private readonly repos: Repositories,
    private readonly now: () => number,
    /** A simulated-crowd server admits simulated raters only; any other admits none. */
    private readonly simulation = false,
  ) {}

  create(options: { simulated?: boolean } = {}): NewRater {
    const simulated = options.simulated ?? false;
    if (simulated && !this.simulation) {
      throw new ApiError(403, 'simulation_disabled', 'simulated raters exist only on a server started with CROWDANIM_SIMULATION=1');
    }
    if (!simulated && this.simulation) {
      throw new ApiError(403, 'simulation_server', 'this server hosts a simulated crowd only; create raters with { "simulated": true }');
    }
    const raterId = randomUUID();
    const token = newToken();
    this.repos.raters.insert(raterId, hashToken(token), this.now(), simulated);
    return { raterId, token };
  }

  /** The rater a token belongs to, or undefined for an unknown or malformed token. */
  authenticate(token: string): string | undefined {
    const cached = this.known.get(token);
    if (cached !== undefined) return cached;
    if (!looksLikeToken(token)) return undefined;
    const raterId = this.repos.raters.idByTokenHash(hashToken(token));
    if (raterId !== undefined) {
      if (this.known.size >= CACHE_SIZE) this.known.delete(this.known.keys().next().value!);
      this.known.set(token, raterId);
    }
    return raterId;
  }
}
