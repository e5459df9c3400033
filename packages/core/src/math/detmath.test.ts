import { readFileSync } from 'node:fs';
import { afterAll, describe, expect, it } from 'vitest';
import * as dm from './detmath.js';

/* ------------------------------------------------------------------------ */
/* Helpers: seeded PRNG, random doubles, ulp distance                        */
/* ------------------------------------------------------------------------ */

/** mulberry32: tiny, fast, seeded 32-bit PRNG. */
function mulberry32(seed: number): () => number {
  let a = seed | 0;
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return (t ^ (t >>> 14)) >>> 0;
  };
}

const rng32 = mulberry32(0x5eed1234);
const view = new DataView(new ArrayBuffer(8));

/** Uniform double in [0, 1) with 53 random bits. */
function u01(): number {
  return ((rng32() >>> 5) * 67108864 + (rng32() >>> 6)) / 9007199254740992;
}

function uniform(lo: number, hi: number): number {
  return lo + (hi - lo) * u01();
}

function randInt(lo: number, hi: number): number {
  return lo + Math.floor(u01() * (hi - lo + 1));
}

function randSign(): number {
  return rng32() & 1 ? -1 : 1;
}

function fromBits(hi: number, lo: number): number {
  view.setUint32(0, hi >>> 0);
  view.setUint32(4, lo >>> 0);
  return view.getFloat64(0);
}

/** Random positive double with unbiased exponent uniform in [eMin, eMax] and random mantissa. */
function randBinade(eMin: number, eMax: number): number {
  const e = randInt(eMin, eMax);
  const mant = fromBits(0x3ff00000 | (rng32() & 0xfffff), rng32()); // [1, 2)
  // scale by 2^e exactly (in two steps to stay clear of overflow/underflow of the factor)
  const e1 = e >> 1;
  const e2 = e - e1;
  return mant * fromBits((1023 + e1) << 20, 0) * fromBits((1023 + e2) << 20, 0);
}

/** Random positive subnormal. */
function randSubnormal(): number {
  return fromBits(rng32() & 0xfffff, rng32()) || Number.MIN_VALUE;
}

/** Map a double to a monotonically ordered integer (+0 and -0 both map to 0). */
function ordered(x: number): bigint {
  view.setFloat64(0, x);
  const bits = view.getBigUint64(0);
  return bits >> 63n ? -(bits & 0x7fffffffffffffffn) : bits;
}

/** Distance in ulps between two doubles; NaN vs NaN is 0, NaN vs number is Infinity, +0 vs -0 is 0. */
function ulpDist(a: number, b: number): number {
  if (a === b) return 0;
  if (a !== a || b !== b) return a !== a && b !== b ? 0 : Infinity;
  const d = ordered(a) - ordered(b);
  return Number(d < 0n ? -d : d);
}

function show(x: number): string {
  return Object.is(x, -0) ? '-0' : String(x);
}

/* ------------------------------------------------------------------------ */
/* Bookkeeping + per-function summary printed once                           */
/* ------------------------------------------------------------------------ */

interface Stat {
  samples: number;
  maxUlp: number;
  differing: number;
  worst: string;
}

const stats = new Map<string, Stat>();

function stat(name: string): Stat {
  let s = stats.get(name);
  if (!s) {
    s = { samples: 0, maxUlp: 0, differing: 0, worst: '' };
    stats.set(name, s);
  }
  return s;
}

afterAll(() => {
  const lines = ['detmath: max error vs Math.* (ulps) over random samples'];
  for (const [name, s] of stats) {
    lines.push(
      `  ${name.padEnd(6)} max ${s.maxUlp} ulp  (${s.differing}/${s.samples} samples differ)` +
        (s.maxUlp > 0 ? `  worst at ${s.worst}` : ''),
    );
  }
  console.log(lines.join('\n'));
});

type Unary = (x: number) => number;
type Binary = (x: number, y: number) => number;

/** Compare f against ref on `count` inputs from each generator; returns the max ulp distance. */
function sweepUnary(name: string, f: Unary, ref: Unary, gens: ReadonlyArray<readonly [number, () => number]>): number {
  const s = stat(name);
  for (const [count, gen] of gens) {
    for (let i = 0; i < count; i++) {
      const x = gen();
      const got = f(x);
      const want = ref(x);
      if (got === want || (got !== got && want !== want)) {
        s.samples++;
        continue;
      }
      const d = ulpDist(got, want);
      s.samples++;
      if (d > 0) s.differing++;
      if (d > s.maxUlp) {
        s.maxUlp = d;
        s.worst = `${name}(${show(x)}) = ${show(got)}, Math: ${show(want)}`;
      }
    }
  }
  return s.maxUlp;
}

