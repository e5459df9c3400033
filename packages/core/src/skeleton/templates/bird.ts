import type { SkeletonSpecInput } from '../spec.js';

/**
 * bird-v1: a long-legged ground bird (a small ostrich or a heron): a level
 * body with a tail behind and a long neck and head in front, on two legs of
 * thigh, shin (tibiotarsus), tarsus (tarsometatarsus) and toes. The knee
 * folds the shin back and the ankle folds the tarsus forward, the backward
 * "knee" a bird walks with. Feet are the toes; the tarsus, the tail and the
 * head should stay off the ground.
 *
 * Joint angle = child angle − parent angle, 0 at spawn (legs straight down).
 */
const BODY_WIDTH = 0.55;
const BODY_HEIGHT = 0.24;
const THIGH = { radius: 0.05, length: 0.18 };
const SHIN = { radius: 0.04, length: 0.36 };
const TARSUS = { radius: 0.03, length: 0.3 };
const TOE_LENGTH = 0.22;
const TOE_HEIGHT = 0.07;
/** How far the toes reach behind the toe joint (the rest is ahead of it). */
const TOE_BACK = 0.07;
const SPAWN_CLEARANCE = 0.01;
const DENSITY = 100;
const TORQUE = { hip: 90, knee: 80, ankle: 80, toe: 70, neck: 20, head: 8, tail: 15 };

const toeY = SPAWN_CLEARANCE + TOE_HEIGHT / 2;
const toeJointY = SPAWN_CLEARANCE + TOE_HEIGHT - 0.005;
// The tarsus ends just below the toe joint, 6 cm above the ground: flat toes keep it off the ground.
const tarsusBottom = toeJointY - 0.015;
const tarsusTop = tarsusBottom + TARSUS.length + 2 * TARSUS.radius;
const ankleY = tarsusTop - 0.025;
const shinBottom = ankleY - 0.025;
const shinTop = shinBottom + SHIN.length + 2 * SHIN.radius;
const kneeY = shinTop - 0.03;
const thighBottom = kneeY - 0.03;
const thighTop = thighBottom + THIGH.length + 2 * THIGH.radius;
const hipY = thighTop - 0.01;
const bodyY = thighTop - 0.03 + BODY_HEIGHT / 2;
const bodyTop = bodyY + BODY_HEIGHT / 2;
const NECK_X = 0.24;
const neckBottom = bodyTop - 0.05;
const neckTop = neckBottom + 0.4 + 0.08;

const capsule = (name: string, size: { radius: number; length: number }, bottom: number, friction?: number) => ({
  name,
  shape: 'capsule' as const,
  ...size,
  position: { x: 0, y: bottom + size.length / 2 + size.radius },
  density: DENSITY,
  ...(friction === undefined ? {} : { friction }),
});

const leg = (side: 'left' | 'right') => ({
  bodies: [
    capsule(`thigh_${side}`, THIGH, thighBottom),
    capsule(`shin_${side}`, SHIN, shinBottom),
    capsule(`tarsus_${side}`, TARSUS, tarsusBottom),
    { name: `toes_${side}`, shape: 'box' as const, width: TOE_LENGTH, height: TOE_HEIGHT, position: { x: TOE_LENGTH / 2 - TOE_BACK, y: toeY }, density: DENSITY, friction: 1.0 },
  ],
  joints: [
    { name: `hip_${side}`, parent: 'body', child: `thigh_${side}`, anchor: { x: 0, y: hipY }, lowerAngle: -0.8, upperAngle: 1.2, maxTorque: TORQUE.hip },
    { name: `knee_${side}`, parent: `thigh_${side}`, child: `shin_${side}`, anchor: { x: 0, y: kneeY }, lowerAngle: -1.6, upperAngle: 0.05, maxTorque: TORQUE.knee },
    { name: `ankle_${side}`, parent: `shin_${side}`, child: `tarsus_${side}`, anchor: { x: 0, y: ankleY }, lowerAngle: -0.05, upperAngle: 2.0, maxTorque: TORQUE.ankle },
    { name: `toe_${side}`, parent: `tarsus_${side}`, child: `toes_${side}`, anchor: { x: 0, y: toeJointY }, lowerAngle: -0.7, upperAngle: 0.7, maxTorque: TORQUE.toe },
  ],
});

const left = leg('left');
const right = leg('right');

export const birdV1: SkeletonSpecInput = {
  id: 'bird-v1',
  description: 'A long-legged bird: body, tail, long neck and head on legs of thigh, shin, tarsus and toes; hips, knees, ankles and toe joints.',
  bodies: [
    { name: 'body', shape: 'box', width: BODY_WIDTH, height: BODY_HEIGHT, position: { x: 0, y: bodyY }, density: DENSITY },
    { name: 'tail', shape: 'box', width: 0.3, height: 0.08, position: { x: -0.41, y: bodyY + 0.04 }, density: DENSITY },
    { name: 'neck', shape: 'capsule', radius: 0.04, length: 0.4, position: { x: NECK_X, y: (neckBottom + neckTop) / 2 }, density: DENSITY },
    { name: 'head', shape: 'box', width: 0.22, height: 0.1, position: { x: NECK_X + 0.07, y: neckTop + 0.02 }, density: DENSITY },
    ...left.bodies,
    ...right.bodies,
  ],
  joints: [
    { name: 'tail_base', parent: 'body', child: 'tail', anchor: { x: -0.27, y: bodyY + 0.04 }, lowerAngle: -0.5, upperAngle: 0.5, maxTorque: TORQUE.tail },
    { name: 'neck_base', parent: 'body', child: 'neck', anchor: { x: NECK_X, y: neckBottom + 0.03 }, lowerAngle: -0.6, upperAngle: 0.4, maxTorque: TORQUE.neck },
    { name: 'head_joint', parent: 'neck', child: 'head', anchor: { x: NECK_X, y: neckTop - 0.02 }, lowerAngle: -0.5, upperAngle: 0.5, maxTorque: TORQUE.head },
    ...left.joints,
    ...right.joints,
  ],
  pelvis: 'body',
  feet: ['toes_left', 'toes_right'],
  // Standing, the body's centre is at about 1.1 m; below 0.6 m it sits or has fallen.
  pelvisMinHeight: 0.6,
};
