import type { Redis } from 'ioredis';
import { RateLimiterRedis, RateLimiterRes } from 'rate-limiter-flexible';
import type { Limiter } from './rate-limit.js';

/**
 * A limit shared by every instance through Redis (CROWDANIM_REDIS_URL):
 * rate-limiter-flexible's RateLimiterRedis, `limit` requests per window per
 * key (a fixed window that starts with a key's first request, where the
 * in-process and PostgreSQL limiters refill a token bucket continuously;
 * the same number per window either way). It keeps time by Redis's key
 * expiry, so a test clock does not move it. Keys carry the limiter's name.
 * Should Redis not answer, the request fails (500) rather than going
 * unlimited.
 */
export class RedisRateLimiter implements Limiter {
  private readonly limiter: RateLimiterRedis;

  constructor(
    client: Redis,
    name: string,
    readonly limit: number,
    windowMs: number,
  ) {
    this.limiter = new RateLimiterRedis({ storeClient: client, keyPrefix: `crowdanim:rate:${name}`, points: Math.max(1, limit), duration: Math.max(1, Math.ceil(windowMs / 1000)) });
  }

  async take(key: string): Promise<number> {
    if (this.limit <= 0) return 0;
    try {
      await this.limiter.consume(key);
      return 0;
    } catch (error) {
      if (error instanceof RateLimiterRes) return Math.max(1, Math.ceil(error.msBeforeNext / 1000));
      throw error;
    }
  }
}
