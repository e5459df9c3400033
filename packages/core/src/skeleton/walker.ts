import type { SkeletonSpecInput } from './spec.js';

/**
 * walker-v1: the paper's test character (Kenwright, Fig. 4): five limbs and
 * four joints, a torso on two legs of thigh and shin, walking towards +x.
 *
 * Proportions of a 1.5 m biped of about 57 kg. The shins' rounded lower ends
 * are its feet. The legs share a collision group with the torso and never
 * collide with each other or with it (as in Gymnasium's bipedal_walker), only
 * with the ground.
 *
 * Joint angle = child angle - parent angle (0 at spawn, standing straight).
 * Hips flex forward (+) up to 1.5 rad and extend back to -0.8 rad; knees only
 * bend backward (foot behind the knee), to -2.2 rad.
 */
const TORSO_WIDTH = 0.3;
const TORSO_HEIGHT = 0.6;
const THIGH_RADIUS = 0.06;
const THIGH_LENGTH = 0.35;
const SHIN_RADIUS = 0.05;
const SHIN_LENGTH = 0.4;
/** The shins spawn this far above the ground so that nothing starts in contact. */
const SPAWN_CLEARANCE = 0.01;
const DENSITY = 150;
const HIP_TORQUE = 150;
const KNEE_TORQUE = 120;

const shinBottom = SPAWN_CLEARANCE;
const shinTop = shinBottom + SHIN_LENGTH + 2 * SHIN_RADIUS;
const kneeY = shinTop - 0.03;
const thighBottom = kneeY - 0.03;
const thighTop = thighBottom + THIGH_LENGTH + 2 * THIGH_RADIUS;
const hipY = thighTop - 0.01;
const torsoBottom = thighTop - 0.02;

const leg = (side: 'left' | 'right') => ({
  bodies: [
    {
      name: `thigh_${side}`,
      shape: 'capsule' as const,
      radius: THIGH_RADIUS,
      length: THIGH_LENGTH,
      position: { x: 0, y: (thighBottom + thighTop) / 2 },
      density: DENSITY,
    },
    {
      name: `shin_${side}`,
      shape: 'capsule' as const,
      radius: SHIN_RADIUS,
      length: SHIN_LENGTH,
      position: { x: 0, y: (shinBottom + shinTop) / 2 },
      density: DENSITY,
      friction: 1.0,
    },
  ],
  joints: [
    {
      name: `hip_${side}`,
      parent: 'torso',
      child: `thigh_${side}`,
      anchor: { x: 0, y: hipY },
      lowerAngle: -0.8,
      upperAngle: 1.5,
      maxTorque: HIP_TORQUE,
    },
    {
      name: `knee_${side}`,
      parent: `thigh_${side}`,
      child: `shin_${side}`,
      anchor: { x: 0, y: kneeY },
      lowerAngle: -2.2,
      upperAngle: 0.05,
      maxTorque: KNEE_TORQUE,
    },
  ],
});

const left = leg('left');
const right = leg('right');

export const walkerV1: SkeletonSpecInput = {
  id: 'walker-v1',
  description: 'The paper\'s walker: torso, two thighs, two shins; hips and knees (5 limbs, 4 joints).',
  bodies: [
    {
      name: 'torso',
      shape: 'box',
      width: TORSO_WIDTH,
      height: TORSO_HEIGHT,
      position: { x: 0, y: torsoBottom + TORSO_HEIGHT / 2 },
      density: DENSITY,
    },
    ...left.bodies,
    ...right.bodies,
  ],
  joints: [left.joints[0]!, left.joints[1]!, right.joints[0]!, right.joints[1]!],
  pelvis: 'torso',
  feet: ['shin_left', 'shin_right'],
  // Standing, the torso's centre is at about 1.2 m; below 0.8 m it is kneeling or fallen.
  pelvisMinHeight: 0.8,
};
