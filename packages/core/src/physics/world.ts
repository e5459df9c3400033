import { Box, Polygon, RevoluteJoint, Vec2, World, setTrigonometry, type Body } from 'planck';
import { atan2, cos, sin } from '../math/detmath.js';
import { groundHeightAt, type Ground } from '../scenario/terrain.js';
import { bodyOutline } from '../skeleton/outline.js';
import type { BodySpec, SkeletonSpec } from '../skeleton/spec.js';
import { PHYSICS } from './constants.js';

// planck's rotations must round the same in every engine (see the patch in patches/).
setTrigonometry({ sin, cos, atan2 });

/** Character fixtures share this negative group: its limbs never collide with each other. */
const CHARACTER_GROUP = -1;

/**
 * Where a character goes when it joins a planck world someone else owns (a
 * game's; core/runtime). Without a placement a CharacterWorld makes its own
 * world and ground, as every episode does.
 */
export interface CharacterPlacement {
  /** The planck world to build the character in; the character adds no ground to it. */
  world: World;
  /** Added to every body's and joint anchor's spawn position (m). Default (0, 0). */
  offset?: { x: number; y: number } | undefined;
  /**
   * The height (m, y up) of the world's ground under x, which the controller's
   * observations measure heights from. Default: offset.y everywhere (flat
   * ground at the height the character's feet spawn on).
   */
  groundHeight?: ((x: number) => number) | undefined;
}

/** One character on the ground of its scenario (flat without one) in its own planck world, or in a host's (CharacterPlacement). */
export class CharacterWorld {
  readonly spec: SkeletonSpec;
  readonly world: World;
  /** The terrain's ground; undefined for flat ground, the one box every config had before scenarios. */
  readonly ground: Ground | undefined;
  /** In spec order. */
  readonly bodies: Body[];
  /** In spec order. */
  readonly joints: RevoluteJoint[];
  readonly spawnAngles: Float64Array;
  readonly pelvisIndex: number;
  readonly footIndices: number[];
  private readonly parentOfJoint: Body[];
  private readonly childOfJoint: Body[];
  private readonly maxTorques: Float64Array;
  /** A host's ground height (placement); undefined in the character's own world. */
  private readonly hostGroundHeight: ((x: number) => number) | undefined;

  constructor(spec: SkeletonSpec, ground?: Ground, placement?: CharacterPlacement) {
    this.spec = spec;
    this.world = placement?.world ?? new World({ gravity: new Vec2(0, PHYSICS.gravity), continuousPhysics: PHYSICS.continuousPhysics });
    this.ground = ground?.kind === 'flat' ? undefined : ground;
    const offset = placement?.offset;
    if (placement) {
      const floor = offset?.y ?? 0;
      this.hostGroundHeight = placement.groundHeight ?? (() => floor);
    }
    // A host's world has its own ground; the character's own world gets its scenario's, first (body order is part of the physics).
    if (!placement) this.addGround();

    const byName = new Map<string, Body>();
    this.bodies = spec.bodies.map((bodySpec) => {
      const body = this.createBody(bodySpec, offset);
      byName.set(bodySpec.name, body);
      return body;
    });
    this.spawnAngles = Float64Array.from(spec.bodies, (b) => b.angle);
    this.pelvisIndex = spec.bodies.findIndex((b) => b.name === spec.pelvis);
    this.footIndices = spec.feet.map((name) => spec.bodies.findIndex((b) => b.name === name));
    this.parentOfJoint = spec.joints.map((j) => byName.get(j.parent)!);
    this.childOfJoint = spec.joints.map((j) => byName.get(j.child)!);
    this.maxTorques = Float64Array.from(spec.joints, (j) => j.maxTorque);
    this.joints = spec.joints.map((jointSpec, i) => {
      const joint = new RevoluteJoint(
        {
          lowerAngle: jointSpec.lowerAngle,
          upperAngle: jointSpec.upperAngle,
          enableLimit: true,
          collideConnected: false,
        },
        this.parentOfJoint[i]!,
        this.childOfJoint[i]!,
        offset ? new Vec2(jointSpec.anchor.x + offset.x, jointSpec.anchor.y + offset.y) : new Vec2(jointSpec.anchor.x, jointSpec.anchor.y),
      );
      this.world.createJoint(joint);
      return joint;
    });
  }

