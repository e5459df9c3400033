import { cos, sqrt } from '../math/detmath.js';
import type { SkeletonSpec } from '../skeleton/spec.js';

/**
 * Motion features of a clip for the naturalness critic: what a person sees
 * in a few seconds of motion, reduced to numbers. Skeleton-agnostic (they
 * use the pelvis, the joints, the feet and left/right name pairs that every
 * SkeletonSpec declares). Computed from the clip's frames only, with exact
 * arithmetic and core's deterministic functions, so the same clip gives the
 * same bits everywhere.
 *
 * Joint angle in a frame = child angle - parent angle (clip angles are
 * relative to spawn, so this is the joint's own angle). Velocities are
 * finite differences at the clip's frame rate.
 *
 *   0  survival        clip duration / episode length (1 = never fell)
 *   1  upright         mean cos(pelvis angle)
 *   2  pelvisTilt      standard deviation of the pelvis angle (rad)
 *   3  pelvisHeight    mean pelvis height / spawn pelvis height
 *   4  heightWobble    standard deviation of pelvis height / spawn height
 *   5  speed           forward pelvis speed over the clip (m/s)
 *   6  pelvisSpin      mean |pelvis angular velocity| (rad/s)
 *   7  flailing        mean |angular velocity| of the other bodies (rad/s)
 *   8  jerk            mean |joint angular acceleration| / 100 (rad/s² / 100)
 *   9  jitter          fraction of frames where a joint's angular velocity flips sign
 *  10  jointRange      mean range (max - min) of the joint angles (rad)
 *  11  airborne        fraction of frames with every foot 5 cm above its spawn height
 *  12  alternation     mean correlation of the _left/_right joint pairs' angles (-1 alternating, +1 in step, 0 without pairs)
 *  13  bounce          standard deviation of the pelvis vertical speed (m/s)
 *  14  fallen          fraction of frames with the pelvis below pelvisMinHeight
 */
export const FEATURE_VERSION = 1;
export const FEATURE_NAMES = [
  'survival',
  'upright',
  'pelvisTilt',
  'pelvisHeight',
  'heightWobble',
  'speed',
  'pelvisSpin',
  'flailing',
  'jerk',
  'jitter',
  'jointRange',
  'airborne',
  'alternation',
  'bounce',
  'fallen',
] as const;
export const FEATURE_COUNT = FEATURE_NAMES.length;

const AIRBORNE_CLEARANCE = 0.05;

export interface FrameSource {
  /** Frame by frame, body by body: x, y, angle. */
  flat: ArrayLike<number>;
  frameCount: number;
  fps: number;
}

/** A decoded clip's frames as a FrameSource. */
export function framesOf(clip: { fps: number; frames: readonly (readonly (readonly number[])[])[] }): FrameSource {
  const flat: number[] = [];
  for (const frame of clip.frames) for (const pose of frame) flat.push(pose[0]!, pose[1]!, pose[2]!);
  return { flat, frameCount: clip.frames.length, fps: clip.fps };
}

const meanStd = (values: ArrayLike<number>): [number, number] => {
  const n = values.length;
  if (n === 0) return [0, 0];
  let sum = 0;
  for (let i = 0; i < n; i++) sum += values[i]!;
  const mean = sum / n;
  let squares = 0;
  for (let i = 0; i < n; i++) squares += (values[i]! - mean) * (values[i]! - mean);
  return [mean, sqrt(squares / n)];
};

function correlation(a: Float64Array, b: Float64Array): number {
  const [ma, sa] = meanStd(a);
  const [mb, sb] = meanStd(b);
  if (sa === 0 || sb === 0) return 0;
  let sum = 0;
  for (let i = 0; i < a.length; i++) sum += (a[i]! - ma) * (b[i]! - mb);
  return sum / a.length / (sa * sb);
}

