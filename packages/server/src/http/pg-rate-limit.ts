import type pg from 'pg';
import { statement } from '../repositories/pg/query.js';
import { TokenBuckets } from './rate-limit.js';

/**
 * The same token buckets as RateLimiter, kept in PostgreSQL's rate_limits
 * table (UNLOGGED: a crash may forget buckets, which only forgives a few
 * requests), so every instance on the database draws from one bucket per
 * key. One statement per request: an upsert that refills the bucket for
 * the time since its last update and takes a token only if one is there,
 * under the row's lock, so concurrent requests of several instances never
 * take the same token twice. Bucket keys carry the limiter's name.
 * Buckets idle for a window are deleted now and then (a full bucket and a
 * missing one behave the same).
 */
export class PgRateLimiter extends TokenBuckets {
  constructor(
    private readonly pool: pg.Pool,
    private readonly name: string,
    limit: number,
    windowMs: number,
    now: () => number = Date.now,
  ) {
    super(limit, windowMs, now);
  }

  async take(key: string): Promise<number> {
    if (!this.enabled) return 0;
    const now = this.now();
    if (now - this.lastSweep >= this.windowMs) {
      this.lastSweep = now;
      await this.pool.query(statement('DELETE FROM rate_limits WHERE key LIKE $1 AND updated_at < $2', [`${this.name}:%`, now - this.windowMs]));
    }
    // Tokens after the refill: least(limit, tokens + elapsed * perMs); a bucket's clock never runs backwards (instances' clocks differ a little).
    const refilled = 'LEAST($2::float8, rate_limits.tokens + GREATEST(0, $3::bigint - rate_limits.updated_at) * $4::float8)';
    const result = await this.pool.query<{ tokens: number; taken: number }>(statement(
      `INSERT INTO rate_limits AS rate_limits (key, tokens, updated_at, taken) VALUES ($1, $2::float8 - 1, $3, 1)
       ON CONFLICT (key) DO UPDATE SET
         tokens = CASE WHEN ${refilled} >= 1 THEN ${refilled} - 1 ELSE ${refilled} END,
         taken = CASE WHEN ${refilled} >= 1 THEN 1 ELSE 0 END,
         updated_at = GREATEST(rate_limits.updated_at, $3::bigint)
       RETURNING tokens, taken`,
      [`${this.name}:${key}`, this.limit, now, this.perMs]));
    const row = result.rows[0]!;
    if (row.taken === 1) return 0;
    return this.retryAfterS(row.tokens);
  }
}
