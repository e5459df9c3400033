import type { SkeletonSpecInput } from '../spec.js';

/**
 * footed_biped-v1: walker-v1's body on feet: torso, thighs, shins and a
 * flat foot at each ankle (heel behind the ankle, toes ahead), so the feet
 * are the foot boxes alone and a shin on the ground is a kneel, not a step.
 *
 * Joint angle = child angle − parent angle, 0 at spawn (standing straight).
 */
const TORSO_WIDTH = 0.3;
const TORSO_HEIGHT = 0.6;
const THIGH_RADIUS = 0.06;
const THIGH_LENGTH = 0.35;
const SHIN_RADIUS = 0.05;
const SHIN_LENGTH = 0.36;
const FOOT_LENGTH = 0.26;
const FOOT_HEIGHT = 0.06;
/** How far the foot reaches behind the ankle (the rest is ahead of it). */
const HEEL = 0.07;
const SPAWN_CLEARANCE = 0.01;
const DENSITY = 150;
const HIP_TORQUE = 150;
const KNEE_TORQUE = 120;
const ANKLE_TORQUE = 120;

const footY = SPAWN_CLEARANCE + FOOT_HEIGHT / 2;
const ankleY = SPAWN_CLEARANCE + FOOT_HEIGHT - 0.005;
// The shin ends just below the ankle, 4.5 cm above the ground: a flat foot keeps it off the ground.
const shinBottom = ankleY - 0.02;
const shinTop = shinBottom + SHIN_LENGTH + 2 * SHIN_RADIUS;
const kneeY = shinTop - 0.03;
const thighBottom = kneeY - 0.03;
const thighTop = thighBottom + THIGH_LENGTH + 2 * THIGH_RADIUS;
const hipY = thighTop - 0.01;
const torsoBottom = thighTop - 0.02;

const leg = (side: 'left' | 'right') => ({
  bodies: [
    { name: `thigh_${side}`, shape: 'capsule' as const, radius: THIGH_RADIUS, length: THIGH_LENGTH, position: { x: 0, y: (thighBottom + thighTop) / 2 }, density: DENSITY },
    { name: `shin_${side}`, shape: 'capsule' as const, radius: SHIN_RADIUS, length: SHIN_LENGTH, position: { x: 0, y: (shinBottom + shinTop) / 2 }, density: DENSITY },
    {
      name: `foot_${side}`,
      shape: 'box' as const,
      width: FOOT_LENGTH,
      height: FOOT_HEIGHT,
      position: { x: FOOT_LENGTH / 2 - HEEL, y: footY },
      density: DENSITY,
      friction: 1.0,
    },
  ],
  joints: [
    { name: `hip_${side}`, parent: 'torso', child: `thigh_${side}`, anchor: { x: 0, y: hipY }, lowerAngle: -0.8, upperAngle: 1.5, maxTorque: HIP_TORQUE },
    { name: `knee_${side}`, parent: `thigh_${side}`, child: `shin_${side}`, anchor: { x: 0, y: kneeY }, lowerAngle: -2.2, upperAngle: 0.05, maxTorque: KNEE_TORQUE },
    { name: `ankle_${side}`, parent: `shin_${side}`, child: `foot_${side}`, anchor: { x: 0, y: ankleY }, lowerAngle: -0.6, upperAngle: 0.6, maxTorque: ANKLE_TORQUE },
  ],
});

const left = leg('left');
const right = leg('right');

export const footedBipedV1: SkeletonSpecInput = {
  id: 'footed_biped-v1',
  description: 'A biped on feet: torso, thighs, shins and flat feet; hips, knees and ankles.',
  bodies: [
    { name: 'torso', shape: 'box', width: TORSO_WIDTH, height: TORSO_HEIGHT, position: { x: 0, y: torsoBottom + TORSO_HEIGHT / 2 }, density: DENSITY },
    ...left.bodies,
    ...right.bodies,
  ],
  joints: [...left.joints, ...right.joints],
  pelvis: 'torso',
  feet: ['foot_left', 'foot_right'],
  // Standing, the torso's centre is at about 1.2 m; below 0.8 m it is kneeling or fallen.
  pelvisMinHeight: 0.8,
};
