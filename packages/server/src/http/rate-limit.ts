import type { ErrorRequestHandler, RequestHandler } from 'express';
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

/** A request's takes still under way (deferredRateLimit), in the order they were asked. */
const pendingTakes = new WeakMap<Parameters<RequestHandler>[1], { what: string; wait: Promise<number> }[]>();

/**
 * Like rateLimit, but a shared limiter's take (a promise: PostgreSQL,
 * Redis) does not hold the request up: the next middleware runs meanwhile,
 * so the per-IP and per-rater takes of one request go to the database
 * together, and limitsSettled(), placed before anything that changes state
 * or answers, waits for them. The middleware between must change nothing
 * (authentication reads only). An in-process limiter answers at once, as
 * rateLimit's.
 */
export function deferredRateLimit(limiter: Limiter, what: string, key: (req: Parameters<RequestHandler>[0], res: Parameters<RequestHandler>[1]) => string): RequestHandler {
  return (req, res, next) => {
    const wait = limiter.take(key(req, res));
    if (typeof wait === 'number') {
      if (wait > 0) next(rateLimited(what, wait));
      else next();
      return;
    }
    // Answered by limitsSettled; until then a rejection must not count as unhandled.
    wait.catch(() => undefined);
    const pending = pendingTakes.get(res);
    if (pending) pending.push({ what, wait });
    else pendingTakes.set(res, [{ what, wait }]);
    next();
  };
}

/**
 * Waits for the request's deferred takes: the first that found its bucket
 * empty answers 429 (before any other error the middleware between raised,
 * as if it had been checked first); else the request goes on (or on to
 * that error). A pair of middleware: the plain one and its error form.
 */
export function limitsSettled(): [RequestHandler, ErrorRequestHandler] {
  const settle = async (res: Parameters<RequestHandler>[1], next: (error?: unknown) => void, error?: unknown): Promise<void> => {
    const pending = pendingTakes.get(res);
    if (!pending) return next(error);
    pendingTakes.delete(res);
    let waits: number[];
    try {
      waits = await Promise.all(pending.map((take) => take.wait));
    } catch (takeError) {
      return next(takeError);
    }
    const refused = waits.findIndex((wait) => wait > 0);
    if (refused >= 0) return next(rateLimited(pending[refused]!.what, waits[refused]!));
    next(error);
  };
  return [(_req, res, next) => void settle(res, next), (error: unknown, _req, res, next) => void settle(res, next, error)];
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