export function motionFeatures(source: FrameSource, spec: SkeletonSpec, episodeSeconds: number): Float32Array {
  const { flat, frameCount: n, fps } = source;
  const bodies = spec.bodies.length;
  const at = (f: number, b: number, k: number) => flat[(f * bodies + b) * 3 + k]!;
  const out = new Float32Array(FEATURE_COUNT);
  if (n < 3) {
    out[0] = n / fps / episodeSeconds;
    return out;
  }
  const dt = 1 / fps;
  const pelvis = spec.bodies.findIndex((b) => b.name === spec.pelvis);
  const spawnHeight = spec.bodies[pelvis]!.position.y;
  const index = new Map(spec.bodies.map((b, i) => [b.name, i]));
  const feet = spec.feet.map((name) => index.get(name)!);
  const footSpawn = feet.map((b) => spec.bodies[b]!.position.y);

  const tilt = new Float64Array(n);
  const height = new Float64Array(n);
  const verticalSpeed = new Float64Array(n - 1);
  let upright = 0;
  let airborne = 0;
  let fallen = 0;
  for (let f = 0; f < n; f++) {
    tilt[f] = at(f, pelvis, 2);
    height[f] = at(f, pelvis, 1) / spawnHeight;
    upright += cos(tilt[f]!);
    if (at(f, pelvis, 1) < spec.pelvisMinHeight) fallen++;
    if (feet.length > 0 && feet.every((b, i) => at(f, b, 1) > footSpawn[i]! + AIRBORNE_CLEARANCE)) airborne++;
    if (f > 0) verticalSpeed[f - 1] = (at(f, pelvis, 1) - at(f - 1, pelvis, 1)) / dt;
  }

  let pelvisSpin = 0;
  let flailing = 0;
  for (let f = 1; f < n; f++) {
    for (let b = 0; b < bodies; b++) {
      const w = Math.abs(at(f, b, 2) - at(f - 1, b, 2)) / dt;
      if (b === pelvis) pelvisSpin += w;
      else flailing += w;
    }
  }

  const joints = spec.joints.map((j) => [index.get(j.parent)!, index.get(j.child)!] as const);
  const jointAngles = joints.map(([p, c]) => Float64Array.from({ length: n }, (_, f) => at(f, c, 2) - at(f, p, 2)));
  let jerk = 0;
  let flips = 0;
  let range = 0;
  for (const angles of jointAngles) {
    let min = Infinity;
    let max = -Infinity;
    for (let f = 0; f < n; f++) {
      min = Math.min(min, angles[f]!);
      max = Math.max(max, angles[f]!);
      if (f >= 2) {
        const v1 = angles[f]! - angles[f - 1]!;
        const v0 = angles[f - 1]! - angles[f - 2]!;
        jerk += Math.abs(v1 - v0) / (dt * dt);
        if (v1 * v0 < 0) flips++;
      }
    }
    range += max - min;
  }
  const jointSteps = Math.max(1, joints.length * (n - 2));

  let pairs = 0;
  let alternation = 0;
  spec.joints.forEach((joint, i) => {
    if (!joint.name.endsWith('_left')) return;
    const j = spec.joints.findIndex((o) => o.name === `${joint.name.slice(0, -'_left'.length)}_right`);
    if (j < 0) return;
    alternation += correlation(jointAngles[i]!, jointAngles[j]!);
    pairs++;
  });

  const [, tiltStd] = meanStd(tilt);
  const [heightMean, heightStd] = meanStd(height);
  const [, bounce] = meanStd(verticalSpeed);
  const duration = (n - 1) * dt;
  out[0] = Math.min(1, n / fps / episodeSeconds);
  out[1] = upright / n;
  out[2] = tiltStd;
  out[3] = heightMean;
  out[4] = heightStd;
  out[5] = (at(n - 1, pelvis, 0) - at(0, pelvis, 0)) / duration;
  out[6] = pelvisSpin / (n - 1);
  out[7] = bodies > 1 ? flailing / ((n - 1) * (bodies - 1)) : 0;
  out[8] = jerk / jointSteps / 100;
  out[9] = flips / jointSteps;
  out[10] = joints.length > 0 ? range / joints.length : 0;
  out[11] = airborne / n;
  out[12] = pairs > 0 ? alternation / pairs : 0;
  out[13] = bounce;
  out[14] = fallen / n;
  return out;
}
