import { describe, expect, it } from 'vitest';
import { asin, sqrt } from '../math/detmath.js';
import { advance, DEGENERATE_MARGIN, isDegenerate } from './chaos.js';
import { createRng, restoreRng, rngStateSchema } from './index.js';
import { gaussian, gaussianVector } from './gaussian.js';
import type { Words } from './seeded.js';
import type { Rng, RngKind, RngState } from './types.js';

// Chi-square quantiles (computed from the regularised incomplete gamma function).
/** 0.999 quantile, 99 degrees of freedom (100 cells, total fixed). */
const CHI2_99_P999 = 148.23;
/**
 * 1 - 1e-6 quantile, 99 degrees of freedom: for 'builtin', which cannot be
 * seeded, so its test is random; at 0.999 it would fail one CI run in 1000.
 */
const CHI2_99_P999999 = 180.79;
/** 0.999 quantile, 19 degrees of freedom (20 cells). */
const CHI2_19_P999 = 43.82;

const N_SAMPLES = 100_000;
const N_BINS = 100;
const PAIR_GRID = 10;
const CYCLE_WINDOW = 1_000_000;
const REPRODUCIBLE: readonly RngKind[] = ['seeded', 'chaos'];
const ALL_KINDS: readonly RngKind[] = ['builtin', 'seeded', 'chaos'];

function draw(rng: Rng, n: number): number[] {
  return Array.from({ length: n }, () => rng.next());
}

function chiSquare(counts: readonly number[], expected: number): number {
  return counts.reduce((acc, c) => acc + ((c - expected) * (c - expected)) / expected, 0);
}

function binIndex(u: number, bins: number): number {
  return Math.min(bins - 1, Math.floor(u * bins));
}

function uniformChiSquare(rng: Rng, n: number, bins: number): number {
  const counts = new Array<number>(bins).fill(0);
  for (let i = 0; i < n; i++) counts[binIndex(rng.next(), bins)]! += 1;
  return chiSquare(counts, n / bins);
}

/** Non-overlapping consecutive pairs (u_2i, u_2i+1) on a grid x grid board: independent cells, so chi-square(grid^2 - 1). */
function pairChiSquare(rng: Rng, pairs: number, grid: number): number {
  const counts = new Array<number>(grid * grid).fill(0);
  for (let i = 0; i < pairs; i++) {
    const a = binIndex(rng.next(), grid);
    const b = binIndex(rng.next(), grid);
    counts[a * grid + b]! += 1;
  }
  return chiSquare(counts, pairs / (grid * grid));
}

function stateKey(state: RngState): string {
  switch (state.kind) {
    case 'builtin':
      return 'builtin';
    case 'seeded':
      return state.words.join(',');
    case 'chaos':
      // `steps` is a plain counter and would make every state distinct; leave it out.
      return `${state.x};${state.perturb.join(',')}`;
  }
}

/**
 * Brent's cycle detection over at most `maxSteps` steps: the cycle length if
 * `key(state)` repeats periodically within the window, else null.
 */
function brentCycleLength(rng: Rng, maxSteps: number, key: (s: RngState) => string): number | null {
  let power = 1;
  let lambda = 1;
  let tortoise = key(rng.getState());
  rng.next();
  let hare = key(rng.getState());
  for (let steps = 1; tortoise !== hare; steps++) {
    if (steps >= maxSteps) return null;
    if (power === lambda) {
      tortoise = hare;
      power *= 2;
      lambda = 0;
    }
    rng.next();
    hare = key(rng.getState());
    lambda += 1;
  }
  return lambda;
}

function pearson(a: readonly number[], b: readonly number[]): number {
  const n = a.length;
  const ma = a.reduce((s, v) => s + v, 0) / n;
  const mb = b.reduce((s, v) => s + v, 0) / n;
  let sab = 0;
  let saa = 0;
  let sbb = 0;
  for (let i = 0; i < n; i++) {
    sab += (a[i]! - ma) * (b[i]! - mb);
    saa += (a[i]! - ma) ** 2;
    sbb += (b[i]! - mb) ** 2;
  }
  return sab / sqrt(saa * sbb);
}

