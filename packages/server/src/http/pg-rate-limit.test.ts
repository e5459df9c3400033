import { afterAll, describe, expect, it } from 'vitest';
import type { PgStore } from '../repositories/pg/store.js';
import { openTestPgStore } from '../test-support/pg-test-store.js';
import { PgRateLimiter } from './pg-rate-limit.js';
import { RateLimiter } from './rate-limit.js';
import { besideInProcessRule } from '../test-support/token-bucket-rule.js';

const stores: PgStore[] = [];
async function pool() {
  const { store } = await openTestPgStore();
  stores.push(store);
  return store.pool;
}
afterAll(async () => {
  for (const store of stores) await store.close();
});

describe('PgRateLimiter', () => {
  it('keeps the in-process token bucket’s rule: a burst of `limit`, then a continuous refill', async () => {
    const p = await pool();
    const answers = await besideInProcessRule((limit, windowMs, now) => new PgRateLimiter(p, 'rule', limit, windowMs, now));
    expect(answers.map(([pgAnswer]) => pgAnswer)).toEqual(answers.map(([, localAnswer]) => localAnswer));
    expect(answers.filter(([pgAnswer]) => pgAnswer === 0).length).toBeGreaterThan(4);
  });

  it('answers takes that arrive together (one call) as one after the other would', async () => {
    const now = () => 3_000_000;
    const shared = new PgRateLimiter(await pool(), 'together', 5, 10_000, now);
    const local = new RateLimiter(5, 10_000, now);
    const keys = ['a', 'b', 'a', 'a', 'c', 'a', 'a', 'a', 'b', 'a'];
    const answers = await Promise.all(keys.map((key) => shared.take(key)));
    expect(answers).toEqual(keys.map((key) => local.take(key)));
    expect(answers.filter((wait) => wait > 0)).toEqual([2, 2]);
  });

  it('is one bucket per key for every instance, never giving the same token twice', async () => {
    const now = () => 2_000_000;
    const { store, schema } = await openTestPgStore();
    stores.push(store);
    const other = (await openTestPgStore(schema)).store;
    stores.push(other);
    const one = new PgRateLimiter(store.pool, 'shared', 10, 60_000, now);
    const two = new PgRateLimiter(other.pool, 'shared', 10, 60_000, now);
    const answers = await Promise.all(Array.from({ length: 40 }, (_, i) => (i % 2 === 0 ? one : two).take('ip')));
    expect(answers.filter((wait) => wait === 0)).toHaveLength(10);
    expect(Math.min(...answers.filter((wait) => wait > 0))).toBeGreaterThanOrEqual(1);
  });

  it('is off at 0, storing nothing', async () => {
    const p = await pool();
    const off = new PgRateLimiter(p, 'off', 0, 1000);
    for (let i = 0; i < 5; i++) expect(await off.take('y')).toBe(0);
    expect((await p.query('SELECT count(*)::int AS n FROM rate_limits')).rows[0]).toEqual({ n: 0 });
  });
});
