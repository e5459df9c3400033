/**
 * Standard normal variates from any Rng by the Marsaglia polar method
 * (G. Marsaglia and T. A. Bray, "A convenient method for generating normal
 * variables", SIAM Review 6, 260 (1964)).
 *
 * Stateless: each call draws pairs (u, v) until one falls strictly inside the
 * unit disc (on average 4/pi pairs, i.e. ~2.55 draws) and returns one variate;
 * the second variate of the pair is discarded so that the Rng state alone
 * determines the sequence (no hidden cache to checkpoint). log and sqrt come
 * from detmath so results are bit-identical across JS engines.
 */
import { log, sqrt } from '../math/detmath.js';
import type { Rng } from './types.js';

/** One N(0, 1) variate. Consumes an even, rng-determined number of draws (>= 2). */
export function gaussian(rng: Rng): number {
  for (;;) {
    const u = 2 * rng.next() - 1;
    const v = 2 * rng.next() - 1;
    const s = u * u + v * v;
    // s = 0 would give 0 * inf; s >= 1 is outside the disc.
    if (s > 0 && s < 1) return u * sqrt((-2 * log(s)) / s);
  }
}

/** `n` independent N(mean, sigma^2) variates, drawn in index order. */
export function gaussianVector(rng: Rng, n: number, mean = 0, sigma = 1): Float64Array {
  if (!Number.isInteger(n) || n < 0) throw new Error(`gaussianVector: n must be a non-negative integer, got ${n}`);
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) out[i] = mean + sigma * gaussian(rng);
  return out;
}