describe('reproducibility', () => {
  for (const kind of REPRODUCIBLE) {
    it(`${kind}: same seed, same sequence; other seeds, unrelated sequences`, () => {
      const a = draw(createRng(kind, 1), 2000);
      expect(draw(createRng(kind, 1), 2000)).toEqual(a);
      const b = draw(createRng(kind, 2), 2000);
      expect(b).not.toEqual(a);
      expect(Math.abs(pearson(a, b))).toBeLessThan(0.1);
      // Seeds differing only above bit 32, and negative seeds, are distinct streams too.
      const big = draw(createRng(kind, 2 ** 40 + 1), 10);
      expect(big).not.toEqual(a.slice(0, 10));
      expect(draw(createRng(kind, -1), 10)).not.toEqual(big);
    });

    it(`${kind}: getState / restoreRng (through JSON) continues identically`, () => {
      const rng = createRng(kind, 12345);
      draw(rng, 777);
      const snapshot = JSON.parse(JSON.stringify(rng.getState())) as RngState;
      const expected = draw(rng, 1000);
      const restored = restoreRng(snapshot);
      expect(restored.kind).toBe(kind);
      expect(draw(restored, 1000)).toEqual(expected);
      expect(restored.getState()).toEqual(rng.getState());
    });
  }

  it('seeded and chaos streams of the same seed differ', () => {
    expect(draw(createRng('chaos', 7), 10)).not.toEqual(draw(createRng('seeded', 7), 10));
  });

  it('builtin is not reproducible: its state is just its kind', () => {
    const rng = createRng('builtin', 1);
    expect(rng.getState()).toEqual({ kind: 'builtin' });
    const restored = restoreRng(rng.getState());
    expect(restored.kind).toBe('builtin');
    const u = restored.next();
    expect(u).toBeGreaterThanOrEqual(0);
    expect(u).toBeLessThan(1);
  });

  it('rejects bad seeds and malformed states', () => {
    expect(() => createRng('seeded', 1.5)).toThrow(/safe integer/);
    expect(() => createRng('chaos', Number.NaN)).toThrow(/safe integer/);
    expect(() => restoreRng({ kind: 'seeded', words: [1, 2, 3, -4] })).toThrow(/words/);
    expect(() => restoreRng({ kind: 'chaos', x: 1.5, perturb: [1, 2, 3, 4], steps: 0 })).toThrow(/x/);
    expect(() => restoreRng({ kind: 'nope' } as unknown as RngState)).toThrow(/invalid rng state/);
    expect(rngStateSchema.safeParse({ kind: 'chaos', x: 0.3, perturb: [1, 2, 3, 4], steps: 5 }).success).toBe(true);
  });
});

describe('uniformity (chi-square, 100 bins, 1e5 samples)', () => {
  for (const kind of ALL_KINDS) {
    it(`${kind}: values in [0, 1) and chi-square below the threshold`, () => {
      const rng = createRng(kind, 2024);
      const values = draw(rng, 1000);
      expect(values.every((u) => u >= 0 && u < 1)).toBe(true);
      const chi2 = uniformChiSquare(rng, N_SAMPLES, N_BINS);
      expect(chi2).toBeLessThan(kind === 'builtin' ? CHI2_99_P999999 : CHI2_99_P999);
    });
  }

  for (const kind of REPRODUCIBLE) {
    for (const seed of [1, 99]) {
      it(`${kind} seed ${seed}: consecutive pairs uniform on a 10x10 grid`, () => {
        expect(pairChiSquare(createRng(kind, seed), N_SAMPLES, PAIR_GRID)).toBeLessThan(CHI2_99_P999);
      });
    }
  }

  it('the pair test does catch the raw logistic map (no decimation)', () => {
    // Control: successive raw iterates x' = 4x(1-x), mapped to uniform, sit on the tent graph.
    let x = 0.123456789;
    const raw: Rng = {
      kind: 'chaos',
      next: () => {
        x = 4 * x * (1 - x);
        return (2 / Math.PI) * asin(sqrt(x));
      },
      getState: () => ({ kind: 'builtin' }),
    };
    expect(pairChiSquare(raw, 10_000, PAIR_GRID)).toBeGreaterThan(1000);
  });
});

