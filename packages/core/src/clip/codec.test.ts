import { describe, expect, it } from 'vitest';
import { ClipFormatError, decodeClip, encodeClip } from './codec.js';

const names = ['torso', 'thigh_left'];
const flat = Float32Array.from([0, 1.2, 0, 0.1, 0.7, -0.1, 0.5, 1.1, 0.25, 0.6, 0.65, -0.5]);

describe('clip codec', () => {
  it('round-trips to the DecodedClip shape', () => {
    const clip = decodeClip(encodeClip('walker-v1', names, 30, flat, 2));
    expect(clip).toEqual({
      version: 1,
      skeleton: 'walker-v1',
      fps: 30,
      bodyNames: names,
      frames: [
        [[0, flat[1], 0], [flat[3], flat[4], flat[5]]],
        [[0.5, flat[7], 0.25], [flat[9], flat[10], flat[11]]],
      ],
    });
  });

  it('is compact: 12 bytes per body and frame plus a small header', () => {
    const bytes = encodeClip('walker-v1', names, 30, flat, 2);
    expect(bytes.length).toBe(14 + 'walker-v1'.length + (1 + 5) + (1 + 10) + 2 * 2 * 12);
  });

  it('rejects every truncation with a clear error', () => {
    const bytes = encodeClip('walker-v1', names, 30, flat, 2);
    for (let length = 0; length < bytes.length; length++) {
      expect(() => decodeClip(bytes.subarray(0, length))).toThrow(ClipFormatError);
    }
    expect(() => decodeClip(bytes.subarray(0, 30))).toThrow(/clip truncated/);
  });

  it('rejects corrupt magic, version, trailing bytes and non-finite values', () => {
    const bytes = encodeClip('walker-v1', names, 30, flat, 2);
    const badMagic = bytes.slice();
    badMagic[0] = 0x58;
    expect(() => decodeClip(badMagic)).toThrow(/not a clip/);
    const badVersion = bytes.slice();
    badVersion[4] = 9;
    expect(() => decodeClip(badVersion)).toThrow(/unsupported clip version 9/);
    const longer = new Uint8Array(bytes.length + 3);
    longer.set(bytes);
    expect(() => decodeClip(longer)).toThrow(/3 unexpected bytes/);
    const nan = encodeClip('walker-v1', names, 30, Float32Array.from(flat, (v, i) => (i === 4 ? NaN : v)), 2);
    expect(() => decodeClip(nan)).toThrow(/non-finite/);
  });
});
