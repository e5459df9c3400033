import { sqrt } from '../math/detmath.js';
import { PHYSICS } from '../physics/constants.js';
import { bodyOutline } from '../skeleton/outline.js';
import type { BodySpec, SkeletonSpec } from '../skeleton/spec.js';

/**
 * What a skeleton's natural gait is measured against, read from its spec
 * alone, for any layout: how long its legs are, how high its pelvis stands,
 * its walking speed by the Froude rule, which bodies and joints mirror each
 * other, and its mass. The gait report and the natural priors of the
 * fitness both use it, so that neither names any skeleton's bodies.
 */

/**
 * The Froude number of a comfortable walk, v² / (g·L): people, birds and
 * quadrupeds of every size walk near 0.25 and switch to running near 0.5
 * (Alexander 1989, "Optimization and gaits in the locomotion of vertebrates").
 */
export const WALKING_FROUDE = 0.25;

export interface BodyPlan {
  /** Mean over feet of the height of the leg's top joint above the foot's lowest point, at spawn (m); the pelvis's height without feet. */
  legLength: number;
  /** The pelvis centre's height above the ground at spawn (m). */
  standingHeight: number;
  /** √(WALKING_FROUDE · g · legLength): the speed of a comfortable walk on legs this long (m/s). */
  froudeSpeed: number;
  /** Mirror-image body pairs as [left, right] body indices: `_left`/`_right` names, then the spec's `mirror`. */
  bodyPairs: [number, number][];
  /** Joint pairs as [left, right] joint indices: the joints the mirrored bodies hang from. */
  jointPairs: [number, number][];
  /** Indices of the bodies that are not feet (those should not touch the ground). */
  nonFeet: number[];
  /** Sum over bodies of outline area × density (kg), as the physics weighs them. */
  mass: number;
}

const SIDE_TOKEN = /(^|_)(left|right)($|_)/;

/** The name of a body's mirror image by name ("thigh_left" -> "thigh_right"), or undefined for a centre body. */
export function mirrorName(name: string): string | undefined {
  const match = SIDE_TOKEN.exec(name);
  if (!match) return undefined;
  const other = match[2] === 'left' ? 'right' : 'left';
  return name.slice(0, match.index) + match[1] + other + match[3] + name.slice(match.index + match[0].length);
}

/** Area of a body's collision outline (m²), by the shoelace formula. */
export function outlineArea(body: BodySpec): number {
  const points = bodyOutline(body);
  let twice = 0;
  for (let i = 0; i < points.length; i++) {
    const [x0, y0] = points[i]!;
    const [x1, y1] = points[(i + 1) % points.length]!;
    twice += x0 * y1 - x1 * y0;
  }
  return Math.abs(twice) / 2;
}

/** The lowest point of a body's outline at spawn (m); exact only for bodies spawned unrotated, else its bounding circle's bottom. */
function spawnBottom(body: BodySpec): number {
  const halfHeight = body.shape === 'box' ? body.height / 2 : body.length / 2 + body.radius;
  if (body.angle === 0) return body.position.y - halfHeight;
  const halfWidth = body.shape === 'box' ? body.width / 2 : body.radius;
  return body.position.y - sqrt(halfWidth * halfWidth + halfHeight * halfHeight);
}

export function bodyPlan(spec: SkeletonSpec): BodyPlan {
  const index = new Map(spec.bodies.map((b, i) => [b.name, i]));
  const pelvis = index.get(spec.pelvis)!;
  const parentJoint = new Map(spec.joints.map((j, i) => [j.child, i]));

  // A leg: the chain of joints from the pelvis down to a foot; its top joint is the hip.
  const legs: number[] = [];
  for (const foot of spec.feet) {
    let body = foot;
    let top: number | undefined;
    for (let joint = parentJoint.get(body); joint !== undefined; joint = parentJoint.get(body)) {
      top = joint;
      body = spec.joints[joint]!.parent;
    }
    if (top === undefined || body !== spec.pelvis) continue;
    legs.push(spec.joints[top]!.anchor.y - spawnBottom(spec.bodies[index.get(foot)!]!));
  }
  const standingHeight = spec.bodies[pelvis]!.position.y;
  const legLength = legs.length > 0 ? legs.reduce((s, l) => s + l, 0) / legs.length : standingHeight;

  const pairedNames: [string, string][] = [];
  for (const body of spec.bodies) {
    const other = mirrorName(body.name);
    if (SIDE_TOKEN.exec(body.name)?.[2] === 'left' && other !== undefined && index.has(other)) pairedNames.push([body.name, other]);
  }
  const named = new Set(pairedNames.flat());
  for (const [left, right] of spec.mirror ?? []) if (!named.has(left) && !named.has(right)) pairedNames.push([left, right]);
  const bodyPairs = pairedNames.map(([l, r]) => [index.get(l)!, index.get(r)!] as [number, number]);
  const jointPairs: [number, number][] = [];
  for (const [l, r] of pairedNames) {
    const jl = parentJoint.get(l);
    const jr = parentJoint.get(r);
    if (jl !== undefined && jr !== undefined) jointPairs.push([jl, jr]);
  }

  const feet = new Set(spec.feet);
  let mass = 0;
  for (const body of spec.bodies) mass += outlineArea(body) * body.density;
  return {
    legLength,
    standingHeight,
    froudeSpeed: sqrt(WALKING_FROUDE * -PHYSICS.gravity * legLength),
    bodyPairs,
    jointPairs,
    nonFeet: spec.bodies.flatMap((b, i) => (feet.has(b.name) ? [] : [i])),
    mass,
  };
}
