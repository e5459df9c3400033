import { Redis } from 'ioredis';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startRedis, type RedisProcess } from '../test-support/redis-server.js';
import { besideInProcessRule } from '../test-support/token-bucket-rule.js';
import { RedisRateLimiter } from './redis-rate-limit.js';

let redis: RedisProcess;
const clients: Redis[] = [];
const client = () => {
  const made = new Redis(redis.url, { maxRetriesPerRequest: 1 });
  clients.push(made);
  return made;
};

beforeAll(async () => {
  redis = await startRedis();
});
afterAll(async () => {
  for (const made of clients) made.disconnect();
  await redis.stop();
});

describe('RedisRateLimiter', () => {
  it('keeps the in-process token bucket’s rule: a burst of `limit`, then a continuous refill', async () => {
    const answers = await besideInProcessRule((limit, windowMs, now) => new RedisRateLimiter(client(), 'rule', limit, windowMs, now));
    expect(answers.map(([redisAnswer]) => redisAnswer)).toEqual(answers.map(([, localAnswer]) => localAnswer));
    expect(answers.filter(([redisAnswer]) => redisAnswer === 0).length).toBeGreaterThan(4);
    // Another key has a bucket of its own.
    expect(await new RedisRateLimiter(client(), 'rule', 4, 1000).take('b')).toBe(0);
  });

  it('is one bucket per key for every instance, never giving the same token twice', async () => {
    const now = () => 2_000_000;
    const one = new RedisRateLimiter(client(), 'shared', 10, 60_000, now);
    const two = new RedisRateLimiter(client(), 'shared', 10, 60_000, now);
    const answers = await Promise.all(Array.from({ length: 40 }, (_, i) => (i % 2 === 0 ? one : two).take('ip')));
    expect(answers.filter((wait) => wait === 0)).toHaveLength(10);
    expect(Math.min(...answers.filter((wait) => wait > 0))).toBeGreaterThanOrEqual(1);
  });

  it('lets an idle key expire once its bucket would be full, and is off at 0', async () => {
    const redisClient = client();
    const limiter = new RedisRateLimiter(redisClient, 'expiry', 3, 1500);
    expect(await limiter.take('x')).toBe(0);
    const ttl = await redisClient.pttl('crowdanim:bucket:expiry:x');
    expect(ttl).toBeGreaterThan(0);
    expect(ttl).toBeLessThanOrEqual(1500);
    const off = new RedisRateLimiter(redisClient, 'off', 0, 1000);
    for (let i = 0; i < 5; i++) expect(await off.take('y')).toBe(0);
    expect(await redisClient.exists('crowdanim:bucket:off:y')).toBe(0);
  });
});
