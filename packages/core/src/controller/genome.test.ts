import { expect, it } from 'vitest';
import { base64ToBytes, bytesToBase64 } from './genome.js';
it('base64 matches Node\'s encoder for every length up to 200 and round-trips', () => {
  for (let n = 0; n < 200; n++) {
    const bytes = Uint8Array.from({ length: n }, (_, i) => (i * 97 + n * 31) & 255);
    expect(bytesToBase64(bytes)).toBe(Buffer.from(bytes).toString('base64'));
    expect(Array.from(base64ToBytes(bytesToBase64(bytes)))).toEqual(Array.from(bytes));
  }
});
