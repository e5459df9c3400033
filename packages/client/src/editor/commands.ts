import { containsPoint, NAME_PATTERN, type BodySpec, type JointSpec, type Vec2Spec } from '@crowdanim/core-src/skeleton/spec.js';
import {
  EditError,
  findBody,
  findJoint,
  freshName,
  linkedTwin,
  parentJointOf,
  requireBody,
  requireJoint,
  subtreeOf,
  type EditorDoc,
} from './doc';
import { bodyFromRectangle, roundTo } from './geometry';

/**
 * The skeleton editor's edits: each takes a doc and returns a new one (the
 * old one is never changed, so undo keeps it as it is), or throws an
 * EditError saying why the edit cannot be made. An edit of a linked body
 * or joint applies to its twin too.
 */

/** Density (kg/m²) and friction of a new body: the built-in walker's. */
export const NEW_BODY = { density: 150, friction: 0.9 } as const;
/** Limits (rad) and torque (N·m) of a new joint: a hip-like joint of a 1.5 m biped. */
export const NEW_JOINT = { lowerAngle: -1, upperAngle: 1, maxTorque: 100 } as const;

const replaceBody = (doc: EditorDoc, name: string, next: BodySpec): EditorDoc => ({ ...doc, bodies: doc.bodies.map((b) => (b.name === name ? next : b)) });
const replaceJoint = (doc: EditorDoc, name: string, next: JointSpec): EditorDoc => ({ ...doc, joints: doc.joints.map((j) => (j.name === name ? next : j)) });

/** The body and, when linked, its twin. */
function withTwin(doc: EditorDoc, name: string): string[] {
  const twin = linkedTwin(doc, name);
  return twin === undefined ? [name] : [name, twin];
}

/** The joint a linked twin of this joint's child hangs from. */
export function jointTwin(doc: EditorDoc, joint: JointSpec): JointSpec | undefined {
  const twinChild = linkedTwin(doc, joint.child);
  return twinChild === undefined ? undefined : parentJointOf(doc, twinChild);
}

/** Adds a box or capsule dragged out from corner `a` to corner `b` (world m); returns the doc and the new body's name. */
export function addBody(doc: EditorDoc, shape: 'box' | 'capsule', a: Vec2Spec, b: Vec2Spec): { doc: EditorDoc; name: string } {
  const geometry = bodyFromRectangle(shape, a, b);
  if (!geometry) throw new EditError('drag out a larger body: each side at least 2 cm');
  const name = freshName(doc, shape);
  const body = { name, ...geometry, ...NEW_BODY } as BodySpec;
  const next: EditorDoc = { ...doc, bodies: [...doc.bodies, body] };
  // The first body is the pelvis until the user picks another.
  if (doc.bodies.length === 0 || !findBody(doc, doc.pelvis)) next.pelvis = name;
  return { doc: next, name };
}

/** Moves a body and everything that hangs below it (and the joint it hangs from) by (dx, dy) metres. */
export function moveBody(doc: EditorDoc, name: string, dx: number, dy: number): EditorDoc {
  requireBody(doc, name);
  const moved = new Set(withTwin(doc, name).flatMap((n) => subtreeOf(doc, n)));
  const shift = (p: Vec2Spec): Vec2Spec => ({ x: roundTo(p.x + dx), y: roundTo(p.y + dy) });
  return {
    ...doc,
    bodies: doc.bodies.map((b) => (moved.has(b.name) ? { ...b, position: shift(b.position) } : b)),
    joints: doc.joints.map((j) => (moved.has(j.child) ? { ...j, anchor: shift(j.anchor) } : j)),
  };
}

/** Sets a body's spawn angle (rad), about its centre. */
export function rotateBody(doc: EditorDoc, name: string, angle: number): EditorDoc {
  let next = doc;
  for (const n of withTwin(doc, requireBody(doc, name).name)) next = replaceBody(next, n, { ...requireBody(next, n), angle: roundTo(angle) });
  return next;
}

/** The size fields of either shape. */
export type BodySize = { width: number; height: number } | { radius: number; length: number };

/** Sets a body's size (m): width/height for a box, radius/length for a capsule. */
export function resizeBody(doc: EditorDoc, name: string, size: BodySize): EditorDoc {
  const body = requireBody(doc, name);
  const wants = 'width' in size ? 'box' : 'capsule';
  if (wants !== body.shape) throw new EditError(`"${name}" is a ${body.shape}: give it ${body.shape === 'box' ? 'a width and a height' : 'a radius and a length'}`);
  for (const v of Object.values(size)) if (!(v > 0) || !Number.isFinite(v)) throw new EditError('sizes must be greater than 0');
  const rounded = Object.fromEntries(Object.entries(size).map(([k, v]) => [k, roundTo(v)])) as BodySize;
  let next = doc;
  for (const n of withTwin(doc, name)) next = replaceBody(next, n, { ...requireBody(next, n), ...rounded } as BodySpec);
  return next;
}

