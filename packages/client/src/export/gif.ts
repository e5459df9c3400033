import { applyPalette, GIFEncoder, quantize } from 'gifenc';

/**
 * An animated GIF from RGBA frames (gifenc): each frame gets its own
 * palette of up to 256 colours (PnnQuant in RGB565; the scenes are flat
 * colours, so there is nothing to dither), the frame delays keep the frame
 * rate on average, and the loop count is the Netscape extension's. It takes
 * plain RGBA buffers (getImageData's data), so it runs in a worker, on the
 * page or in Node alike.
 */

/**
 * Frame i's delay in centiseconds (GIF's unit) at `fps`: round((i + 1) ×
 * 100 / fps) − round(i × 100 / fps), so the delays add up to the duration
 * (15 fps: 7, 7, 6, … for 6.67 cs a frame).
 */
export const gifDelayCs = (i: number, fps: number): number => Math.round(((i + 1) * 100) / fps) - Math.round((i * 100) / fps);

/**
 * The Netscape loop count for a GIF that plays `plays` times: 0 plays
 * means forever (loop count 0); once means no loop extension at all (-1 to
 * gifenc); N times is N − 1 repetitions.
 */
export const gifRepeat = (plays: number): number => (plays === 0 ? 0 : plays === 1 ? -1 : plays - 1);

export interface GifWriter {
  /** Adds the next frame: width × height × 4 bytes of RGBA (alpha ignored: a GIF export is opaque). */
  addFrame(rgba: Uint8Array | Uint8ClampedArray): void;
  /** Ends the stream; the GIF's bytes. */
  finish(): Uint8Array;
  readonly frames: number;
}

export function createGifWriter(options: { width: number; height: number; fps: number; plays: number }): GifWriter {
  const { width, height, fps } = options;
  const gif = GIFEncoder({ initialCapacity: Math.max(4096, width * height) });
  let frames = 0;
  return {
    addFrame(rgba) {
      if (rgba.length !== width * height * 4) throw new Error(`GIF frame ${frames}: ${rgba.length} bytes, expected ${width * height * 4} (${width} × ${height} RGBA)`);
      const palette = quantize(rgba, 256, { format: 'rgb565' });
      const index = applyPalette(rgba, palette, 'rgb565');
      gif.writeFrame(index, width, height, { palette, delay: gifDelayCs(frames, fps) * 10, repeat: gifRepeat(options.plays) });
      frames++;
    },
    finish() {
      gif.finish();
      return gif.bytes();
    },
    get frames() {
      return frames;
    },
  };
}
