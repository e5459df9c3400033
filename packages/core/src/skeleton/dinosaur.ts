import type { SkeletonSpecInput } from './spec.js';

/**
 * dinosaur-v1: a small biped theropod: a horizontal body balanced between a
 * tail behind and a neck and head in front, on two legs of thigh and shin.
 * The tail and neck can swing to shift the centre of mass.
 */
const LEG_DENSITY = 150;
const BODY_DENSITY = 150;
const APPENDAGE_DENSITY = 100;
const BODY_Y = 1.15;

const leg = (side: 'left' | 'right') => ({
  bodies: [
    {
      name: `thigh_${side}`,
      shape: 'capsule' as const,
      radius: 0.07,
      length: 0.35,
      position: { x: 0, y: 0.745 },
      density: LEG_DENSITY,
    },
    {
      name: `shin_${side}`,
      shape: 'capsule' as const,
      radius: 0.05,
      length: 0.4,
      position: { x: 0, y: 0.26 },
      density: LEG_DENSITY,
      friction: 1.0,
    },
  ],
  joints: [
    {
      name: `hip_${side}`,
      parent: 'body',
      child: `thigh_${side}`,
      anchor: { x: 0, y: 0.99 },
      lowerAngle: -0.8,
      upperAngle: 1.5,
      maxTorque: 250,
    },
    {
      name: `knee_${side}`,
      parent: `thigh_${side}`,
      child: `shin_${side}`,
      anchor: { x: 0, y: 0.505 },
      lowerAngle: -2.2,
      upperAngle: 0.05,
      maxTorque: 200,
    },
  ],
});

const left = leg('left');
const right = leg('right');

export const dinosaurV1: SkeletonSpecInput = {
  id: 'dinosaur-v1',
  description: 'Biped dinosaur: body, tail, neck, head and two legs of thigh and shin.',
  bodies: [
    { name: 'body', shape: 'box', width: 0.9, height: 0.35, position: { x: 0, y: BODY_Y }, density: BODY_DENSITY },
    { name: 'tail', shape: 'box', width: 0.8, height: 0.12, position: { x: -0.83, y: 1.2 }, density: APPENDAGE_DENSITY },
    { name: 'neck', shape: 'box', width: 0.14, height: 0.5, position: { x: 0.5, y: 1.5 }, density: APPENDAGE_DENSITY },
    { name: 'head', shape: 'box', width: 0.36, height: 0.16, position: { x: 0.6, y: 1.8 }, density: APPENDAGE_DENSITY },
    ...left.bodies,
    ...right.bodies,
  ],
  joints: [
    { name: 'tail_base', parent: 'body', child: 'tail', anchor: { x: -0.44, y: 1.2 }, lowerAngle: -0.6, upperAngle: 0.6, maxTorque: 80 },
    { name: 'neck_base', parent: 'body', child: 'neck', anchor: { x: 0.44, y: 1.28 }, lowerAngle: -0.7, upperAngle: 0.5, maxTorque: 80 },
    { name: 'head_joint', parent: 'neck', child: 'head', anchor: { x: 0.5, y: 1.74 }, lowerAngle: -0.6, upperAngle: 0.6, maxTorque: 30 },
    left.joints[0]!,
    left.joints[1]!,
    right.joints[0]!,
    right.joints[1]!,
  ],
  pelvis: 'body',
  feet: ['shin_left', 'shin_right'],
  pelvisMinHeight: 0.7,
};
