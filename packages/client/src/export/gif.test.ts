import { GifReader } from 'omggif';
import { describe, expect, it } from 'vitest';
import { createGifWriter, gifDelayCs, gifRepeat } from './gif';

/** omggif, an independent decoder, reads what gifenc wrote. */
const read = (bytes: Uint8Array) => new GifReader(Buffer.from(bytes));

function decodeFrame(reader: GifReader, i: number): Uint8Array {
  const pixels = new Uint8Array(reader.width * reader.height * 4);
  reader.decodeAndBlitFrameRGBA(i, pixels);
  return pixels;
}

/** A frame of vertical stripes of the given colours, shifted by `shift` px. */
function stripes(width: number, height: number, colours: number[][], shift: number): Uint8ClampedArray {
  const rgba = new Uint8ClampedArray(width * height * 4);
  const band = Math.ceil(width / colours.length);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const c = colours[Math.floor(((x + shift) % width) / band)]!;
      rgba.set([c[0]!, c[1]!, c[2]!, 255], (y * width + x) * 4);
    }
  }
  return rgba;
}

const near = (a: ArrayLike<number>, b: ArrayLike<number>, tolerance = 8) => Math.max(Math.abs(a[0]! - b[0]!), Math.abs(a[1]! - b[1]!), Math.abs(a[2]! - b[2]!)) <= tolerance;

describe('GIF frame delays and loop count', () => {
  it('keeps the frame rate on average in whole centiseconds', () => {
    for (const [fps, values] of [
      [10, [10]],
      [15, [6, 7]],
      [30, [3, 4]],
    ] as const) {
      const delays = Array.from({ length: fps * 10 }, (_, i) => gifDelayCs(i, fps));
      expect(new Set(delays)).toEqual(new Set(values));
      expect(delays.reduce((a, b) => a + b, 0)).toBe(1000);
    }
  });

  it('maps plays to the Netscape loop count', () => {
    expect(gifRepeat(0)).toBe(0);
    expect(gifRepeat(1)).toBe(-1);
    expect(gifRepeat(2)).toBe(1);
    expect(gifRepeat(5)).toBe(4);
  });
});

describe('the GIF writer, read back by omggif', () => {
  const colours = [
    [238, 244, 250],
    [217, 207, 189],
    [31, 58, 95],
    [217, 72, 15],
  ];

  it('writes every frame at the size, with the delays and colours, looping forever', () => {
    const width = 64;
    const height = 36;
    const gif = createGifWriter({ width, height, fps: 15, plays: 0 });
    const frames = Array.from({ length: 12 }, (_, i) => stripes(width, height, colours, i * 4));
    for (const frame of frames) gif.addFrame(frame);
    expect(gif.frames).toBe(12);
    const bytes = gif.finish();
    expect(new TextDecoder().decode(bytes.subarray(0, 6))).toBe('GIF89a');
    const reader = read(bytes);
    expect([reader.width, reader.height]).toEqual([width, height]);
    expect(reader.numFrames()).toBe(12);
    expect(reader.loopCount()).toBe(0);
    expect(Array.from({ length: 12 }, (_, i) => reader.frameInfo(i).delay)).toEqual(Array.from({ length: 12 }, (_, i) => gifDelayCs(i, 15)));
    for (const i of [0, 5, 11]) {
      const decoded = decodeFrame(reader, i);
      for (const [x, y] of [
        [0, 0],
        [20, 10],
        [40, 30],
        [63, 35],
      ] as const) {
        const o = (y * width + x) * 4;
        expect(near(decoded.subarray(o, o + 3), frames[i]!.subarray(o, o + 3)), `frame ${i} at ${x},${y}`).toBe(true);
      }
    }
  });

  it('plays a number of times: no loop extension for once, N − 1 repetitions for N', () => {
    const once = createGifWriter({ width: 8, height: 8, fps: 10, plays: 1 });
    once.addFrame(stripes(8, 8, colours, 0));
    once.addFrame(stripes(8, 8, colours, 2));
    const onceReader = read(once.finish());
    expect(onceReader.numFrames()).toBe(2);
    expect(onceReader.loopCount()).toBeNull();
    const thrice = createGifWriter({ width: 8, height: 8, fps: 10, plays: 3 });
    thrice.addFrame(stripes(8, 8, colours, 0));
    expect(read(thrice.finish()).loopCount()).toBe(2);
  });

  it('refuses a frame of the wrong size', () => {
    const gif = createGifWriter({ width: 8, height: 8, fps: 10, plays: 0 });
    expect(() => gif.addFrame(new Uint8ClampedArray(8 * 7 * 4))).toThrow('GIF frame 0: 224 bytes, expected 256 (8 × 8 RGBA)');
  });
});
