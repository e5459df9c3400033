import { describe, expect, it } from 'vitest';
import { RateLimiter } from './rate-limit.js';

describe('RateLimiter', () => {
  it('allows a burst of `limit`, then refills continuously', () => {
    let now = 0;
    const limiter = new RateLimiter(4, 1000, () => now);
    for (let i = 0; i < 4; i++) expect(limiter.take('a')).toBe(0);
    expect(limiter.take('a')).toBe(1);
    expect(limiter.take('b')).toBe(0);
    now += 250; // a quarter of the window: one token back
    expect(limiter.take('a')).toBe(0);
    expect(limiter.take('a')).toBeGreaterThan(0);
  });

  it('is off at 0 and forgets idle keys', () => {
    let now = 0;
    expect(new RateLimiter(0, 1000, () => now).take('x')).toBe(0);
    const limiter = new RateLimiter(2, 1000, () => now);
    for (let i = 0; i < 100; i++) limiter.take(`ip${i}`);
    expect(limiter.size).toBe(100);
    now += 2000;
    limiter.take('fresh');
    expect(limiter.size).toBe(1);
  });
});
