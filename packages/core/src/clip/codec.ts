/**
 * The recorded motion of one episode, in a compact binary form with a
 * versioned header. The gallery replays clips; it never re-simulates.
 *
 * Layout (all little-endian):
 *   offset 0   4 bytes  magic "CACL"
 *          4   u8       format version (1 or 2)
 *          5   u8       frames per second
 *          6   u16      body count B
 *          8   u32      frame count F
 *         12   u16      skeleton id length L, then L bytes of UTF-8
 *              for each body: u8 name length N, then N bytes of UTF-8
 *              version 2 only, the world (ClipWorld):
 *                u8 terrain kind length K, then K bytes of UTF-8
 *                u16 ground piece count G, then G * 5 float32: x0, y0, x1, y1, bottom
 *                u16 push count P, then for each: float32 time, u16 body index, float32 x, float32 y
 *              F * B * 3 float32: frame by frame, body by body, x, y, angle
 *
 * x and y are metres (y up from the flat ground's top), angle is radians
 * counter-clockwise relative to the body's spawn orientation.
 *
 * Version 2 adds the world the motion happened in: the ground's pieces
 * (scenario/terrain.ts) and the pushes (impulses in N·s at their time). A
 * clip on flat ground without pushes, the world of every version 1 clip, is
 * still written as version 1, so those clips stay byte for byte the same;
 * both versions decode.
 */
import type { GroundPiece } from '../scenario/terrain.js';

export const CLIP_MAGIC = 'CACL';
export const CLIP_VERSION = 2;
export const CLIP_VERSIONS = [1, 2] as const;

/** The world of a version 2 clip: the ground and the pushes, to draw them. */
export interface ClipWorld {
  terrain: string;
  ground: GroundPiece[];
  pushes: { time: number; body: number; x: number; y: number }[];
}
/** Clips are recorded at 30 frames per second (every second 60 Hz physics step). */
export const CLIP_FPS = 30;

export interface DecodedClip {
  version: number;
  skeleton: string;
  fps: number;
  bodyNames: string[];
  /** frames[f][b] = [x, y, angle]. */
  frames: [number, number, number][][];
  /** Version 2: the ground and the pushes; undefined for flat ground without pushes. */
  world?: ClipWorld;
}

export class ClipFormatError extends Error {
  override readonly name = 'ClipFormatError';
}

const encoder = new TextEncoder();
const decoder = new TextDecoder('utf-8', { fatal: true });

/**
 * Encodes frames given as one flat array: frame by frame, body by body, x,
 * y, angle; as version 2 with the world when one is given, else version 1.
 */
export function encodeClip(
  skeleton: string,
  bodyNames: readonly string[],
  fps: number,
  flatFrames: ArrayLike<number>,
  frameCount: number,
  world?: ClipWorld,
): Uint8Array {
  const bodies = bodyNames.length;
  if (flatFrames.length < frameCount * bodies * 3) throw new Error('encodeClip: fewer values than frames * bodies * 3');
  const id = encoder.encode(skeleton);
  const names = bodyNames.map((n) => encoder.encode(n));
  if (id.length > 0xffff) throw new Error('encodeClip: skeleton id too long');
  if (bodies > 0xffff || names.some((n) => n.length > 0xff)) throw new Error('encodeClip: too many bodies or a body name too long');
  if (!Number.isInteger(fps) || fps < 1 || fps > 255) throw new Error('encodeClip: fps must be an integer in 1..255');
  const terrain = world ? encoder.encode(world.terrain) : undefined;
  if (world && (terrain!.length > 0xff || world.ground.length > 0xffff || world.pushes.length > 0xffff)) throw new Error('encodeClip: world too large');
  if (world && world.pushes.some((p) => !Number.isInteger(p.body) || p.body < 0 || p.body >= bodies)) throw new Error('encodeClip: a push names a body index outside the skeleton');
  const worldLength = world ? 1 + terrain!.length + 2 + world.ground.length * 20 + 2 + world.pushes.length * 14 : 0;
  const headerLength = 14 + id.length + names.reduce((n, b) => n + 1 + b.length, 0) + worldLength;
  const bytes = new Uint8Array(headerLength + frameCount * bodies * 12);
  const view = new DataView(bytes.buffer);
  bytes.set(encoder.encode(CLIP_MAGIC), 0);
  view.setUint8(4, world ? 2 : 1);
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
  if (world) {
    view.setUint8(o, terrain!.length);
    bytes.set(terrain!, o + 1);
    o += 1 + terrain!.length;
    view.setUint16(o, world.ground.length, true);
    o += 2;
    for (const piece of world.ground) {
      for (const value of [piece.x0, piece.y0, piece.x1, piece.y1, piece.bottom]) {
        view.setFloat32(o, value, true);
        o += 4;
      }
    }
    view.setUint16(o, world.pushes.length, true);
    o += 2;
    for (const push of world.pushes) {
      view.setFloat32(o, push.time, true);
      view.setUint16(o + 4, push.body, true);
      view.setFloat32(o + 6, push.x, true);
      view.setFloat32(o + 10, push.y, true);
      o += 14;
    }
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
  if (version !== 1 && version !== 2) throw new ClipFormatError(`unsupported clip version ${version} (this build reads ${CLIP_VERSIONS.join(' and ')})`);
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
  let world: ClipWorld | undefined;
  if (version === 2) {
    need(o + 1, 'the terrain kind');
    const kindLength = view.getUint8(o);
    need(o + 1 + kindLength + 2, 'the terrain kind');
    const terrain = text(o + 1, kindLength, 'the terrain kind');
    o += 1 + kindLength;
    const pieces = view.getUint16(o, true);
    o += 2;
    need(o + pieces * 20 + 2, `${pieces} ground pieces`);
    const ground: ClipWorld['ground'] = [];
    for (let g = 0; g < pieces; g++, o += 20) {
      const piece = { x0: view.getFloat32(o, true), y0: view.getFloat32(o + 4, true), x1: view.getFloat32(o + 8, true), y1: view.getFloat32(o + 12, true), bottom: view.getFloat32(o + 16, true) };
      if (![piece.x0, piece.y0, piece.x1, piece.y1, piece.bottom].every(Number.isFinite)) throw new ClipFormatError(`corrupt clip: ground piece ${g} holds a non-finite value`);
      ground.push(piece);
    }
    const pushCount = view.getUint16(o, true);
    o += 2;
    need(o + pushCount * 14, `${pushCount} pushes`);
    const pushes: ClipWorld['pushes'] = [];
    for (let p = 0; p < pushCount; p++, o += 14) {
      const push = { time: view.getFloat32(o, true), body: view.getUint16(o + 4, true), x: view.getFloat32(o + 6, true), y: view.getFloat32(o + 10, true) };
      if (![push.time, push.x, push.y].every(Number.isFinite)) throw new ClipFormatError(`corrupt clip: push ${p} holds a non-finite value`);
      if (push.body >= bodies) throw new ClipFormatError(`corrupt clip: push ${p} names body ${push.body} of ${bodies}`);
      pushes.push(push);
    }
    world = { terrain, ground, pushes };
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
  return world ? { version, skeleton, fps, bodyNames, frames, world } : { version, skeleton, fps, bodyNames, frames };
}