/** Sets a body's position (m) outright, moving what hangs below it along. */
export function placeBody(doc: EditorDoc, name: string, position: Vec2Spec): EditorDoc {
  const body = requireBody(doc, name);
  return moveBody(doc, name, position.x - body.position.x, position.y - body.position.y);
}

/** Density (kg/m²) and friction (0..10). */
export function setBodyMaterial(doc: EditorDoc, name: string, material: { density?: number; friction?: number }): EditorDoc {
  requireBody(doc, name);
  if (material.density !== undefined && !(material.density > 0 && material.density <= 1e5)) throw new EditError('density must be more than 0 and at most 100000 kg/m²');
  if (material.friction !== undefined && !(material.friction >= 0 && material.friction <= 10)) throw new EditError('friction must be from 0 to 10');
  let next = doc;
  for (const n of withTwin(doc, name)) next = replaceBody(next, n, { ...requireBody(next, n), ...material });
  return next;
}

/** Box <-> capsule, keeping the outer size. */
export function setBodyShape(doc: EditorDoc, name: string, shape: 'box' | 'capsule'): EditorDoc {
  let next = doc;
  for (const n of withTwin(doc, name)) {
    const body = requireBody(next, n);
    if (body.shape === shape) continue;
    const { name: bodyName, position, angle, density, friction } = body;
    const base = { name: bodyName, position, angle, density, friction };
    const changed: BodySpec =
      body.shape === 'box'
        ? { ...base, shape: 'capsule', radius: roundTo(body.width / 2), length: roundTo(Math.max(0.02, body.height - body.width)) }
        : { ...base, shape: 'box', width: roundTo(2 * body.radius), height: roundTo(body.length + 2 * body.radius) };
    next = replaceBody(next, n, changed);
  }
  return next;
}

function checkName(doc: EditorDoc, name: string, what: 'body' | 'joint'): void {
  if (!NAME_PATTERN.test(name)) throw new EditError(`a ${what} name is lower-case letters, digits and _, starting with a letter (e.g. "thigh_left")`);
  if (findBody(doc, name) || findJoint(doc, name)) throw new EditError(`the name "${name}" is taken`);
}

/** Renames a body everywhere it is named: joints, pelvis, feet, mirror pairs and links. */
export function renameBody(doc: EditorDoc, from: string, to: string): EditorDoc {
  requireBody(doc, from);
  if (from === to) return doc;
  checkName(doc, to, 'body');
  const r = (n: string) => (n === from ? to : n);
  const next: EditorDoc = {
    ...doc,
    bodies: doc.bodies.map((b) => (b.name === from ? { ...b, name: to } : b)),
    joints: doc.joints.map((j) => ({ ...j, parent: r(j.parent), child: r(j.child) })),
    pelvis: r(doc.pelvis),
    feet: doc.feet.map(r),
    links: doc.links.map(([a, b]) => [r(a), r(b)]),
  };
  if (doc.mirror) next.mirror = doc.mirror.map(([a, b]) => [r(a), r(b)]);
  return next;
}

export function renameJoint(doc: EditorDoc, from: string, to: string): EditorDoc {
  const joint = requireJoint(doc, from);
  if (from === to) return doc;
  checkName(doc, to, 'joint');
  return replaceJoint(doc, from, { ...joint, name: to });
}

/**
 * Deletes bodies (a linked twin too) and the joints that touch them; what
 * hung from them stays, unconnected (the editor marks it).
 */
export function deleteBody(doc: EditorDoc, name: string): EditorDoc {
  requireBody(doc, name);
  const gone = new Set(withTwin(doc, name));
  const next: EditorDoc = {
    ...doc,
    bodies: doc.bodies.filter((b) => !gone.has(b.name)),
    joints: doc.joints.filter((j) => !gone.has(j.parent) && !gone.has(j.child)),
    feet: doc.feet.filter((f) => !gone.has(f)),
    links: doc.links.filter(([a, b]) => !gone.has(a) && !gone.has(b)),
  };
  if (doc.mirror) next.mirror = doc.mirror.filter(([a, b]) => !gone.has(a) && !gone.has(b));
  if (gone.has(doc.pelvis)) next.pelvis = next.bodies[0]?.name ?? '';
  return next;
}

/**
 * Joins two bodies with a revolute joint at `anchor` (world m), which must
 * lie on both. The body nearer the pelvis becomes the parent: dragging from
 * a foot to a shin hangs the foot from the shin. Returns the joint's name.
 */
