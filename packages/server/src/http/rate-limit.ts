import type { RequestHandler } from 'express';
import { ApiError } from '../errors.js';

/** Takes a token for a key: 0 when allowed, else the seconds until one is available (in this process, or shared: PgRateLimiter, RedisRateLimiter). */
export interface Limiter {
  readonly limit: number;
  take(key: string): number | Promise<number>;
}

interface Bucket {
  tokens: number;
  updated: number;
}

/**
 * The token-bucket rule every limiter here keeps, wherever its buckets
 * live: `limit` requests in a burst, `limit` regained per window,
 * continuously; a limit of 0 turns it off.
 */
export abstract class TokenBuckets implements Limiter {
  protected readonly perMs: number;
  protected lastSweep: number;

  constructor(
    readonly limit: number,
    readonly windowMs: number,
    protected readonly now: () => number = Date.now,
  ) {
    this.perMs = limit / windowMs;
    this.lastSweep = now();
  }

  get enabled(): boolean {
    return this.limit > 0;
  }

  /** Seconds until a bucket holding `tokens` (< 1) has a whole token again (at least 1). */
  protected retryAfterS(tokens: number): number {
    return Math.max(1, Math.ceil((1 - tokens) / this.perMs / 1000));
  }

  abstract take(key: string): number | Promise<number>;
}

/** Token buckets by key in this process. Idle keys are forgotten once their bucket would be full again. */
export class RateLimiter extends TokenBuckets {
  private readonly buckets = new Map<string, Bucket>();

  /** Takes one token; returns 0 when allowed, else the seconds until one is available. */
  take(key: string): number {
    if (!this.enabled) return 0;
    const now = this.now();
    if (now - this.lastSweep >= this.windowMs) this.sweep(now);
    let bucket = this.buckets.get(key);
    if (!bucket) {
      bucket = { tokens: this.limit, updated: now };
      this.buckets.set(key, bucket);
    } else {
      bucket.tokens = Math.min(this.limit, bucket.tokens + (now - bucket.updated) * this.perMs);
      bucket.updated = now;
    }
    if (bucket.tokens >= 1) {
      bucket.tokens -= 1;
      return 0;
    }
    return this.retryAfterS(bucket.tokens);
  }

  get size(): number {
    return this.buckets.size;
  }

  private sweep(now: number): void {
    this.lastSweep = now;
    for (const [key, bucket] of this.buckets) {
      if (bucket.tokens + (now - bucket.updated) * this.perMs >= this.limit) this.buckets.delete(key);
    }
  }
}

export function rateLimited(what: string, retryAfterS: number): ApiError {
  return new ApiError(429, 'rate_limited', `too many requests (${what}); retry in ${retryAfterS} s`, { 'Retry-After': String(retryAfterS) });
}

/** Middleware: one token per request from the bucket `key(req, res)` names. */
export function rateLimit(limiter: Limiter, what: string, key: (req: Parameters<RequestHandler>[0], res: Parameters<RequestHandler>[1]) => string): RequestHandler {
  const settle = (wait: number, next: (error?: unknown) => void) => (wait > 0 ? next(rateLimited(what, wait)) : next());
  return (req, res, next) => {
    const wait = limiter.take(key(req, res));
    // An in-process limiter answers at once: no promise on the rating loop's hot path (SQLite).
    if (typeof wait === 'number') settle(wait, next);
    else wait.then((seconds) => settle(seconds, next), next);
  };
}

export type ClientIp = (req: Parameters<RequestHandler>[0]) => string;

/**
 * How to find the client's address: the socket's peer, or, with "trust
 * proxy" set, what Express derives from X-Forwarded-For (req.ip, which
 * costs more per request).
 */
export function clientIpResolver(trustProxy: boolean | number | string): ClientIp {
  if (trustProxy === false) return (req) => req.socket.remoteAddress ?? 'unknown';
  return (req) => req.ip ?? req.socket.remoteAddress ?? 'unknown';
}
