import type { SkeletonSpec } from '../skeleton/spec.js';
import type { CharacterWorld } from '../physics/world.js';

/**
 * Observation vectors, documented entry by entry as in Gymnasium's
 * bipedal_walker. Every entry is normalised to [0, 1] by a fixed range and
 * clamped to it (a value outside the range saturates at 0 or 1).
 *
 * Preset `paper` (the default; the paper's inputs, 4 * bodies + 1 entries,
 * 21 for walker-v1). For each body b in spec order, at index 4b:
 *   4b + 0  centre-of-mass height y          range [0, 3] m
 *   4b + 1  linear velocity x                range [-10, 10] m/s
 *   4b + 2  linear velocity y                range [-10, 10] m/s
 *   4b + 3  angular velocity                 range [-20, 20] rad/s
 * then
 *   4B      elapsed time                     range [0, episode length] s
 *
 * Preset `extended` appends, after those 4B + 1 entries:
 *   for each body b:   angle from its spawn orientation, wrapped to [-π, π]   range [-π, π] rad
 *   for each joint j:  joint angle                                            range [lowerAngle, upperAngle] of the joint
 *   for each foot f:   1 when the foot touches the ground, else 0
 * so 5B + J + F + 1 entries (32 for walker-v1).
 */
export const OBSERVATION_PRESETS = ['paper', 'extended'] as const;
export type ObservationPreset = (typeof OBSERVATION_PRESETS)[number];

export const OBSERVATION_RANGES = {
  height: { min: 0, max: 3 },
  velocity: { min: -10, max: 10 },
  angularVelocity: { min: -20, max: 20 },
  angle: { min: -Math.PI, max: Math.PI },
} as const;

const TWO_PI = 2 * Math.PI;

export function observationSize(spec: SkeletonSpec, preset: ObservationPreset): number {
  const bodies = spec.bodies.length;
  const paper = 4 * bodies + 1;
  return preset === 'paper' ? paper : paper + bodies + spec.joints.length + spec.feet.length;
}

/** One entry's names, for charts and debugging. */
export function observationLabels(spec: SkeletonSpec, preset: ObservationPreset): string[] {
  const labels = spec.bodies.flatMap((b) => [`${b.name}.height`, `${b.name}.vx`, `${b.name}.vy`, `${b.name}.angularVelocity`]);
  labels.push('time');
  if (preset === 'extended') {
    labels.push(...spec.bodies.map((b) => `${b.name}.angle`));
    labels.push(...spec.joints.map((j) => `${j.name}.angle`));
    labels.push(...spec.feet.map((f) => `${f}.contact`));
  }
  return labels;
}

const normalise = (value: number, min: number, max: number): number => {
  if (!(max > min)) return 0.5;
  const u = (value - min) / (max - min);
  return u < 0 ? 0 : u > 1 ? 1 : u;
};

/** Angle into [-π, π] by whole turns; exact operations only. */
export function wrapAngle(angle: number): number {
  if (angle >= -Math.PI && angle <= Math.PI) return angle;
  return angle - TWO_PI * Math.floor((angle + Math.PI) / TWO_PI);
}

/** Writes the observation of `world` at simulated time `t` into `out` (length observationSize). */
export function writeObservation(
  world: CharacterWorld,
  preset: ObservationPreset,
  t: number,
  episodeSeconds: number,
  out: Float32Array,
): void {
  const { height, velocity, angularVelocity, angle } = OBSERVATION_RANGES;
  const bodies = world.bodies;
  let i = 0;
  for (let b = 0; b < bodies.length; b++) {
    const body = bodies[b]!;
    const v = body.getLinearVelocity();
    out[i++] = normalise(body.getWorldCenter().y, height.min, height.max);
    out[i++] = normalise(v.x, velocity.min, velocity.max);
    out[i++] = normalise(v.y, velocity.min, velocity.max);
    out[i++] = normalise(body.getAngularVelocity(), angularVelocity.min, angularVelocity.max);
  }
  out[i++] = normalise(t, 0, episodeSeconds);
  if (preset === 'paper') return;
  for (let b = 0; b < bodies.length; b++) {
    out[i++] = normalise(wrapAngle(bodies[b]!.getAngle() - world.spawnAngles[b]!), angle.min, angle.max);
  }
  const joints = world.spec.joints;
  for (let j = 0; j < joints.length; j++) {
    out[i++] = normalise(world.joints[j]!.getJointAngle(), joints[j]!.lowerAngle, joints[j]!.upperAngle);
  }
  for (const foot of world.footIndices) out[i++] = world.touchesGround(foot) ? 1 : 0;
}
