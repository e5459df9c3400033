import type { SkeletonSpecInput } from '../spec.js';

/**
 * quadruped-v1: a dog-sized four-legged character: a level trunk with a
 * head on a neck, and four legs of thigh and shin. The front legs fold
 * backward (paw behind the knee, as a horse's carpus), the hind legs
 * forward (as a hock), so the standing pose is the familiar quadruped's.
 * Feet are the four shins; the head and neck should stay off the ground.
 *
 * Joint angle = child angle − parent angle, 0 at spawn (legs straight down).
 */
const TRUNK_WIDTH = 0.9;
const TRUNK_HEIGHT = 0.22;
const THIGH_RADIUS = 0.05;
const THIGH_LENGTH = 0.22;
const SHIN_RADIUS = 0.04;
const SHIN_LENGTH = 0.26;
/** Hips and shoulders, ahead of and behind the trunk's centre (m). */
const SHOULDER_X = 0.36;
const HIP_X = -0.36;
const SPAWN_CLEARANCE = 0.01;
const DENSITY = 120;
const HIP_TORQUE = 90;
const KNEE_TORQUE = 70;
const NECK_TORQUE = 30;

const shinBottom = SPAWN_CLEARANCE;
const shinTop = shinBottom + SHIN_LENGTH + 2 * SHIN_RADIUS;
const kneeY = shinTop - 0.025;
const thighBottom = kneeY - 0.025;
const thighTop = thighBottom + THIGH_LENGTH + 2 * THIGH_RADIUS;
const hipY = thighTop - 0.02;
const trunkY = thighTop - 0.03 + TRUNK_HEIGHT / 2;

const leg = (end: 'front' | 'rear', side: 'left' | 'right') => {
  const x = end === 'front' ? SHOULDER_X : HIP_X;
  // Front knees fold so the paw goes back (negative), hind hocks so it goes forward (positive).
  const knee = end === 'front' ? { lowerAngle: -1.8, upperAngle: 0.05 } : { lowerAngle: -0.05, upperAngle: 1.8 };
  return {
    bodies: [
      { name: `${end}_thigh_${side}`, shape: 'capsule' as const, radius: THIGH_RADIUS, length: THIGH_LENGTH, position: { x, y: (thighBottom + thighTop) / 2 }, density: DENSITY },
      {
        name: `${end}_shin_${side}`,
        shape: 'capsule' as const,
        radius: SHIN_RADIUS,
        length: SHIN_LENGTH,
        position: { x, y: (shinBottom + shinTop) / 2 },
        density: DENSITY,
        friction: 1.0,
      },
    ],
    joints: [
      { name: `${end}_hip_${side}`, parent: 'trunk', child: `${end}_thigh_${side}`, anchor: { x, y: hipY }, lowerAngle: -1.0, upperAngle: 1.0, maxTorque: HIP_TORQUE },
      { name: `${end}_knee_${side}`, parent: `${end}_thigh_${side}`, child: `${end}_shin_${side}`, anchor: { x, y: kneeY }, ...knee, maxTorque: KNEE_TORQUE },
    ],
  };
};

const legs = [leg('front', 'left'), leg('front', 'right'), leg('rear', 'left'), leg('rear', 'right')];
const neckBottom = trunkY + TRUNK_HEIGHT / 2 - 0.03;

export const quadrupedV1: SkeletonSpecInput = {
  id: 'quadruped-v1',
  description: 'Four legs of thigh and shin under a level trunk, with a neck and head; front legs fold back, hind legs forward.',
  bodies: [
    { name: 'trunk', shape: 'box', width: TRUNK_WIDTH, height: TRUNK_HEIGHT, position: { x: 0, y: trunkY }, density: DENSITY },
    { name: 'neck', shape: 'capsule', radius: 0.05, length: 0.2, position: { x: 0.42, y: neckBottom + 0.15 }, density: DENSITY },
    { name: 'head', shape: 'box', width: 0.26, height: 0.13, position: { x: 0.5, y: neckBottom + 0.33 }, density: DENSITY },
    ...legs.flatMap((l) => l.bodies),
  ],
  joints: [
    { name: 'neck_base', parent: 'trunk', child: 'neck', anchor: { x: 0.42, y: neckBottom + 0.02 }, lowerAngle: -0.6, upperAngle: 0.6, maxTorque: NECK_TORQUE },
    { name: 'head_joint', parent: 'neck', child: 'head', anchor: { x: 0.44, y: neckBottom + 0.29 }, lowerAngle: -0.5, upperAngle: 0.5, maxTorque: NECK_TORQUE / 2 },
    ...legs.flatMap((l) => l.joints),
  ],
  pelvis: 'trunk',
  feet: legs.map((l) => l.bodies[1]!.name),
  // Standing, the trunk's centre is at about 0.7 m; below 0.4 m it lies on its belly.
  pelvisMinHeight: 0.4,
};
