import type { Redis } from 'ioredis';
import { TokenBuckets } from './rate-limit.js';

/**
 * One request's take from a bucket, atomically in Redis (a script runs
 * alone): refill for the time since the bucket's last update (never
 * backwards: instances' clocks differ a little), take a token if there is a
 * whole one, and let the key expire once the bucket would be full again (a
 * full bucket and a missing one behave the same). Returns {taken, tokens}.
 */
const TAKE_SCRIPT = `
local limit = tonumber(ARGV[1])
local now = tonumber(ARGV[2])
local perMs = tonumber(ARGV[3])
local ttl = tonumber(ARGV[4])
local stored = redis.call('HMGET', KEYS[1], 'tokens', 'updated')
local tokens = limit
local updated = now
if stored[1] then
  tokens = tonumber(stored[1])
  updated = tonumber(stored[2])
  local elapsed = now - updated
  if elapsed < 0 then elapsed = 0 end
  tokens = math.min(limit, tokens + elapsed * perMs)
  if now > updated then updated = now end
end
local taken = 0
if tokens >= 1 then
  tokens = tokens - 1
  taken = 1
end
redis.call('HSET', KEYS[1], 'tokens', string.format('%.17g', tokens), 'updated', string.format('%d', updated))
redis.call('PEXPIRE', KEYS[1], ttl)
return {taken, string.format('%.17g', tokens)}
`;

type TakeCommand = (key: string, limit: number, now: number, perMs: number, ttlMs: number) => Promise<[number, string]>;

/**
 * A limit shared by every instance through Redis (CROWDANIM_REDIS_URL):
 * the same token buckets as RateLimiter and PgRateLimiter (`limit` in a
 * burst, `limit` regained per window, continuously), one hash per key
 * updated by one script per request, so concurrent requests of several
 * instances never take the same token twice. Time is this instance's clock
 * (`now`), as on PostgreSQL. Keys carry the limiter's name. Should Redis
 * not answer, the request fails (500) rather than going unlimited.
 */
export class RedisRateLimiter extends TokenBuckets {
  private readonly command: TakeCommand;
  private readonly prefix: string;

  constructor(
    client: Redis,
    name: string,
    limit: number,
    windowMs: number,
    now: () => number = Date.now,
  ) {
    super(limit, windowMs, now);
    // Not rate-limiter-flexible's crowdanim:rate:<name>:<key> strings: an instance of an older version may still write those.
    this.prefix = `crowdanim:bucket:${name}:`;
    if (!('crowdanimTakeToken' in client)) client.defineCommand('crowdanimTakeToken', { numberOfKeys: 1, lua: TAKE_SCRIPT });
    const defined = (client as unknown as { crowdanimTakeToken: TakeCommand }).crowdanimTakeToken;
    this.command = defined.bind(client);
  }

  async take(key: string): Promise<number> {
    if (!this.enabled) return 0;
    // Full again a window after the last take at the latest: the key may go then.
    const [taken, tokens] = await this.command(`${this.prefix}${key}`, this.limit, Math.round(this.now()), this.perMs, Math.ceil(this.windowMs));
    return taken === 1 ? 0 : this.retryAfterS(Number(tokens));
  }
}