  /** The ground of the character's own world: flat, or its terrain's pieces. */
  private addGround(): void {
    const groundBody = this.world.createBody({ type: 'static' });
    if (this.ground === undefined) {
      // Flat ground is this one box, bit for bit as before scenarios existed.
      const halfLength = (PHYSICS.groundEnd - PHYSICS.groundStart) / 2;
      groundBody.createFixture({
        shape: new Box(halfLength, PHYSICS.groundThickness / 2, new Vec2(PHYSICS.groundStart + halfLength, -PHYSICS.groundThickness / 2), 0),
        friction: PHYSICS.groundFriction,
      });
    } else {
      for (const piece of this.ground.pieces) {
        const outline = [new Vec2(piece.x0, piece.bottom), new Vec2(piece.x1, piece.bottom), new Vec2(piece.x1, piece.y1), new Vec2(piece.x0, piece.y0)];
        groundBody.createFixture({ shape: new Polygon(outline), friction: PHYSICS.groundFriction });
      }
    }
  }

  private createBody(spec: BodySpec, offset: { x: number; y: number } | undefined): Body {
    const body = this.world.createBody({
      type: 'dynamic',
      position: offset ? new Vec2(spec.position.x + offset.x, spec.position.y + offset.y) : new Vec2(spec.position.x, spec.position.y),
      angle: spec.angle,
    });
    const fixture = { density: spec.density, friction: spec.friction, filterGroupIndex: CHARACTER_GROUP };
    if (spec.shape === 'box') {
      body.createFixture({ ...fixture, shape: new Box(spec.width / 2, spec.height / 2) });
    } else {
      body.createFixture({ ...fixture, shape: new Polygon(bodyOutline(spec).map(([x, y]) => new Vec2(x, y))) });
    }
    return body;
  }

  /**
   * Applies controller outputs in [-1, 1] (clamped) as joint torques for the
   * next step: +τ on the child, -τ on the parent. Writes the applied
   * torques (N·m) into `applied` when given. Returns the step's effort,
   * the sum of (τ / max τ)².
   */
  applyControls(controls: ArrayLike<number>, applied?: Float64Array): number {
    let effort = 0;
    for (let j = 0; j < this.joints.length; j++) {
      const u = controls[j]!;
      const clamped = u > 1 ? 1 : u < -1 ? -1 : u;
      const torque = clamped * this.maxTorques[j]!;
      this.childOfJoint[j]!.applyTorque(torque, true);
      this.parentOfJoint[j]!.applyTorque(-torque, true);
      effort += clamped * clamped;
      if (applied) applied[j] = torque;
    }
    return effort;
  }

  /** Applies torques (N·m, already within limits) as recorded by applyControls. */
  applyTorques(torques: ArrayLike<number>): void {
    for (let j = 0; j < this.joints.length; j++) {
      const torque = torques[j]!;
      this.childOfJoint[j]!.applyTorque(torque, true);
      this.parentOfJoint[j]!.applyTorque(-torque, true);
    }
  }

  /** The ground's height under x (0 on flat ground). */
  groundHeight(x: number): number {
    if (this.hostGroundHeight) return this.hostGroundHeight(x);
    return this.ground === undefined ? 0 : groundHeightAt(this.ground, x);
  }

  /** Adds an impulse (N·s) at a body's centre of mass, as a push. */
  push(bodyIndex: number, x: number, y: number): void {
    const body = this.bodies[bodyIndex]!;
    body.applyLinearImpulse(new Vec2(x, y), body.getWorldCenter(), true);
  }

  step(): void {
    this.world.step(PHYSICS.timeStep, PHYSICS.velocityIterations, PHYSICS.positionIterations);
  }

  /** Whether a body touches the ground. */
  touchesGround(bodyIndex: number): boolean {
    for (let edge = this.bodies[bodyIndex]!.getContactList(); edge; edge = edge.next ?? null) {
      if (edge.contact.isTouching() && edge.other?.isStatic()) return true;
    }
    return false;
  }
}
