import type pg from 'pg';
import { PgBatcher, settledValue, type Settled } from '../db/pg/batcher.js';
import { installPgFunctions, pgFunction } from '../db/pg/functions.js';
import { rows, statement } from '../repositories/pg/query.js';
import { TokenBuckets } from './rate-limit.js';

/**
 * Takes for several buckets in one call, one transaction: each bucket
 * (row of rate_limits, locked by its upsert) is refilled for the time since
 * its last update (never backwards: instances' clocks differ a little),
 * then gives as many of its `p_n` takes as it has whole tokens. Keys come
 * sorted, so two instances' calls lock rows in one order. Returns each
 * key's tokens taken and the tokens left.
 */
const TAKE_FUNCTION = pgFunction(
  'crowdanim_take_tokens',
  (name) => `CREATE FUNCTION ${name}(p_key text[], p_limit double precision[], p_per_ms double precision[], p_n integer[], p_now bigint[])
RETURNS TABLE (o_key text, o_taken integer, o_tokens double precision)
LANGUAGE plpgsql VOLATILE AS $fn$
DECLARE
  i integer;
  v_tokens double precision;
BEGIN
  FOR i IN 1 .. coalesce(array_length(p_key, 1), 0) LOOP
    INSERT INTO rate_limits AS b (key, tokens, updated_at, taken) VALUES (p_key[i], p_limit[i], p_now[i], 0)
      ON CONFLICT (key) DO UPDATE SET
        tokens = LEAST(p_limit[i], b.tokens + GREATEST(0, p_now[i] - b.updated_at) * p_per_ms[i]),
        updated_at = GREATEST(b.updated_at, p_now[i])
      RETURNING b.tokens INTO v_tokens;
    o_key := p_key[i];
    o_taken := LEAST(p_n[i], GREATEST(0, floor(v_tokens)))::integer;
    o_tokens := v_tokens - o_taken;
    UPDATE rate_limits SET tokens = o_tokens, taken = CASE WHEN o_taken > 0 THEN 1 ELSE 0 END WHERE key = p_key[i];
    RETURN NEXT;
  END LOOP;
END
$fn$`,
);

interface Take {
  key: string;
  limit: number;
  perMs: number;
  now: number;
}

/** A take's answer: whether it got a token, and the bucket's tokens after the batch. */
interface Taken {
  taken: boolean;
  tokens: number;
}

const installed = new WeakMap<pg.Pool, Promise<void>>();
const batchers = new WeakMap<pg.Pool, PgBatcher<Take, Taken>>();

function install(pool: pg.Pool): Promise<void> {
  let done = installed.get(pool);
  if (!done) {
    done = installPgFunctions(pool, [TAKE_FUNCTION]).catch((error: unknown) => {
      installed.delete(pool);
      throw error;
    });
    installed.set(pool, done);
  }
  return done;
}

/**
 * The takes of every PgRateLimiter on one pool during a turn of the event
 * loop, in one call: per key, its takes in arrival order, the first as many
 * as the bucket has whole tokens getting one (as one after the other would).
 */
function takeBatch(pool: pg.Pool): PgBatcher<Take, Taken> {
  let batcher = batchers.get(pool);
  if (!batcher) {
    batcher = new PgBatcher<Take, Taken>(async (takes) => {
      await install(pool);
      const byKey = new Map<string, { take: Take; count: number; now: number }>();
      for (const take of takes) {
        const group = byKey.get(take.key);
        if (group) {
          group.count++;
          group.now = Math.max(group.now, take.now);
        } else byKey.set(take.key, { take, count: 1, now: take.now });
      }
      const keys = [...byKey.keys()].sort();
      const groups = keys.map((key) => byKey.get(key)!);
      const answered = await rows<{ o_key: string; o_taken: number; o_tokens: number }>(
        pool,
        `SELECT * FROM ${TAKE_FUNCTION.name}(?::text[], ?::float8[], ?::float8[], ?::int[], ?::bigint[])`,
        [keys, groups.map((g) => g.take.limit), groups.map((g) => g.take.perMs), groups.map((g) => g.count), groups.map((g) => Math.round(g.now))],
      );
      const left = new Map(answered.map((row) => [row.o_key, { taken: row.o_taken, tokens: row.o_tokens }]));
      return takes.map((take): Settled<Taken> => {
        const bucket = left.get(take.key);
        if (!bucket) throw new Error(`no answer for rate-limit bucket ${take.key}`);
        const taken = bucket.taken > 0;
        if (taken) bucket.taken--;
        return settledValue({ taken, tokens: bucket.tokens });
      });
    });
    batchers.set(pool, batcher);
  }
  return batcher;
}

/**
 * The same token buckets as RateLimiter, kept in PostgreSQL's rate_limits
 * table (UNLOGGED: a crash may forget buckets, which only forgives a few
 * requests), so every instance on the database draws from one bucket per
 * key. The takes of every limiter on the pool that arrive together go to
 * the database in one call (group commit, db/pg/batcher.ts), each bucket
 * under its row's lock, so concurrent requests of several instances never
 * take the same token twice. Bucket keys carry the limiter's name. Buckets
 * idle for a window are deleted now and then (a full bucket and a missing
 * one behave the same).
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
    const { taken, tokens } = await takeBatch(this.pool).run({ key: `${this.name}:${key}`, limit: this.limit, perMs: this.perMs, now });
    return taken ? 0 : this.retryAfterS(tokens);
  }
}
