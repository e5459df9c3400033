import { cos, sin } from '../math/detmath.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import type { CharacterWorld } from '../physics/world.js';

/**
 * Observation vectors, documented entry by entry as in Gymnasium's
 * bipedal_walker. Every entry is normalised to [0, 1] by a fixed range and
 * clamped to it (a value outside the range saturates at 0 or 1).
 *
 * Preset `paper` (the default; the paper's inputs, 4 * bodies + 1 entries,
 * 21 for walker-v1). For each body b in spec order, at index 4b:
 *   4b + 0  centre-of-mass height y above the ground under it   range [0, 3] m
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
 *
 * Preset `gait` (the default from config version 2) is centred on 0 and
 * speaks in the body's own terms, so that a network of zero weights holds
 * the spawn pose and small weights make small, meaningful changes. It has
 * no time entry: a clock of `control.clockHz` gives the rhythm instead, and
 * each foot's place relative to the pelvis, which is what balance by foot
 * placement needs. Entries are scaled so that an ordinary gait stays within
 * about [-1, 1] and clamped to [-10, 10] (a guard against explosive
 * motion, not a normalisation):
 *   0          pelvis angle from its spawn orientation, wrapped to [-π, π]   rad
 *   1          pelvis angular velocity / 5                                  rad/s
 *   2          pelvis linear velocity x / 2                                 m/s
 *   3          pelvis linear velocity y / 2                                 m/s
 *   4          (pelvis centre height above the ground − its spawn height) × 2   m
 *   for each joint j, at 5 + 2j:
 *     +0       joint angle mapped from [lowerAngle, upperAngle] to [-1, 1]
 *     +1       joint speed / 10                                             rad/s
 *   for each foot f, at 5 + 2J + 3f:
 *     +0       1 when the foot touches the ground, else -1
 *     +1       (foot centre x − pelvis centre x) × 2                        m
 *     +2       foot centre height above the ground under it × 4             m
 *   5 + 2J + 3F      sin(2π · clockHz · t)
 *   5 + 2J + 3F + 1  cos(2π · clockHz · t)
 * so 2J + 3F + 7 entries (21 for walker-v1, as many as the paper's).
 *
 * Heights are above the ground under the body (its height at the body's x),
 * so a character on stairs or a slope sees what it sees on flat ground; on
 * flat ground that height is y itself.
 */
export const OBSERVATION_PRESETS = ['paper', 'extended', 'gait'] as const;
export type ObservationPreset = (typeof OBSERVATION_PRESETS)[number];

export const OBSERVATION_RANGES = {
  height: { min: 0, max: 3 },
  velocity: { min: -10, max: 10 },
  angularVelocity: { min: -20, max: 20 },
  angle: { min: -Math.PI, max: Math.PI },
} as const;

const TWO_PI = 2 * Math.PI;

export function observationSize(spec: SkeletonSpec, preset: ObservationPreset): number {
  if (preset === 'gait') return 2 * spec.joints.length + 3 * spec.feet.length + 7;
  const bodies = spec.bodies.length;
  const paper = 4 * bodies + 1;
  return preset === 'paper' ? paper : paper + bodies + spec.joints.length + spec.feet.length;
}

/** One entry's names, for charts and debugging. */
export function observationLabels(spec: SkeletonSpec, preset: ObservationPreset): string[] {
  if (preset === 'gait') {
    const pelvis = spec.pelvis;
    return [
      ...['angle', 'angularVelocity', 'vx', 'vy', 'height'].map((name) => `${pelvis}.${name}`),
      ...spec.joints.flatMap((j) => [`${j.name}.angle`, `${j.name}.speed`]),
      ...spec.feet.flatMap((f) => [`${f}.contact`, `${f}.dx`, `${f}.height`]),
      'clock.sin',
      'clock.cos',
    ];
  }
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

/** Gait entries saturate here (see the `gait` preset). */
const GAIT_CLAMP = 10;
const clampGait = (value: number): number => (value > GAIT_CLAMP ? GAIT_CLAMP : value < -GAIT_CLAMP ? -GAIT_CLAMP : value);

/**
 * Writes the observation of `world` at simulated time `t` into `out` (length
 * observationSize). `clockHz` is the gait clock's frequency (preset `gait`
 * only); `phase` (rad), when given, is the clock's phase instead of
 * 2π · clockHz · t (an adaptive clock, controller/clock.ts).
 */
export function writeObservation(
  world: CharacterWorld,
  preset: ObservationPreset,
  t: number,
  episodeSeconds: number,
  out: Float32Array,
  clockHz = 1,
  phase?: number,
): void {
  if (preset === 'gait') {
    writeGaitObservation(world, phase ?? TWO_PI * clockHz * t, out);
    return;
  }
  const { height, velocity, angularVelocity, angle } = OBSERVATION_RANGES;
  const bodies = world.bodies;
  let i = 0;
  for (let b = 0; b < bodies.length; b++) {
    const body = bodies[b]!;
    const v = body.getLinearVelocity();
    const centre = body.getWorldCenter();
    out[i++] = normalise(centre.y - world.groundHeight(centre.x), height.min, height.max);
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

function writeGaitObservation(world: CharacterWorld, phase: number, out: Float32Array): void {
  const pelvisIndex = world.pelvisIndex;
  const pelvis = world.bodies[pelvisIndex]!;
  const centre = pelvis.getWorldCenter();
  const v = pelvis.getLinearVelocity();
  let i = 0;
  out[i++] = wrapAngle(pelvis.getAngle() - world.spawnAngles[pelvisIndex]!);
  out[i++] = clampGait(pelvis.getAngularVelocity() / 5);
  out[i++] = clampGait(v.x / 2);
  out[i++] = clampGait(v.y / 2);
  out[i++] = clampGait((centre.y - world.groundHeight(centre.x) - world.spec.bodies[pelvisIndex]!.position.y) * 2);
  const joints = world.spec.joints;
  for (let j = 0; j < joints.length; j++) {
    const { lowerAngle, upperAngle } = joints[j]!;
    const joint = world.joints[j]!;
    out[i++] = upperAngle > lowerAngle ? clampGait((2 * (joint.getJointAngle() - lowerAngle)) / (upperAngle - lowerAngle) - 1) : 0;
    out[i++] = clampGait(joint.getJointSpeed() / 10);
  }
  for (const foot of world.footIndices) {
    const footCentre = world.bodies[foot]!.getWorldCenter();
    out[i++] = world.touchesGround(foot) ? 1 : -1;
    out[i++] = clampGait((footCentre.x - centre.x) * 2);
    out[i++] = clampGait((footCentre.y - world.groundHeight(footCentre.x)) * 4);
  }
  out[i++] = sin(phase);
  out[i++] = cos(phase);
}
