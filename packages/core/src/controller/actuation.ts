import type { CharacterWorld } from '../physics/world.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import { PHYSICS } from '../physics/constants.js';

/**
 * How the network's outputs, each in [-1, 1], move the joints.
 *
 * - `torque` (the paper's; config version 1): output u is the torque
 *   u · maxTorque, applied to the child body and, reversed, to the parent.
 * - `servo` (the default from config version 2): output u is a target
 *   angle, 0 the spawn pose, +1 the joint's upper limit and -1 its lower
 *   one (target = u · upperAngle for u >= 0, -u · lowerAngle below). Each
 *   joint's motor then runs at speed servoGain · (target − angle), with at
 *   most the joint's maxTorque. The physics engine solves the motor inside
 *   its constraint solver (implicitly), so the servo is stiff and smooth
 *   at 60 Hz; an explicit PD torque of useful stiffness chatters there
 *   (measured: a knee flipping between ±maxTorque every step, docs/gaits.md).
 *   A network then chooses poses rather than forces: rhythm in its outputs
 *   becomes rhythm in the legs, and small weights keep the body near its
 *   spawn pose instead of letting it collapse.
 */
export const ACTUATIONS = ['torque', 'servo'] as const;
export type Actuation = (typeof ACTUATIONS)[number];

/** Drives joint motors towards target angles; one per episode runner. */
export class ServoActuator {
  private readonly lower: Float64Array;
  private readonly upper: Float64Array;
  private readonly maxTorque: Float64Array;

  constructor(
    spec: SkeletonSpec,
    /** Motor speed per radian of error (1/s). */
    private readonly gain: number,
  ) {
    this.lower = Float64Array.from(spec.joints, (j) => j.lowerAngle);
    this.upper = Float64Array.from(spec.joints, (j) => j.upperAngle);
    this.maxTorque = Float64Array.from(spec.joints, (j) => j.maxTorque);
  }

  /** The target angle (rad) that output `u` asks of joint `j`. */
  targetOf(j: number, u: number): number {
    const clamped = u > 1 ? 1 : u < -1 ? -1 : u;
    return clamped >= 0 ? clamped * this.upper[j]! : -clamped * this.lower[j]!;
  }

  /** Sets every joint's motor for the next step. */
  drive(world: CharacterWorld, outputs: ArrayLike<number>): void {
    for (let j = 0; j < world.joints.length; j++) {
      const joint = world.joints[j]!;
      if (!joint.isMotorEnabled()) {
        joint.setMaxMotorTorque(this.maxTorque[j]!);
        joint.enableMotor(true);
      }
      joint.setMotorSpeed(this.gain * (this.targetOf(j, outputs[j]!) - joint.getJointAngle()));
    }
  }

  /**
   * After a step: the sum over joints of (motor torque / max torque)², the
   * same effort measure as torque actuation's; writes the motor torques
   * (N·m) into `applied` when given.
   */
  effort(world: CharacterWorld, applied?: Float64Array): number {
    let effort = 0;
    for (let j = 0; j < world.joints.length; j++) {
      const torque = world.joints[j]!.getMotorTorque(1 / PHYSICS.timeStep);
      const share = torque / this.maxTorque[j]!;
      effort += share * share;
      if (applied) applied[j] = torque;
    }
    return effort;
  }
}