function sweepBinary(
  name: string,
  f: Binary,
  ref: Binary,
  gens: ReadonlyArray<readonly [number, () => readonly [number, number]]>,
): number {
  const s = stat(name);
  for (const [count, gen] of gens) {
    for (let i = 0; i < count; i++) {
      const [x, y] = gen();
      const got = f(x, y);
      const want = ref(x, y);
      s.samples++;
      if (got === want || (got !== got && want !== want)) continue;
      const d = ulpDist(got, want);
      if (d > 0) s.differing++;
      if (d > s.maxUlp) {
        s.maxUlp = d;
        s.worst = `${name}(${show(x)}, ${show(y)}) = ${show(got)}, Math: ${show(want)}`;
      }
    }
  }
  return s.maxUlp;
}

/* ------------------------------------------------------------------------ */
/* Special values                                                            */
/* ------------------------------------------------------------------------ */

const MIN_NORMAL = 2.2250738585072014e-308;
const MAX_SUBNORMAL = 2.225073858507201e-308;

const SPECIALS: readonly number[] = [
  NaN, Infinity, -Infinity, 0, -0, 1, -1, 0.5, -0.5, 2, -2, 3, -3, 0.25, 1.5, -1.5, 0.1, -0.1, 10, -10,
  Number.MIN_VALUE, -Number.MIN_VALUE, MIN_NORMAL, -MIN_NORMAL, MAX_SUBNORMAL, Number.MAX_VALUE, -Number.MAX_VALUE,
  Number.EPSILON, 1 + Number.EPSILON, 1 - Number.EPSILON / 2, -1 - Number.EPSILON, -1 + Number.EPSILON / 2,
  Math.PI, -Math.PI, Math.PI / 2, -Math.PI / 2, Math.PI / 4, 2 * Math.PI, 3 * Math.PI / 2,
  1e-300, -1e-300, 1e300, -1e300,
  7.09782712893383973096e2, 709.79, -7.45133219101941108420e2, -745.14, -708.4, 22, -22, 0.6744, 2.4375, 0.4375,
  1e22, -1e22, 9007199254740992, 9007199254740993, 2147483648, 4294967296, 18446744073709552000, 1e6, 0.3, 0.975,
  -0.975, 56 * Math.LN2, Math.LN2 / 2, 1.5 * Math.LN2, 3.725290298461914e-9, 1e-17, -1e-17, 5e-324 * 3,
];

function checkSpecialUnary(name: string, f: Unary, ref: Unary): void {
  for (const x of SPECIALS) {
    const got = f(x);
    const want = ref(x);
    const label = `${name}(${show(x)}) = ${show(got)}, Math: ${show(want)}`;
    if (want !== want || want === 0 || !Number.isFinite(want)) {
      // NaN, signed zeros and infinities must match exactly
      expect(Object.is(got, want), label).toBe(true);
    } else {
      expect(ulpDist(got, want), label).toBeLessThanOrEqual(1);
    }
  }
}

function checkSpecialBinary(name: string, f: Binary, ref: Binary, ys: readonly number[] = SPECIALS): void {
  for (const x of SPECIALS) {
    for (const y of ys) {
      const got = f(x, y);
      const want = ref(x, y);
      const label = `${name}(${show(x)}, ${show(y)}) = ${show(got)}, Math: ${show(want)}`;
      if (want !== want || want === 0 || !Number.isFinite(want)) {
        expect(Object.is(got, want), label).toBe(true);
      } else {
        expect(ulpDist(got, want), label).toBeLessThanOrEqual(1);
      }
    }
  }
}

/* ------------------------------------------------------------------------ */
/* Input generators                                                          */
/* ------------------------------------------------------------------------ */

const N = 20_000; // samples per generator; every function gets >= 1e5 samples in total

const tiny = (): number => randSign() * randBinade(-70, -1);
const signed = (g: () => number) => (): number => randSign() * g();
/** Near k*pi/2 for random k up to kMax: the exact double k*(pi/2), optionally nudged by a few ulps. */
const nearHalfPiMultiple = (kMax: number) => (): number => {
  const k = randInt(1, kMax);
  let x = k * (Math.PI / 2);
  const nudge = randInt(-4, 4);
  for (let i = 0; i < Math.abs(nudge); i++) {
    view.setFloat64(0, x);
    const b = view.getBigUint64(0) + (nudge > 0 ? 1n : -1n);
    view.setBigUint64(0, b);
    x = view.getFloat64(0);
  }
  return randSign() * x;
};

