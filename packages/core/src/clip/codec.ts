/**
 * The recorded motion of one episode, in a compact binary form with a
 * versioned header. The gallery replays clips; it never re-simulates.
 *
 * Layout (all little-endian):
 *   offset 0   4 bytes  magic "CACL"
 *          4   u8       format version (1)
 *          5   u8       frames per second
 *          6   u16      body count B
 *          8   u32      frame count F
 *         12   u16      skeleton id length L, then L bytes of UTF-8
 *              for each body: u8 name length N, then N bytes of UTF-8
 *              F * B * 3 float32: frame by frame, body by body, x, y, angle
 *
 * x and y are metres (y up from the ground's top), angle is radians
 * counter-clockwise relative to the body's spawn orientation.
 */
export const CLIP_MAGIC = 'CACL';
export const CLIP_VERSION = 1;
/** Clips are recorded at 30 frames per second (every second 60 Hz physics step). */
export const CLIP_FPS = 30;

export interface DecodedClip {
  version: number;
  skeleton: string;
  fps: number;
  bodyNames: string[];
  /** frames[f][b] = [x, y, angle]. */
  frames: [number, number, number][][];
}

export class ClipFormatError extends Error {
  override readonly name = 'ClipFormatError';
}

const encoder = new TextEncoder();
const decoder = new TextDecoder('utf-8', { fatal: true });

/** Encodes frames given as one flat array: frame by frame, body by body, x, y, angle. */
export function encodeClip(skeleton: string, bodyNames: readonly string[], fps: number, flatFrames: ArrayLike<number>, frameCount: number): Uint8Array {
  const bodies = bodyNames.length;
  if (flatFrames.length < frameCount * bodies * 3) throw new Error('encodeClip: fewer values than frames * bodies * 3');
  const id = encoder.encode(skeleton);
  const names = bodyNames.map((n) => encoder.encode(n));
  if (id.length > 0xffff) throw new Error('encodeClip: skeleton id too long');
  if (bodies > 0xffff || names.some((n) => n.length > 0xff)) throw new Error('encodeClip: too many bodies or a body name too long');
  if (!Number.isInteger(fps) || fps < 1 || fps > 255) throw new Error('encodeClip: fps must be an integer in 1..255');
  const headerLength = 14 + id.length + names.reduce((n, b) => n + 1 + b.length, 0);
  const bytes = new Uint8Array(headerLength + frameCount * bodies * 12);
  const view = new DataView(bytes.buffer);
  bytes.set(encoder.encode(CLIP_MAGIC), 0);
  view.setUint8(4, CLIP_VERSION);
  view.setUint8(5, fps);
  view.setUint16(6, bodies, true);
  view.setUint32(8, frameCount, true);
  view.setUint16(12, id.length, true);
  bytes.set(id, 14);
  let o = 14 + id.length;
  for (const name of names) {
    view.setUint8(o, name.length);
    bytes.set(name, o + 1);
    o += 1 + name.length;
  }
  const values = frameCount * bodies * 3;
  for (let i = 0; i < values; i++, o += 4) view.setFloat32(o, flatFrames[i]!, true);
  return bytes;
}

/** Decodes a clip; a truncated or corrupt buffer throws a ClipFormatError saying what is wrong. */
export function decodeClip(bytes: Uint8Array): DecodedClip {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const need = (end: number, what: string) => {
    if (end > bytes.length) throw new ClipFormatError(`clip truncated: ${what} needs ${end} bytes, buffer has ${bytes.length}`);
  };
  need(14, 'the header');
  const magic = String.fromCharCode(bytes[0]!, bytes[1]!, bytes[2]!, bytes[3]!);
  if (magic !== CLIP_MAGIC) throw new ClipFormatError(`not a clip: magic is "${magic}", expected "${CLIP_MAGIC}"`);
  const version = view.getUint8(4);
  if (version !== CLIP_VERSION) throw new ClipFormatError(`unsupported clip version ${version} (this build reads ${CLIP_VERSION})`);
  const fps = view.getUint8(5);
  if (fps === 0) throw new ClipFormatError('corrupt clip: fps is 0');
  const bodies = view.getUint16(6, true);
  const frameCount = view.getUint32(8, true);
  const idLength = view.getUint16(12, true);
  let o = 14;
  need(o + idLength, 'the skeleton id');
  const text = (start: number, length: number, what: string) => {
    try {
      return decoder.decode(bytes.subarray(start, start + length));
    } catch {
      throw new ClipFormatError(`corrupt clip: ${what} is not UTF-8`);
    }
  };
  const skeleton = text(o, idLength, 'the skeleton id');
  o += idLength;
  const bodyNames: string[] = [];
  for (let b = 0; b < bodies; b++) {
    need(o + 1, `body name ${b}`);
    const length = view.getUint8(o);
    need(o + 1 + length, `body name ${b}`);
    bodyNames.push(text(o + 1, length, `body name ${b}`));
    o += 1 + length;
  }
  const expected = o + frameCount * bodies * 12;
  need(expected, `${frameCount} frames of ${bodies} bodies`);
  if (expected !== bytes.length) {
    throw new ClipFormatError(`corrupt clip: ${bytes.length - expected} unexpected bytes after the last frame`);
  }
  const frames: [number, number, number][][] = [];
  for (let f = 0; f < frameCount; f++) {
    const frame: [number, number, number][] = [];
    for (let b = 0; b < bodies; b++, o += 12) {
      const pose: [number, number, number] = [view.getFloat32(o, true), view.getFloat32(o + 4, true), view.getFloat32(o + 8, true)];
      if (!pose.every(Number.isFinite)) throw new ClipFormatError(`corrupt clip: frame ${f} body ${b} holds a non-finite value`);
      frame.push(pose);
    }
    frames.push(frame);
  }
  return { version, skeleton, fps, bodyNames, frames };
}
