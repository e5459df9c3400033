import { RateLimiter, type Limiter } from '../http/rate-limit.js';

/**
 * A shared limiter's answers beside the in-process RateLimiter's, over one
 * sequence of takes on one key (a burst past the limit of 4 a second, then
 * refills of several lengths): [shared, in-process] per take.
 */
export async function besideInProcessRule(make: (limit: number, windowMs: number, now: () => number) => Limiter): Promise<[number, number][]> {
  let now = 1_000_000;
  const shared = make(4, 1000, () => now);
  const local = new RateLimiter(4, 1000, () => now);
  const answers: [number, number][] = [];
  for (const step of [0, 0, 0, 0, 0, 0, 250, 0, 0, 100, 400, 0, 0, 0, 5000, 0]) {
    now += step;
    answers.push([await shared.take('a'), local.take('a')]);
  }
  return answers;
}