const trigGens: ReadonlyArray<readonly [number, () => number]> = [
  [N, tiny],
  [N, () => uniform(-Math.PI, Math.PI)],
  [N, () => uniform(-100, 100)],
  [N, nearHalfPiMultiple(64)],
  [N, nearHalfPiMultiple(1_000_000)],
  [N, () => uniform(-1e6, 1e6)],
  [N, signed(() => randBinade(20, 1023))], // huge: 1e6 .. 1.8e308 (Payne-Hanek)
  [N / 4, signed(() => randBinade(28, 70))],
];

/* ------------------------------------------------------------------------ */
/* Tests                                                                     */
/* ------------------------------------------------------------------------ */

describe('detmath: random sweeps vs Math (<= 1 ulp)', () => {
  it('sin', () => {
    expect(sweepUnary('sin', dm.sin, Math.sin, trigGens)).toBeLessThanOrEqual(1);
  });

  it('cos', () => {
    expect(sweepUnary('cos', dm.cos, Math.cos, trigGens)).toBeLessThanOrEqual(1);
  });

  it('tan', () => {
    expect(sweepUnary('tan', dm.tan, Math.tan, trigGens)).toBeLessThanOrEqual(1);
  });

  it('atan', () => {
    const gens = [
      [N, tiny],
      [N, () => uniform(-3, 3)],
      [N, () => uniform(-0.5, 0.5)],
      [N, signed(() => randBinade(-10, 10))],
      [N, signed(() => randBinade(-1074, 1023))],
      [N, signed(() => randBinade(60, 70))],
    ] as const;
    expect(sweepUnary('atan', dm.atan, Math.atan, gens)).toBeLessThanOrEqual(1);
  });

  it('atan2', () => {
    const gens = [
      [N, () => [uniform(-10, 10), uniform(-10, 10)] as const],
      [N, () => [uniform(-1, 1), uniform(-1e-3, 1e-3)] as const],
      [N, () => [randSign() * randBinade(-30, 30), randSign() * randBinade(-30, 30)] as const],
      [N, () => [randSign() * randBinade(-1074, 1023), randSign() * randBinade(-1074, 1023)] as const],
      [N, () => [randSign() * randBinade(-70, 70), randSign() * randBinade(-3, 3)] as const],
      [N, () => [uniform(-1, 1), randSign()] as const], // x = +-1 (fast path)
    ] as const;
    expect(sweepBinary('atan2', dm.atan2, Math.atan2, gens)).toBeLessThanOrEqual(1);
  });

  it('exp', () => {
    const gens = [
      [N, tiny],
      [N, () => uniform(-1, 1)],
      [N, () => uniform(-745.2, 709.8)],
      [N, () => uniform(-745.2, -700)], // subnormal results
      [N, () => uniform(700, 709.8)], // near overflow
      [N, () => uniform(-50, 50)],
      [N / 4, () => randSign() * randSubnormal()],
    ] as const;
    expect(sweepUnary('exp', dm.exp, Math.exp, gens)).toBeLessThanOrEqual(1);
  });

  it('expm1', () => {
    const gens = [
      [N, tiny],
      [N, () => uniform(-1, 1)],
      [N, () => uniform(-40, 40)],
      [N, () => uniform(-750, 709.8)],
      [N, signed(() => randBinade(-60, 0))],
      [N, () => uniform(-0.35, 0.35)],
      [N / 4, () => randSign() * randSubnormal()],
    ] as const;
    expect(sweepUnary('expm1', dm.expm1, Math.expm1, gens)).toBeLessThanOrEqual(1);
  });

  it('log', () => {
    const gens = [
      [N, () => randBinade(-1022, 1023)],
      [N, randSubnormal],
      [N, () => uniform(0.5, 2)],
      [N, () => 1 + randSign() * randBinade(-52, -10)],
      [N, () => uniform(0, 1e6)],
      [N, () => uniform(0.7, 1.45)],
    ] as const;
    expect(sweepUnary('log', dm.log, Math.log, gens)).toBeLessThanOrEqual(1);
  });

  it('log1p', () => {
    const gens = [
      [N, tiny],
      [N, () => uniform(-1, 1)],
      [N, () => uniform(-0.3, 0.42)],
      [N, () => randBinade(-10, 1023)],
      [N, () => -1 + randBinade(-52, -1)], // near -1
      [N, randSubnormal],
    ] as const;
    expect(sweepUnary('log1p', dm.log1p, Math.log1p, gens)).toBeLessThanOrEqual(1);
  });

  it('pow', () => {
    const gens = [
      [N, () => [uniform(0, 10), uniform(-50, 50)] as const],
      [N, () => [randBinade(-100, 100), uniform(-5, 5)] as const],
      [N, () => [uniform(-10, 10), randInt(-40, 40)] as const], // negative bases, integer exponents
      [N, () => [randInt(-20, 20), randInt(-20, 20)] as const], // integer ** integer (exact when representable)
      [N, () => [1 + randSign() * randBinade(-40, -21), randSign() * randBinade(20, 40)] as const], // base ~1, huge y
      [N, () => [uniform(0.5, 2), randSign() * uniform(700, 1100)] as const], // near overflow/underflow
      [N, () => [randSubnormal(), uniform(-1.1, 1.1)] as const],
      [N, () => [randBinade(-1022, 1023), randSign() * randBinade(-10, 1)] as const],
      [N, () => [uniform(0, 100), [0.5, -0.5, 1 / 3, 1.5, 2.5, -2][randInt(0, 5)]!] as const],
    ] as const;
    expect(sweepBinary('pow', dm.pow, Math.pow, gens)).toBeLessThanOrEqual(1);
  });

  it('tanh', () => {
    const gens = [
      [N, tiny],
      [N, () => uniform(-1, 1)],
      [N, () => uniform(-25, 25)],
      [N, () => uniform(-3, 3)],
      [N, signed(() => randBinade(-30, 6))],
    ] as const;
    expect(sweepUnary('tanh', dm.tanh, Math.tanh, gens)).toBeLessThanOrEqual(1);
  });

  it('sqrt', () => {
    const gens = [
      [N, () => randBinade(-1022, 1023)],
      [N, randSubnormal],
      [N, () => uniform(0, 100)],
      [N, () => uniform(-1, 1)],
      [N, () => randBinade(-60, 60)],
    ] as const;
    expect(sweepUnary('sqrt', dm.sqrt, Math.sqrt, gens)).toBeLessThanOrEqual(1);
  });

  it('hypot', () => {
    const gens = [
      [N, () => [uniform(-10, 10), uniform(-10, 10)] as const],
      [N, () => [uniform(-1, 1), uniform(-1e-4, 1e-4)] as const],
      [N, () => [randSign() * randBinade(-1074, 1023), randSign() * randBinade(-1074, 1023)] as const],
      [N, () => [randSign() * randBinade(1000, 1023), randSign() * randBinade(1000, 1023)] as const], // no overflow
      [N, () => [randSign() * randSubnormal(), randSign() * randSubnormal()] as const], // no underflow
      [N, () => [randSign() * randBinade(-20, 20), randSign() * randBinade(-20, 20)] as const],
    ] as const;
    expect(sweepBinary('hypot', dm.hypot, Math.hypot, gens)).toBeLessThanOrEqual(1);
  });

  it('asin', () => {
    const gens = [
      [N, tiny],
      [N, () => uniform(-1, 1)],
      [N, () => uniform(-0.5, 0.5)],
      [N, () => randSign() * (1 - randBinade(-53, -2))], // near +-1
      [N, () => randSign() * uniform(0.5, 1)],
    ] as const;
    expect(sweepUnary('asin', dm.asin, Math.asin, gens)).toBeLessThanOrEqual(1);
  });

  it('acos', () => {
    const gens = [
      [N, tiny],
      [N, () => uniform(-1, 1)],
      [N, () => uniform(-0.5, 0.5)],
      [N, () => randSign() * (1 - randBinade(-53, -2))], // near +-1
      [N, () => randSign() * uniform(0.5, 1)],
    ] as const;
    expect(sweepUnary('acos', dm.acos, Math.acos, gens)).toBeLessThanOrEqual(1);
  });
});

