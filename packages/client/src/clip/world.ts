import type { ClipWorld, DecodedClip } from '@crowdanim/core/clip';
import type { Ground, GroundPiece, TerrainKind } from '@crowdanim/core/schema';
import { groundHeightAt } from '@crowdanim/core-src/scenario/ground-height.js';

/**
 * The world a version 2 clip carries (its ground and its pushes) as the
 * players draw it: which ground pieces a view shows, how high the camera
 * sits frame by frame, and which pushes are shown when. Pure geometry in
 * metres (y up), so it is tested without a canvas.
 */

/** How long a push's arrow stays on screen after its time (s). */
export const PUSH_SHOW_S = 0.5;
/** An arrow's length per N·s of impulse (m), and its bounds (m). */
export const ARROW_M_PER_NS = 0.02;
export const ARROW_MIN_M = 0.15;
export const ARROW_MAX_M = 1.2;
/** The camera's vertical smoothing: a centred moving average over this many seconds either side. */
export const CAMERA_SMOOTH_S = 0.5;
/** How far either side of the pelvis (m) the camera looks for the ground the character stands on. */
const NEAR_M = 0.5;

/** A clip's world, ready to draw. */
export interface SceneWorld {
  terrain: string;
  ground: Ground;
  pushes: ClipWorld['pushes'];
  /** Per frame: the height (m) drawn at the flat ground's place (80% down the canvas). */
  base: Float32Array;
}

/** The clip's ground as core's Ground (its kind is the clip's terrain name; core reads only the pieces). */
export function groundOfWorld(world: ClipWorld): Ground {
  return { kind: world.terrain as TerrainKind, pieces: world.ground };
}

/**
 * The indices [first, end) of the pieces whose x range meets [left, right].
 * Pieces are sorted by x and do not overlap (core's buildGround), so a
 * binary search finds the first.
 */
export function piecesInView(pieces: readonly GroundPiece[], left: number, right: number): [number, number] {
  let lo = 0;
  let hi = pieces.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (pieces[mid]!.x1 < left) lo = mid + 1;
    else hi = mid;
  }
  let end = lo;
  while (end < pieces.length && pieces[end]!.x0 <= right) end++;
  return [lo, end];
}

/** The height of a piece's top at x (clamped to the piece). */
export function pieceHeightAt(piece: GroundPiece, x: number): number {
  if (piece.y0 === piece.y1 || piece.x1 <= piece.x0) return piece.y0;
  const t = Math.max(0, Math.min(1, (x - piece.x0) / (piece.x1 - piece.x0)));
  return piece.y0 + (piece.y1 - piece.y0) * t;
}

/** The highest ground top within [left, right]: what a character there stands on, even across a narrow gap. */
export function highestGroundIn(ground: Ground, left: number, right: number): number {
  const [first, end] = piecesInView(ground.pieces, left, right);
  if (first >= end) return groundHeightAt(ground, (left + right) / 2);
  let high = -Infinity;
  for (let i = first; i < end; i++) {
    const piece = ground.pieces[i]!;
    high = Math.max(high, pieceHeightAt(piece, Math.max(left, piece.x0)), pieceHeightAt(piece, Math.min(right, piece.x1)));
  }
  return high;
}

/** The lowest ground top anywhere: the camera never goes below it. */
function lowestGround(ground: Ground): number {
  let low = Infinity;
  for (const piece of ground.pieces) low = Math.min(low, piece.y0, piece.y1);
  return Number.isFinite(low) ? low : 0;
}

/**
 * The camera's height frame by frame: the ground the character stands on.
 * Per frame the target is the lower of (the lowest body, less its height
 * above that ground at the start) and the highest ground within half a
 * metre of the pelvis: so a character walking over a narrow gap keeps the
 * camera on the platforms, one that fell into a pit takes it down to the
 * pit's floor, and a jump does not lift it. The targets are then averaged
 * over ±CAMERA_SMOOTH_S (a centred moving average): stairs become a smooth
 * ramp, no frame-to-frame jitter, and the same frame always gets the same
 * height (scrubbing, looping).
 */
