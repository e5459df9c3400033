import { describe, expect, it } from 'vitest';
import { createSeededRng } from '../rng/seeded.js';
import { tanh } from './detmath.js';
import { tanhFloat32 } from './tanh32.js';

const f32 = new Float32Array(1);
const bits = new Uint32Array(f32.buffer);
const fromBits = (b: number) => {
  bits[0] = b;
  return f32[0]!;
};

describe('tanhFloat32', () => {
  it('equals Math.fround(detmath tanh) for every kind of input', () => {
    const special = [0, -0, NaN, Infinity, -Infinity, 2 ** -10, -(2 ** -10), 20, -20, 1e-30, 5e-324, 0.5, 1, 22, 100];
    for (const x of special) expect(Object.is(tanhFloat32(x), Math.fround(tanh(x))), String(x)).toBe(true);
    // 2 million float32 activations: bit patterns spread over [2^-12, 24] and both signs.
    const rng = createSeededRng(32);
    const low = 0x39800000; // 2^-12
    const high = 0x41c00000; // 24
    let checked = 0;
    for (let i = 0; i < 1_000_000; i++) {
      const x = fromBits(low + Math.floor(rng.next() * (high - low)));
      for (const v of [x, -x]) {
        const fast = tanhFloat32(v);
        const exact = Math.fround(tanh(v));
        if (fast !== exact) expect([v, fast]).toEqual([v, exact]);
        checked++;
      }
    }
    expect(checked).toBe(2_000_000);
  });

  it('also takes double inputs (not only float32 ones) exactly', () => {
    const rng = createSeededRng(64);
    for (let i = 0; i < 200_000; i++) {
      const x = (rng.next() - 0.5) * 50;
      const fast = tanhFloat32(x);
      const exact = Math.fround(tanh(x));
      if (fast !== exact) expect([x, fast]).toEqual([x, exact]);
    }
  });
});