describe('detmath: special values vs Math (exact for NaN / +-0 / +-Infinity results)', () => {
  const unary: ReadonlyArray<readonly [string, Unary, Unary]> = [
    ['sin', dm.sin, Math.sin],
    ['cos', dm.cos, Math.cos],
    ['tan', dm.tan, Math.tan],
    ['atan', dm.atan, Math.atan],
    ['exp', dm.exp, Math.exp],
    ['expm1', dm.expm1, Math.expm1],
    ['log', dm.log, Math.log],
    ['log1p', dm.log1p, Math.log1p],
    ['tanh', dm.tanh, Math.tanh],
    ['sqrt', dm.sqrt, Math.sqrt],
    ['asin', dm.asin, Math.asin],
    ['acos', dm.acos, Math.acos],
  ];
  for (const [name, f, ref] of unary) {
    it(name, () => checkSpecialUnary(name, f, ref));
  }

  it('atan2 (all pairs)', () => checkSpecialBinary('atan2', dm.atan2, Math.atan2));
  it('hypot (all pairs)', () => checkSpecialBinary('hypot', dm.hypot, Math.hypot));
  it('pow (all pairs, plus integer / half-integer exponents)', () => {
    checkSpecialBinary('pow', dm.pow, Math.pow);
    const ys = [-1075, -1074, -1024, -1023, -5, -4, -2.5, -1.5, -1 / 3, 1 / 3, 4, 5, 7, 52, 53, 1023, 1024, 1e10, 1e20];
    checkSpecialBinary('pow', dm.pow, Math.pow, ys);
  });

  it('documented ECMAScript edge cases', () => {
    expect(Number.isNaN(dm.sin(Infinity))).toBe(true);
    expect(Number.isNaN(dm.cos(-Infinity))).toBe(true);
    expect(Number.isNaN(dm.tan(NaN))).toBe(true);
    expect(Object.is(dm.sin(-0), -0)).toBe(true);
    expect(Object.is(dm.tan(-0), -0)).toBe(true);
    expect(Object.is(dm.atan(-0), -0)).toBe(true);
    expect(Object.is(dm.asin(-0), -0)).toBe(true);
    expect(Object.is(dm.expm1(-0), -0)).toBe(true);
    expect(Object.is(dm.log1p(-0), -0)).toBe(true);
    expect(Object.is(dm.tanh(-0), -0)).toBe(true);
    expect(dm.cos(-0)).toBe(1);
    expect(dm.exp(-Infinity)).toBe(0);
    expect(dm.exp(Infinity)).toBe(Infinity);
    expect(dm.exp(1)).toBe(Math.E);
    expect(dm.expm1(-Infinity)).toBe(-1);
    expect(dm.log(0)).toBe(-Infinity);
    expect(dm.log(-0)).toBe(-Infinity);
    expect(Number.isNaN(dm.log(-1))).toBe(true);
    expect(Number.isNaN(dm.log(-Infinity))).toBe(true);
    expect(Object.is(dm.log(1), 0)).toBe(true);
    expect(dm.log1p(-1)).toBe(-Infinity);
    expect(Number.isNaN(dm.log1p(-2))).toBe(true);
    expect(dm.pow(NaN, 0)).toBe(1);
    expect(dm.pow(NaN, -0)).toBe(1);
    expect(Number.isNaN(dm.pow(1, Infinity))).toBe(true); // JS, unlike C
    expect(Number.isNaN(dm.pow(-1, -Infinity))).toBe(true);
    expect(Number.isNaN(dm.pow(1, NaN))).toBe(true); // JS, unlike C
    expect(Number.isNaN(dm.pow(-8, 1 / 3))).toBe(true);
    expect(dm.pow(-0, -3)).toBe(-Infinity);
    expect(dm.pow(-0, -2)).toBe(Infinity);
    expect(Object.is(dm.pow(-0, 3), -0)).toBe(true);
    expect(Object.is(dm.pow(-0, 0.5), 0)).toBe(true);
    expect(dm.pow(-Infinity, 0.5)).toBe(Infinity);
    expect(Object.is(dm.pow(-Infinity, -3), -0)).toBe(true);
    expect(dm.pow(2, 10)).toBe(1024);
    expect(dm.pow(3, 33)).toBe(5559060566555523);
    expect(dm.pow(-3, 3)).toBe(-27);
    expect(dm.pow(10, -2)).toBe(Math.pow(10, -2));
    expect(Object.is(dm.atan2(0, -0), Math.PI)).toBe(true);
    expect(Object.is(dm.atan2(-0, -0), -Math.PI)).toBe(true);
    expect(Object.is(dm.atan2(-0, 0), -0)).toBe(true);
    expect(Object.is(dm.atan2(0, 0), 0)).toBe(true);
    expect(Object.is(dm.atan2(-0, 5), -0)).toBe(true);
    expect(dm.atan2(-0, -5)).toBe(-Math.PI);
    expect(dm.atan2(1, 0)).toBe(Math.PI / 2);
    expect(dm.atan2(-1, -0)).toBe(-Math.PI / 2);
    expect(dm.atan2(Infinity, -Infinity)).toBe((3 * Math.PI) / 4);
    expect(Object.is(dm.atan2(-1, Infinity), -0)).toBe(true);
    expect(dm.tanh(Infinity)).toBe(1);
    expect(dm.tanh(-Infinity)).toBe(-1);
    expect(dm.hypot(NaN, Infinity)).toBe(Infinity);
    expect(dm.hypot(-Infinity, NaN)).toBe(Infinity);
    expect(Number.isNaN(dm.hypot(NaN, 0))).toBe(true);
    expect(Object.is(dm.hypot(-0, -0), 0)).toBe(true);
    expect(dm.hypot(3, 4)).toBe(5);
    expect(dm.hypot(1e308, 1e308)).toBe(Math.hypot(1e308, 1e308)); // no spurious overflow
    expect(Number.isNaN(dm.asin(1.0000000000000002))).toBe(true);
    expect(Number.isNaN(dm.acos(-1.0000000000000002))).toBe(true);
    expect(dm.acos(-1)).toBe(Math.PI);
    expect(Object.is(dm.acos(1), 0)).toBe(true);
    expect(dm.asin(-1)).toBe(-Math.PI / 2);
    expect(dm.PI).toBe(Math.PI);
    expect(dm.E).toBe(Math.E);
    expect(dm.LN2).toBe(Math.LN2);
    expect(dm.TAU).toBe(2 * Math.PI);
    expect(dm.HALF_PI).toBe(Math.PI / 2);
  });

  it('huge arguments are reduced exactly (Payne-Hanek), never garbage', () => {
    // Known-hard cases for argument reduction; expected values are the correctly rounded results
    // (computed with mpmath at 5000 bits).
    expect(dm.sin(1e22)).toBe(-0.8522008497671888); // -0.85220084976718880177...
    expect(dm.cos(1e22)).toBe(0.523214785395139); // 0.52321478539513894549...
    expect(dm.sin(Number.MAX_VALUE)).toBe(0.004961954789184062); // 0.00496195478918406179...
    expect(dm.cos(Number.MAX_VALUE)).toBe(-0.9999876894265599); // -0.99998768942655993746...
    // 6381956970095103 * 2^797 is the double closest to a multiple of pi/2 (Kahan / McDonald).
    const worst = 6381956970095103 * 2 ** 797;
    expect(dm.sin(worst)).toBe(1);
    expect(dm.cos(worst)).toBe(-4.687165924254628e-19);
    expect(dm.tan(worst)).toBe(-2.133485385753704e18);
    for (const x of [2 ** 60, 2 ** 100, 1e200, 1e300, 5e307]) {
      const s = dm.sin(x);
      const c = dm.cos(x);
      expect(Math.abs(s * s + c * c - 1)).toBeLessThan(4e-16);
    }
  });
});