export function cameraBase(frames: DecodedClip['frames'], pelvis: number, ground: Ground, fps: number): Float32Array {
  const count = frames.length;
  const base = new Float32Array(count);
  if (count === 0) return base;
  const floor = lowestGround(ground);
  const lowestBody = (f: number) => {
    let low = Infinity;
    for (const [, y] of frames[f]!) low = Math.min(low, y);
    return low;
  };
  const near = (f: number) => {
    const px = frames[f]![pelvis]?.[0] ?? 0;
    return highestGroundIn(ground, px - NEAR_M, px + NEAR_M);
  };
  // How high the lowest body is above the ground it stands on at the start (a foot's half height).
  const start = lowestBody(0);
  const clearance = Number.isFinite(start) ? Math.max(0, Math.min(0.3, start - near(0))) : 0;
  const target = new Float64Array(count);
  for (let f = 0; f < count; f++) {
    const low = lowestBody(f);
    const under = near(f);
    target[f] = Math.max(floor, Number.isFinite(low) ? Math.min(low - clearance, under) : under);
  }
  // A centred moving average over a window of 2k + 1 frames (clamped at the ends), by prefix sums.
  const k = Math.max(0, Math.round(CAMERA_SMOOTH_S * fps));
  const prefix = new Float64Array(count + 1);
  for (let f = 0; f < count; f++) prefix[f + 1] = prefix[f]! + target[f]!;
  for (let f = 0; f < count; f++) {
    const a = Math.max(0, f - k);
    const b = Math.min(count - 1, f + k);
    base[f] = (prefix[b + 1]! - prefix[a]!) / (b - a + 1);
  }
  return base;
}

/** The world of a clip, or undefined for a clip without one (version 1: flat ground, no pushes). */
export function sceneWorld(clip: DecodedClip, pelvis: number): SceneWorld | undefined {
  const world = clip.world;
  if (!world || world.ground.length === 0) return undefined;
  const ground = groundOfWorld(world);
  return { terrain: world.terrain, ground, pushes: world.pushes, base: cameraBase(clip.frames, pelvis, ground, clip.fps) };
}

/** A push on screen: which one, and how far through its showing it is (0 at its time, towards 1 at the end). */
export interface ShownPush {
  push: ClipWorld['pushes'][number];
  age: number;
}

/** The pushes shown at time t (s): each from its time for PUSH_SHOW_S. */
export function pushesShownAt(pushes: ClipWorld['pushes'], t: number): ShownPush[] {
  const shown: ShownPush[] = [];
  for (const push of pushes) {
    const since = t - push.time;
    // A hair of tolerance: frame times (f / fps) and push times (steps / 60) are float32 in the clip.
    if (since >= -1e-4 && since < PUSH_SHOW_S && (push.x !== 0 || push.y !== 0)) shown.push({ push, age: Math.max(0, since) / PUSH_SHOW_S });
  }
  return shown;
}

/** An arrow in world metres: from its tail to its tip, which touches the pushed body. */
export interface Arrow {
  tailX: number;
  tailY: number;
  tipX: number;
  tipY: number;
  length: number;
}

/**
 * The arrow of an impulse (N·s) at a body centred at (x, y) whose smaller
 * half-size is `reach` (m): it points along the impulse and ends at the
 * body's edge, ARROW_M_PER_NS long per N·s within [ARROW_MIN_M, ARROW_MAX_M].
 */
export function pushArrow(impulseX: number, impulseY: number, x: number, y: number, reach = 0): Arrow | undefined {
  const size = Math.hypot(impulseX, impulseY);
  if (!(size > 0)) return undefined;
  const ux = impulseX / size;
  const uy = impulseY / size;
  const length = Math.max(ARROW_MIN_M, Math.min(ARROW_MAX_M, size * ARROW_M_PER_NS));
  const tipX = x - ux * reach;
  const tipY = y - uy * reach;
  return { tipX, tipY, tailX: tipX - ux * length, tailY: tipY - uy * length, length };
}
