/**
 * Chaotic-map generator: the fully chaotic logistic map x <- 4x(1-x).
 *
 * References:
 * - S. C. Phatak and S. S. Rao, "Logistic map: A possible random-number
 *   generator", Phys. Rev. E 51, 3670 (1995): the map at r = 4 as a source of
 *   random numbers, its arcsine invariant density and the transformation to a
 *   uniform variate.
 * - S. M. Ulam and J. von Neumann (1947), who first proposed this map as a
 *   random-number generator.
 * - C. Grebogi, E. Ott and J. A. Yorke, "Roundoff-induced periodicity and the
 *   correlation dimension of chaotic attractors", Phys. Rev. A 38, 3688 (1988):
 *   why a chaotic map iterated in finite precision ends on a periodic orbit.
 *
 * Design:
 * 1. Uniform output. The invariant density of the map is the arcsine density
 *    1 / (pi sqrt(x(1-x))); with x = sin^2(pi u / 2) the map becomes the tent
 *    map on u, which preserves the uniform density, so
 *    u = (2/pi) asin(sqrt(x)) = (2/pi) atan2(sqrt(x), sqrt(1-x)) is uniform.
 *    atan2 is used because asin(sqrt(x)) loses precision as x -> 1.
 * 2. Decorrelation. Successive iterates are a deterministic function of each
 *    other (u' = tent(u)), so a pair test fails badly. Each output therefore
 *    skips DECIMATION iterates: u_{n+1} = tent^16(u_n) is a 65536-piece
 *    zig-zag, finer than any 10x10 (or 100x100) pair grid can resolve, and
 *    each output consumes 16 fresh bits of the orbit.
 * 3. Finite-precision failures. In doubles the orbit can (a) hit 0.5 and go
 *    1 -> 0 -> 0 forever, (b) land exactly on the fixed point 0.75, (c) creep
 *    along 0 or 1 for many steps, or (d) fall into one of the round-off cycles
 *    that every finite-precision map ends in (Grebogi et al.). Defences:
 *    - Every output adds a tiny perturbation x += x(1-x) * eta, with
 *      |eta| <= PERTURB_SCALE drawn from a small sfc32 stream (`perturb`).
 *      The factor x(1-x) keeps x inside (0, 1). A kick starts far below the
 *      output's leading 32 bits but the map doubles it every iterate, so it
 *      reaches them about two outputs later: no round-off cycle can persist,
 *      and the orbit inherits the perturbation stream's period (at least 2^32
 *      outputs, typically ~2^127). The map still does the mixing; the kicks
 *      only keep finite precision from closing the orbit.
 *    - Every iterate is checked; if x leaves [DEGENERATE_MARGIN,
 *      1 - DEGENERATE_MARGIN] (covers 0, 1, and the slow creep near them) or
 *      equals 0.75, x is re-seeded from the perturbation stream with the
 *      invariant density. Legitimate orbits enter those margins with
 *      probability ~1e-6 per iterate, so the output distribution is unchanged
 *      to well below what any test on 1e6 samples can see.
 *
 * Cost per output: 1 perturbation word, 16 multiply-subtracts, one atan2 and
 * two sqrt from detmath (bit-identical across engines), plus one sin per rare
 * re-seed. The state is { x, perturb words, steps } with steps = outputs so far.
 */
import { atan2, sin, sqrt } from '../math/detmath.js';
import { sfc32FromSeed, sfc32Step, TWO_POW_32 } from './seeded.js';
import type { Words } from './seeded.js';
import type { Rng, RngState } from './types.js';