export function addJoint(doc: EditorDoc, from: string, to: string, anchor: Vec2Spec): { doc: EditorDoc; name: string } {
  const a = requireBody(doc, from);
  const b = requireBody(doc, to);
  if (from === to) throw new EditError('drag from one body to another to join them');
  const point = { x: roundTo(anchor.x), y: roundTo(anchor.y) };
  if (!containsPoint(a, point) || !containsPoint(b, point)) {
    throw new EditError(`a joint must lie on both bodies: drop it where "${from}" and "${to}" overlap (it was at ${point.x.toFixed(2)}, ${point.y.toFixed(2)} m)`);
  }
  const hangs = (n: string) => n === doc.pelvis || parentJointOf(doc, n) !== undefined;
  const [parent, child] = hangs(to) && !hangs(from) ? [to, from] : [from, to];
  if (parentJointOf(doc, child)) throw new EditError(`"${child}" already hangs from a joint; each body hangs from one (delete that joint first)`);
  if (child === doc.pelvis) throw new EditError(`"${child}" is the pelvis, the root of the skeleton: it hangs from nothing`);
  if (subtreeOf(doc, child).includes(parent)) throw new EditError(`"${parent}" already hangs below "${child}": that joint would make a loop`);
  const name = freshName(doc, `j_${child}`);
  const joint: JointSpec = { name, parent, child, anchor: point, ...NEW_JOINT };
  let next: EditorDoc = { ...doc, joints: [...doc.joints, joint] };
  // A linked child's twin hangs from the same parent (or the parent's twin) at the same point.
  const twinChild = linkedTwin(doc, child);
  if (twinChild !== undefined && !parentJointOf(next, twinChild)) {
    const twinParent = linkedTwin(doc, parent) ?? parent;
    next = { ...next, joints: [...next.joints, { ...joint, name: freshName(next, `j_${twinChild}`), parent: twinParent, child: twinChild }] };
  }
  return { doc: next, name };
}

/** Limits (rad), torque (N·m) or anchor (world m) of a joint (and its linked twin). */
export function setJoint(doc: EditorDoc, name: string, change: Partial<Pick<JointSpec, 'lowerAngle' | 'upperAngle' | 'maxTorque' | 'anchor'>>): EditorDoc {
  const joint = requireJoint(doc, name);
  const merged = { ...joint, ...change };
  if (!(merged.lowerAngle >= -Math.PI && merged.upperAngle <= Math.PI)) throw new EditError('angle limits lie within -π and π rad');
  if (merged.lowerAngle > merged.upperAngle) throw new EditError('the lower limit must not be above the upper one');
  if (!(merged.maxTorque > 0 && merged.maxTorque <= 1e5)) throw new EditError('the torque must be more than 0 and at most 100000 N·m');
  const rounded: Partial<JointSpec> = {};
  if (change.lowerAngle !== undefined) rounded.lowerAngle = roundTo(change.lowerAngle, 4);
  if (change.upperAngle !== undefined) rounded.upperAngle = roundTo(change.upperAngle, 4);
  if (change.maxTorque !== undefined) rounded.maxTorque = roundTo(change.maxTorque, 3);
  if (change.anchor !== undefined) rounded.anchor = { x: roundTo(change.anchor.x), y: roundTo(change.anchor.y) };
  let next = replaceJoint(doc, name, { ...joint, ...rounded });
  const twin = jointTwin(doc, joint);
  if (twin) next = replaceJoint(next, twin.name, { ...twin, ...rounded });
  return next;
}

export function deleteJoint(doc: EditorDoc, name: string): EditorDoc {
  const joint = requireJoint(doc, name);
  const twin = jointTwin(doc, joint);
  return { ...doc, joints: doc.joints.filter((j) => j.name !== name && j.name !== twin?.name) };
}

/** Makes a body the pelvis: the root the fitness measures and every joint hangs from. */
export function setPelvis(doc: EditorDoc, name: string): EditorDoc {
  requireBody(doc, name);
  if (parentJointOf(doc, name)) throw new EditError(`"${name}" hangs from a joint: delete that joint first to make it the root`);
  return { ...doc, pelvis: name };
}

/** Whether a body may touch the ground (one of the feet). */
export function setFoot(doc: EditorDoc, name: string, isFoot: boolean): EditorDoc {
  requireBody(doc, name);
  const names = withTwin(doc, name);
  const feet = doc.feet.filter((f) => !names.includes(f));
  if (isFoot) feet.push(...names);
  if (feet.length > 8) throw new EditError('at most 8 bodies can be feet');
  return { ...doc, feet };
}

export function setFeet(doc: EditorDoc, names: readonly string[]): EditorDoc {
  for (const n of names) requireBody(doc, n);
  if (names.length > 8) throw new EditError('at most 8 bodies can be feet');
  return { ...doc, feet: [...names] };
}

export function setPelvisMinHeight(doc: EditorDoc, height: number): EditorDoc {
  if (!(height >= 0) || !Number.isFinite(height)) throw new EditError('the fall height is 0 m or more');
  return { ...doc, pelvisMinHeight: roundTo(height, 3) };
}

/** The skeleton's versioned id and its description (its name in the gallery). */
export function setIdentity(doc: EditorDoc, identity: { id?: string; description?: string }): EditorDoc {
  if (identity.id !== undefined && !/^[a-z][a-z0-9_]*-v[0-9]+$/.test(identity.id)) throw new EditError('an id is a lower-case name and a version, e.g. "lizard-v1"');
  if (identity.description !== undefined && identity.description.length > 500) throw new EditError('a description has at most 500 characters');
  return { ...doc, ...identity };
}
