/**
 * Seeded generator: Chris Doty-Humphrey's sfc32 ("Small Fast Chaotic", from
 * the PractRand suite), 128 bits of state, pure 32-bit integer arithmetic
 * (`| 0`, `>>> 0`, shifts, rotations), so every JS engine produces the same
 * bits. It passes PractRand and BigCrush, and its 32-bit counter word
 * guarantees a period of at least 2^32 from any state (typical period ~2^127),
 * including the all-zero state.
 *
 * Seeding: the seed's low and high 32-bit halves are folded through the
 * splitmix32 / murmur3 finaliser (a bijection with full avalanche), which
 * fills the four words, then 12 rounds are discarded as the author
 * recommends. Seeds 1 and 2 therefore start from unrelated states.
 *
 * Output: `next()` uses ONE 32-bit output divided by 2^32, i.e. a multiple of
 * 2^-32 in [0, 1 - 2^-32]. One draw = one sfc32 step, which keeps draw
 * accounting simple; 32 bits is ample for selection, mutation and noise.
 */
import type { Rng, RngState } from './types.js';

/** 2^32, for turning a uint32 into [0, 1). */
export const TWO_POW_32 = 4294967296;
/** Rounds discarded after seeding (sfc author's recommendation). */
export const SFC32_WARMUP_ROUNDS = 12;
/** Weyl increment of splitmix32: 2^32 / golden ratio. */
const GOLDEN_GAMMA = 0x9e3779b9;
/** Keeps the seeded stream and streams derived for other uses (e.g. chaos perturbation) apart. */
export const SEEDED_SALT = 0x5eed0001;

export type Words = [number, number, number, number];

/** murmur3 fmix32 (the splitmix32 output function): a bijection on uint32 with full avalanche. */
export function mix32(value: number): number {
  let z = value >>> 0;
  z = Math.imul(z ^ (z >>> 16), 0x85ebca6b);
  z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35);
  return (z ^ (z >>> 16)) >>> 0;
}

/** Throws unless the seed is an integer JS can represent exactly. */
export function assertSeed(seed: number): void {
  if (!Number.isSafeInteger(seed)) {
    throw new Error(`rng seed must be a safe integer, got ${String(seed)}`);
  }
}

/**
 * Four well-mixed uint32 words from an integer seed (up to 53 bits; negative
 * seeds are taken in two's complement) and a salt naming the stream's use.
 */
export function seedWords(seed: number, salt: number): Words {
  assertSeed(seed);
  const lo = seed >>> 0; // ToUint32 is exact modulo 2^32 for any safe integer
  const hi = Math.floor(seed / TWO_POW_32) >>> 0;
  // Fold both halves into the splitmix state so seeds differing only in the high half differ too.
  let s = mix32(mix32(lo ^ salt) ^ hi);
  const next = (): number => {
    s = (s + GOLDEN_GAMMA) >>> 0;
    return mix32(s);
  };
  return [next(), next(), next(), next()];
}

/** One sfc32 round: advances `w` in place and returns a uint32. */
export function sfc32Step(w: Words): number {
  const [a, b, c, d] = w;
  const t = (((a + b) | 0) + d) | 0;
  w[0] = (b ^ (b >>> 9)) >>> 0;
  w[1] = (c + (c << 3)) >>> 0;
  const rotated = (c << 21) | (c >>> 11);
  w[2] = (rotated + t) >>> 0;
  w[3] = (d + 1) >>> 0;
  return t >>> 0;
}

/** Words ready for use: seeded, then warmed up. */
export function sfc32FromSeed(seed: number, salt: number): Words {
  const w = seedWords(seed, salt);
  for (let i = 0; i < SFC32_WARMUP_ROUNDS; i++) sfc32Step(w);
  return w;
}

function assertWords(words: readonly number[]): void {
  if (words.length !== 4 || !words.every((v) => Number.isInteger(v) && v >= 0 && v <= 0xffffffff)) {
    throw new Error(`seeded rng state needs four uint32 words, got ${JSON.stringify(words)}`);
  }
}

/** A generator continuing from the given words (copied; the caller's array is not touched). */
export function restoreSeededRng(words: readonly number[]): Rng {
  assertWords(words);
  const w: Words = [words[0]!, words[1]!, words[2]!, words[3]!];
  return {
    kind: 'seeded',
    next: () => sfc32Step(w) / TWO_POW_32,
    getState: (): RngState => ({ kind: 'seeded', words: [w[0], w[1], w[2], w[3]] }),
  };
}

export function createSeededRng(seed: number): Rng {
  return restoreSeededRng(sfc32FromSeed(seed, SEEDED_SALT));
}