/** Logistic iterates per output (see design note 2). */
export const DECIMATION = 16;
/** Largest relative perturbation added per output, 2^-36 (see design note 3). */
export const PERTURB_SCALE = 2 ** -36;
/** Orbits closer than this to 0 or 1 are treated as collapsed, 2^-40. */
export const DEGENERATE_MARGIN = 2 ** -40;
/** The map's non-trivial fixed point, exactly representable. */
export const FIXED_POINT = 0.75;
/** Distinguishes the perturbation stream from the 'seeded' stream of the same seed. */
export const CHAOS_SALT = 0xc4a05001;
/** Largest double below 1; the output guard for rounding in atan2. */
const ONE_MINUS_ULP = 1 - 2 ** -53;
const TWO_OVER_PI = 2 / Math.PI;
const HALF_PI = Math.PI / 2;

type ChaosState = Extract<RngState, { kind: 'chaos' }>;

/** True when the orbit has collapsed or is stuck (design note 3). */
export function isDegenerate(x: number): boolean {
  // Written with negations so that NaN also counts as degenerate.
  return !(x >= DEGENERATE_MARGIN && x <= 1 - DEGENERATE_MARGIN) || x === FIXED_POINT;
}

/** A fresh point with the invariant (arcsine) density: x = sin^2(pi v / 2), v uniform in (0, 1). */
function freshPoint(perturb: Words): number {
  for (;;) {
    const v = (sfc32Step(perturb) + 0.5) / TWO_POW_32;
    const s = sin(HALF_PI * v);
    const x = s * s;
    if (!isDegenerate(x)) return x;
  }
}

/** Uniform variate from a point of the orbit (design note 1). */
export function toUniform(x: number): number {
  const u = TWO_OVER_PI * atan2(sqrt(x), sqrt(1 - x));
  return u < 1 ? u : ONE_MINUS_ULP;
}

/** Small, deterministic kick: x(1-x) * eta with eta in [-PERTURB_SCALE, PERTURB_SCALE). */
function perturbed(x: number, perturb: Words): number {
  const eta = (sfc32Step(perturb) / TWO_POW_32 - 0.5) * (2 * PERTURB_SCALE);
  return x + x * (1 - x) * eta;
}

/** Advances the orbit by one output's worth of iterates; mutates `perturb`. */
export function advance(x: number, perturb: Words): number {
  let y = perturbed(x, perturb);
  if (isDegenerate(y)) y = freshPoint(perturb);
  for (let i = 0; i < DECIMATION; i++) {
    y = 4 * y * (1 - y);
    if (isDegenerate(y)) y = freshPoint(perturb);
  }
  return y;
}

function assertChaosState(state: ChaosState): void {
  const { x, perturb, steps } = state;
  if (typeof x !== 'number' || !(x >= 0 && x <= 1)) {
    throw new Error(`chaos rng state: x must be a number in [0, 1], got ${String(x)}`);
  }
  if (perturb.length !== 4 || !perturb.every((v) => Number.isInteger(v) && v >= 0 && v <= 0xffffffff)) {
    throw new Error(`chaos rng state: perturb needs four uint32 words, got ${JSON.stringify(perturb)}`);
  }
  if (!Number.isSafeInteger(steps) || steps < 0) {
    throw new Error(`chaos rng state: steps must be a non-negative integer, got ${String(steps)}`);
  }
}

/**
 * Continues from a snapshot. Any x in [0, 1] is accepted, including the
 * degenerate 0, 0.5, 0.75 and 1: the first output re-seeds from `perturb`.
 */
export function restoreChaosRng(state: ChaosState): Rng {
  assertChaosState(state);
  let x = state.x;
  let steps = state.steps;
  const perturb: Words = [state.perturb[0], state.perturb[1], state.perturb[2], state.perturb[3]];
  return {
    kind: 'chaos',
    next: () => {
      x = advance(x, perturb);
      steps += 1;
      return toUniform(x);
    },
    getState: (): RngState => ({
      kind: 'chaos',
      x,
      perturb: [perturb[0], perturb[1], perturb[2], perturb[3]],
      steps,
    }),
  };
}

export function createChaosRng(seed: number): Rng {
  const perturb = sfc32FromSeed(seed, CHAOS_SALT);
  const x = freshPoint(perturb);
  return restoreChaosRng({ kind: 'chaos', x, perturb, steps: 0 });
}