describe('no short cycles', () => {
  for (const kind of REPRODUCIBLE) {
    it(`${kind}: Brent finds no cycle of the state within ${CYCLE_WINDOW} steps`, () => {
      expect(brentCycleLength(createRng(kind, 3), CYCLE_WINDOW, stateKey)).toBeNull();
    });

    it(`${kind}: at most a handful of repeated values among the first 1e5 outputs`, () => {
      const values = draw(createRng(kind, 4), N_SAMPLES);
      const repeats = values.length - new Set(values).size;
      // Birthday bound for 32-bit outputs: ~1e10 / 2^33 = 1.2 expected repeats.
      expect(repeats).toBeLessThanOrEqual(8);
      const consecutiveEqual = values.filter((v, i) => i > 0 && v === values[i - 1]).length;
      expect(consecutiveEqual).toBe(0);
    });
  }

  it('chaos: the orbit x alone revisits no checkpoint within the window', () => {
    const xOnly = (s: RngState): string => (s.kind === 'chaos' ? String(s.x) : '');
    expect(brentCycleLength(createRng('chaos', 5), CYCLE_WINDOW, xOnly)).toBeNull();
  });
});

describe('chaos: protection against degenerate orbits', () => {
  const PERIOD_2_POINT = (5 + sqrt(5)) / 8;
  const PATHOLOGICAL_X = [0, 0.5, 0.75, 1, PERIOD_2_POINT, 1e-300, 1 - 2 ** -53, DEGENERATE_MARGIN];
  const PERTURB_WORDS: readonly Words[] = [
    [0, 0, 0, 0],
    [1, 2, 3, 4],
  ];

  it('isDegenerate flags 0, 1, 0.75, NaN and the margins', () => {
    for (const x of [0, 1, 0.75, Number.NaN, 1e-300, 1 - 2 ** -50]) expect(isDegenerate(x)).toBe(true);
    for (const x of [0.5, 0.25, 0.7499999, 1e-6]) expect(isDegenerate(x)).toBe(false);
  });

  for (const x of PATHOLOGICAL_X) {
    for (const perturb of PERTURB_WORDS) {
      it(`never gets stuck from x = ${x}, perturb = [${perturb.join(',')}]`, () => {
        const rng = restoreRng({ kind: 'chaos', x, perturb: [...perturb], steps: 0 });
        const n = 20_000;
        const values = draw(rng, n);
        expect(values.every((u) => u >= 0 && u < 1)).toBe(true);
        expect(new Set(values).size).toBeGreaterThan(n - 5);
        expect(values.filter((v, i) => i > 0 && v === values[i - 1]).length).toBe(0);
        const counts = new Array<number>(20).fill(0);
        for (const u of values) counts[binIndex(u, 20)]! += 1;
        expect(chiSquare(counts, n / 20)).toBeLessThan(CHI2_19_P999);
        const state = rng.getState();
        expect(state.kind === 'chaos' && !isDegenerate(state.x)).toBe(true);
      });
    }
  }

  it('advance leaves the degenerate set immediately', () => {
    for (const x of PATHOLOGICAL_X) {
      const perturb: Words = [9, 8, 7, 6];
      expect(isDegenerate(advance(x, perturb))).toBe(false);
    }
  });
});

describe('gaussian', () => {
  for (const kind of ALL_KINDS) {
    it(`${kind}: mean ~0, variance ~1, tails ~5% beyond 1.96 on 1e5 samples`, () => {
      const rng = createRng(kind, 77);
      const z = gaussianVector(rng, N_SAMPLES);
      const mean = z.reduce((s, v) => s + v, 0) / z.length;
      const variance = z.reduce((s, v) => s + (v - mean) ** 2, 0) / (z.length - 1);
      const tail = z.filter((v) => Math.abs(v) > 1.96).length / z.length;
      // Standard errors: mean 0.0032, variance 0.0045, tail 0.0007; tolerances are ~6 of them.
      expect(Math.abs(mean)).toBeLessThan(0.02);
      expect(Math.abs(variance - 1)).toBeLessThan(0.03);
      expect(Math.abs(tail - 0.05)).toBeLessThan(0.005);
    });
  }

  it('is determined by the rng state alone', () => {
    const a = createRng('seeded', 8);
    const first = Array.from({ length: 100 }, () => gaussian(a));
    const b = createRng('seeded', 8);
    expect(Array.from({ length: 100 }, () => gaussian(b))).toEqual(first);
    const snapshot = a.getState();
    const next = gaussian(a);
    expect(gaussian(restoreRng(snapshot))).toBe(next);
  });

  it('gaussianVector applies mean and sigma', () => {
    const v = gaussianVector(createRng('seeded', 9), 50_000, 3, 2);
    const mean = v.reduce((s, x) => s + x, 0) / v.length;
    expect(Math.abs(mean - 3)).toBeLessThan(0.06);
    expect(() => gaussianVector(createRng('seeded', 9), -1)).toThrow(/non-negative/);
  });
});
