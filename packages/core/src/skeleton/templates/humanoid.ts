import type { SkeletonSpecInput } from '../spec.js';
import { walkerV1 } from '../walker.js';

/**
 * humanoid-v1: walker-v1's torso and legs, as they are, with a head and two
 * arms of upper arm and forearm hanging from the shoulders, so that arm
 * swing can balance the legs as in people. Feet are the shins' rounded
 * ends, as the walker's; hands, arms and head should stay off the ground.
 *
 * Joint angle = child angle − parent angle, 0 at spawn (standing straight,
 * arms down). Shoulders swing forward (+) and back; elbows bend forward only.
 */
const UPPER_ARM = { radius: 0.045, length: 0.24 };
const FOREARM = { radius: 0.04, length: 0.22 };
const HEAD = { width: 0.2, height: 0.22 };
const ARM_DENSITY = 100;
const HEAD_DENSITY = 150;
const TORQUE = { shoulder: 40, elbow: 25, neck: 20 };

const torso = walkerV1.bodies.find((b) => b.name === 'torso')!;
if (torso.shape !== 'box') throw new Error('humanoid-v1 builds on walker-v1, whose torso is a box');
const torsoTop = torso.position.y + torso.height / 2;
const shoulderY = torsoTop - 0.05;
const upperArmTop = shoulderY + 0.03;
const upperArmBottom = upperArmTop - UPPER_ARM.length - 2 * UPPER_ARM.radius;
const elbowY = upperArmBottom + 0.03;
const forearmTop = elbowY + 0.03;
const forearmBottom = forearmTop - FOREARM.length - 2 * FOREARM.radius;

const arm = (side: 'left' | 'right') => ({
  bodies: [
    { name: `upper_arm_${side}`, shape: 'capsule' as const, ...UPPER_ARM, position: { x: 0, y: (upperArmTop + upperArmBottom) / 2 }, density: ARM_DENSITY },
    { name: `forearm_${side}`, shape: 'capsule' as const, ...FOREARM, position: { x: 0, y: (forearmTop + forearmBottom) / 2 }, density: ARM_DENSITY },
  ],
  joints: [
    { name: `shoulder_${side}`, parent: 'torso', child: `upper_arm_${side}`, anchor: { x: 0, y: shoulderY }, lowerAngle: -1.0, upperAngle: 1.5, maxTorque: TORQUE.shoulder },
    { name: `elbow_${side}`, parent: `upper_arm_${side}`, child: `forearm_${side}`, anchor: { x: 0, y: elbowY }, lowerAngle: -0.05, upperAngle: 2.0, maxTorque: TORQUE.elbow },
  ],
});

const left = arm('left');
const right = arm('right');

export const humanoidV1: SkeletonSpecInput = {
  ...walkerV1,
  id: 'humanoid-v1',
  description: 'A biped with arms: walker-v1 with a head and two arms of upper arm and forearm.',
  bodies: [
    ...walkerV1.bodies,
    { name: 'head', shape: 'box', ...HEAD, position: { x: 0.02, y: torsoTop + 0.13 }, density: HEAD_DENSITY },
    ...left.bodies,
    ...right.bodies,
  ],
  joints: [
    ...walkerV1.joints,
    { name: 'neck', parent: 'torso', child: 'head', anchor: { x: 0, y: torsoTop + 0.01 }, lowerAngle: -0.5, upperAngle: 0.5, maxTorque: TORQUE.neck },
    ...left.joints,
    ...right.joints,
  ],
};
