import { randomUUID } from 'node:crypto';
import type { Repositories } from '../repositories/index.js';
import { hashToken, looksLikeToken, newToken } from './tokens.js';

export interface NewRater {
  raterId: string;
  token: string;
}

/** Tokens remembered after a successful lookup (they never change or expire). */
const CACHE_SIZE = 10_000;

export class RaterService {
  private readonly known = new Map<string, string>();

  constructor(
    private readonly repos: Repositories,
    private readonly now: () => number,
  ) {}

  create(): NewRater {
    const raterId = randomUUID();
    const token = newToken();
    this.repos.raters.insert(raterId, hashToken(token), this.now());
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
