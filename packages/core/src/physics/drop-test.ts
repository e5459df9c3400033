import { ServoActuator } from '../controller/actuation.js';
import { CLIP_FPS, encodeClip } from '../clip/codec.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import { PHYSICS } from './constants.js';
import { CharacterWorld } from './world.js';

/**
 * The skeleton editor's "Try it": a character dropped on flat ground with
 * its joint motors holding the spawn pose, then limp, so a person sees at
 * once whether it stands, folds or comes apart before any search. The same
 * physics as every episode; no controller, no randomness.
 */
export interface DropTestOptions {
  /** Seconds with the motors holding the spawn pose (servo targets 0). Default 1.5. */
  holdSeconds?: number;
  /** Seconds limp afterwards (no torque). Default 1.5. */
  limpSeconds?: number;
  /** The servo's motor speed per radian of error (1/s), as the config's control.servoGain. Default 10. */
  servoGain?: number;
}

/** A joint whose two anchor points drift further apart than this (m) is coming apart. */
export const JOINT_SEPARATION_LIMIT_M = 0.05;

export interface DropTestResult {
  /** A clip of the whole test (CLIP_FPS), playable like any solution's. */
  clip: Uint8Array;
  /** Whether the pelvis stayed above pelvisMinHeight while the motors held the pose. */
  standsHeld: boolean;
  /** Whether it stayed above pelvisMinHeight when limp too (most characters fold: that is expected). */
  standsLimp: boolean;
  /** The largest gap (m) that opened in any joint, and which joint. */
  jointSeparation: { metres: number; joint: string | undefined };
  /** The pelvis centre's height (m): at spawn, at the end of the hold, at the end. */
  pelvisHeight: { spawn: number; held: number; end: number };
  /** Seconds into the test when the pelvis first dropped below pelvisMinHeight; undefined if it never did. */
  fellAt: number | undefined;
  /** Bodies other than the feet that touched the ground while the motors held the pose. */
  heldContacts: string[];
  /** What happened, in one sentence. */
  summary: string;
}

export function dropTest(spec: SkeletonSpec, options: DropTestOptions = {}): DropTestResult {
  const holdSteps = Math.round((options.holdSeconds ?? 1.5) / PHYSICS.timeStep);
  const limpSteps = Math.round((options.limpSeconds ?? 1.5) / PHYSICS.timeStep);
  const world = new CharacterWorld(spec);
  const servo = new ServoActuator(spec, options.servoGain ?? 10);
  const hold = new Float64Array(spec.joints.length);
  const pelvis = world.bodies[world.pelvisIndex]!;
  const bodyCount = world.bodies.length;
  const framesPerStep = Math.round(1 / (PHYSICS.timeStep * CLIP_FPS));
  const totalSteps = holdSteps + limpSteps;
  const frames = new Float64Array((Math.floor(totalSteps / framesPerStep) + 1) * bodyCount * 3);
  let frameCount = 0;
  const recordFrame = () => {
    let o = frameCount * bodyCount * 3;
    for (let b = 0; b < bodyCount; b++) {
      const body = world.bodies[b]!;
      const p = body.getPosition();
      frames[o++] = p.x;
      frames[o++] = p.y;
      frames[o++] = body.getAngle() - world.spawnAngles[b]!;
    }
    frameCount++;
  };
  const feet = new Set(world.footIndices);
  const heldContacts = new Set<string>();
  const spawn = pelvis.getWorldCenter().y;
  let held = spawn;
  let fellAt: number | undefined;
  let separation = 0;
  let separatedJoint: string | undefined;
  recordFrame();
  for (let s = 0; s < totalSteps; s++) {
    if (s < holdSteps) servo.drive(world, hold);
    else if (s === holdSteps) for (const joint of world.joints) joint.enableMotor(false);
    world.step();
    if ((s + 1) % framesPerStep === 0) recordFrame();
    const height = pelvis.getWorldCenter().y;
    if (fellAt === undefined && height < spec.pelvisMinHeight) fellAt = (s + 1) * PHYSICS.timeStep;
    if (s === holdSteps - 1) held = height;
    if (s < holdSteps) {
      for (let b = 0; b < bodyCount; b++) if (!feet.has(b) && world.touchesGround(b)) heldContacts.add(spec.bodies[b]!.name);
    }
    world.joints.forEach((joint, j) => {
      const a = joint.getAnchorA();
      const b = joint.getAnchorB();
      const gap = Math.hypot(a.x - b.x, a.y - b.y);
      if (gap > separation) {
        separation = gap;
        separatedJoint = spec.joints[j]!.name;
      }
    });
  }
  const end = pelvis.getWorldCenter().y;
  const standsHeld = fellAt === undefined || fellAt > holdSteps * PHYSICS.timeStep;
  const standsLimp = fellAt === undefined;
  const apart = separation > JOINT_SEPARATION_LIMIT_M;
  const parts: string[] = [];
  if (apart) parts.push(`joint "${separatedJoint}" pulls ${separation.toFixed(2)} m apart: lighten the bodies it carries, give it more room in its limits, or make sure no two bodies it joins start overlapping their other joints`);
  if (standsHeld) parts.push(heldContacts.size > 0 ? `stands with its motors holding the pose, but ${[...heldContacts].join(', ')} touch the ground` : 'stands with its motors holding the pose');
  else parts.push(`falls while its motors hold the pose (pelvis below ${spec.pelvisMinHeight} m after ${fellAt!.toFixed(1)} s): widen its stance, lower its weight or strengthen its joints`);
  if (standsHeld) parts.push(standsLimp ? 'stays up when limp' : `folds when limp (pelvis ${end.toFixed(2)} m)`);
  return {
    clip: encodeClip(spec.id, spec.bodies.map((b) => b.name), CLIP_FPS, frames, frameCount),
    standsHeld,
    standsLimp,
    jointSeparation: { metres: separation, joint: separatedJoint },
    pelvisHeight: { spawn, held, end },
    fellAt,
    heldContacts: [...heldContacts],
    summary: `${parts.join('; ')}.`.replace(/^./, (c) => c.toUpperCase()),
  };
}