describe('detmath: source hygiene', () => {
  it('uses no non-deterministic Math function and no ** operator', () => {
    const source = readFileSync(new URL('./detmath.ts', import.meta.url), 'utf8');
    const code = source.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
    expect(code.length).toBeGreaterThan(10_000);
    const forbidden =
      /\bMath\s*\.\s*(sin|cos|tan|atan|atan2|exp|expm1|log|log1p|log2|log10|pow|tanh|sinh|cosh|asin|acos|asinh|acosh|atanh|hypot|cbrt)\b/;
    expect(forbidden.test(code), 'forbidden Math.* reference').toBe(false);
    expect(forbidden.test(source), 'forbidden Math.* reference (including comments)').toBe(false);
    expect(/\bMath\s*\[/.test(code), 'computed Math[...] access').toBe(false);
    expect(/\*\*/.test(code), '** operator').toBe(false);
    // Whitelist: only exact / correctly rounded Math members may appear.
    const used = new Set([...code.matchAll(/\bMath\s*\.\s*([A-Za-z0-9_]+)/g)].map((m) => m[1]));
    const allowed = ['abs', 'floor', 'trunc', 'sqrt', 'fround', 'sign'];
    for (const name of used) expect(allowed, `Math.${name}`).toContain(name);
  });
});
