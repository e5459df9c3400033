import type { SkeletonSpecInput } from './spec.js';

/**
 * hopper-v1: a one-legged hopper after Gymnasium's Hopper: torso, thigh,
 * shin and a foot pointing forward, joined by hip, knee and ankle. It can
 * only move by hopping, which makes it a good test of balance.
 */
const DENSITY = 300;
const TORQUE = 200;

export const hopperV1: SkeletonSpecInput = {
  id: 'hopper-v1',
  description: 'One leg: torso, thigh, shin and foot; hip, knee and ankle.',
  bodies: [
    { name: 'torso', shape: 'capsule', radius: 0.06, length: 0.28, position: { x: 0, y: 1.25 }, density: DENSITY },
    { name: 'thigh', shape: 'capsule', radius: 0.05, length: 0.35, position: { x: 0, y: 0.825 }, density: DENSITY },
    { name: 'shin', shape: 'capsule', radius: 0.04, length: 0.42, position: { x: 0, y: 0.355 }, density: DENSITY },
    {
      name: 'foot',
      shape: 'box',
      width: 0.4,
      height: 0.08,
      position: { x: 0.065, y: 0.05 },
      density: DENSITY,
      friction: 1.0,
    },
  ],
  joints: [
    { name: 'hip', parent: 'torso', child: 'thigh', anchor: { x: 0, y: 1.05 }, lowerAngle: -0.5, upperAngle: 2.2, maxTorque: TORQUE },
    { name: 'knee', parent: 'thigh', child: 'shin', anchor: { x: 0, y: 0.6 }, lowerAngle: -2.2, upperAngle: 0, maxTorque: TORQUE },
    { name: 'ankle', parent: 'shin', child: 'foot', anchor: { x: 0, y: 0.1 }, lowerAngle: -0.8, upperAngle: 0.8, maxTorque: TORQUE },
  ],
  pelvis: 'torso',
  feet: ['foot'],
  pelvisMinHeight: 0.75,
};
