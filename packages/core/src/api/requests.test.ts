import { describe, expect, it } from 'vitest';
import { base64ToBytes, encodeGenome } from '../controller/genome.js';
import { createSeededRng } from '../rng/seeded.js';
import { CURSOR_PATTERN, FLOAT32_BASE64_PATTERN } from './requests.js';

describe('the documented forms of request fields', () => {
  it('a genome pattern every encoded genome matches, and only whole float32 values match', () => {
    const rng = createSeededRng(7);
    for (let length = 1; length <= 40; length++) {
      const genome = Float32Array.from({ length }, () => (rng.next() - 0.5) * 1e3);
      const text = encodeGenome(genome);
      expect(text, `length ${length}`).toMatch(FLOAT32_BASE64_PATTERN);
    }
    for (let bytes = 0; bytes <= 40; bytes++) {
      const text = Buffer.from(Uint8Array.from({ length: bytes }, (_, i) => (i * 37 + 11) & 0xff)).toString('base64');
      expect(FLOAT32_BASE64_PATTERN.test(text), `${bytes} bytes`).toBe(bytes % 4 === 0);
      if (bytes % 4 === 0) expect(base64ToBytes(text)).toHaveLength(bytes);
    }
    // Non-zero unused bits: base64 that no encoder writes.
    for (const text of ['AAAAAB==', 'AAAAAAAAAAB=', 'AAAA', '0']) expect(FLOAT32_BASE64_PATTERN.test(text), text).toBe(false);
  });

  it('a cursor pattern that numbers as JavaScript writes them match', () => {
    const numbers = [0, 1, 0.5, -2.25, 1e-7, 1.2345678901234567e-6, 0.0000012345678901234567, 123456789012345680000, 1e21, -1.5e300, 5e-324, Number.MAX_VALUE];
    for (const wilson of numbers) {
      for (const fitness of numbers) {
        expect(`${wilson}_999999999_${fitness}_999999999999999`).toMatch(CURSOR_PATTERN);
        // With the comparison sort's key (a Bradley–Terry score, or -1e9 without one).
        expect(`${wilson}_999999999_${fitness}_999999999999999_${fitness}`).toMatch(CURSOR_PATTERN);
      }
    }
    expect('0.5_1_2_3_-1000000000').toMatch(CURSOR_PATTERN);
    for (const cursor of ['0', '1_2_3', '0.5_1_2_3_4_5', '0.5_1_2_3_NaN', '0.5_-1_2_3', '0.5_1_2_1.5', 'NaN_1_2_3', 'Infinity_1_2_3', '0.5_01_2_3', '0.5_1_2_1000000000000000', '0.5_3000000000_1_5'])
      expect(CURSOR_PATTERN.test(cursor), cursor).toBe(false);
  });
});
