import { z } from 'zod';
import { bodySpecSchema, jointSpecSchema, type BodySpec, type JointSpec, type SkeletonSpec, type SkeletonSpecInput } from '@crowdanim/core-src/skeleton/spec.js';

/**
 * What the skeleton editor edits: a SkeletonSpec with every default filled
 * in (so each body has its angle and friction), plus the editor's own
 * bookkeeping, the mirror links. The spec part is exactly what a config
 * carries; `links` never leaves the editor.
 */
export interface EditorDoc {
  id: string;
  description: string;
  bodies: BodySpec[];
  joints: JointSpec[];
  pelvis: string;
  feet: string[];
  pelvisMinHeight: number;
  /** Extra mirror pairs of the spec (besides the `_left`/`_right` names), kept as loaded. */
  mirror?: [string, string][];
  /**
   * Linked twins, `[left, right]` body names: an edit to one applies to the
   * other. A joint is linked to the joint its child's twin hangs from.
   */
  links: [string, string][];
}

/** An edit the editor refuses, with what to do instead. */
export class EditError extends Error {
  override readonly name = 'EditError';
}

export const EMPTY_DOC: EditorDoc = Object.freeze({
  id: 'creature-v1',
  description: '',
  bodies: [],
  joints: [],
  pelvis: '',
  feet: [],
  pelvisMinHeight: 0.3,
  links: [],
}) as EditorDoc;

/**
 * A doc from a SkeletonSpec (or its JSON input). Twins by name
 * (`leg_left`/`leg_right`) of the same shape and size start linked.
 */
export function docFromSpec(spec: SkeletonSpec | SkeletonSpecInput): EditorDoc {
  const bodies: BodySpec[] = spec.bodies.map((b) => ({ ...b, position: { ...b.position }, angle: b.angle ?? 0, friction: b.friction ?? 0.9 }) as BodySpec);
  const doc: EditorDoc = {
    id: spec.id,
    description: spec.description ?? '',
    bodies,
    joints: spec.joints.map((j) => ({ ...j, anchor: { ...j.anchor } })),
    pelvis: spec.pelvis,
    feet: [...(spec.feet ?? [])],
    pelvisMinHeight: spec.pelvisMinHeight,
    links: [],
  };
  if (spec.mirror) doc.mirror = spec.mirror.map(([a, b]) => [a, b]);
  const byName = new Map(bodies.map((b) => [b.name, b]));
  for (const body of bodies) {
    if (sideOf(body.name) !== 'left') continue;
    const twin = byName.get(twinName(body.name));
    if (twin && sameGeometry(body, twin)) doc.links.push([body.name, twin.name]);
  }
  return doc;
}

/** The SkeletonSpec input a config carries (no editor bookkeeping). */
export function specOfDoc(doc: EditorDoc): SkeletonSpecInput {
  const spec: SkeletonSpecInput = {
    id: doc.id,
    description: doc.description,
    bodies: doc.bodies,
    joints: doc.joints,
    pelvis: doc.pelvis,
    feet: doc.feet,
    pelvisMinHeight: doc.pelvisMinHeight,
  };
  if (doc.mirror && doc.mirror.length > 0) spec.mirror = doc.mirror;
  return spec;
}

const SIDE = /_(left|right)(?=_|$)/;

export function sideOf(name: string): 'left' | 'right' | undefined {
  const m = SIDE.exec(name);
  return m ? (m[1] as 'left' | 'right') : undefined;
}

/** `shin_left` <-> `shin_right`; a name without a side gets none (returned as is). */
export function twinName(name: string): string {
  return name.replace(SIDE, (_, side: string) => (side === 'left' ? '_right' : '_left'));
}

export function sameGeometry(a: BodySpec, b: BodySpec): boolean {
  if (a.shape !== b.shape) return false;
  const size = a.shape === 'box' && b.shape === 'box' ? a.width === b.width && a.height === b.height : a.shape === 'capsule' && b.shape === 'capsule' && a.radius === b.radius && a.length === b.length;
  return size && a.position.x === b.position.x && a.position.y === b.position.y && a.angle === b.angle;
}

export function findBody(doc: EditorDoc, name: string): BodySpec | undefined {
  return doc.bodies.find((b) => b.name === name);
}

export function findJoint(doc: EditorDoc, name: string): JointSpec | undefined {
  return doc.joints.find((j) => j.name === name);
}

export function requireBody(doc: EditorDoc, name: string): BodySpec {
  const body = findBody(doc, name);
  if (!body) throw new EditError(`there is no body "${name}"`);
  return body;
}

export function requireJoint(doc: EditorDoc, name: string): JointSpec {
  const joint = findJoint(doc, name);
  if (!joint) throw new EditError(`there is no joint "${name}"`);
  return joint;
}

/** The joint a body hangs from (it is that joint's child), if any. */
export function parentJointOf(doc: EditorDoc, body: string): JointSpec | undefined {
  return doc.joints.find((j) => j.child === body);
}

/** A body and every body below it in the joint tree, the body first. */
export function subtreeOf(doc: EditorDoc, root: string): string[] {
  const out = [root];
  const seen = new Set(out);
  for (let i = 0; i < out.length; i++) {
    for (const joint of doc.joints) {
      if (joint.parent === out[i] && !seen.has(joint.child)) {
        seen.add(joint.child);
        out.push(joint.child);
      }
    }
  }
  return out;
}

/** The twin a body is linked to, if any. */
export function linkedTwin(doc: EditorDoc, body: string): string | undefined {
  for (const [a, b] of doc.links) {
    if (a === body) return b;
    if (b === body) return a;
  }
  return undefined;
}

/**
 * `base_1`, `base_2`, ...: the first name not yet taken by a body or a
 * joint, nor by one side of a mirrored pair (`capsule_1_left` takes
 * `capsule_1`, so that the new body can get its own other side).
 */
export function freshName(doc: EditorDoc, base: string): string {
  const names = [...doc.bodies.map((b) => b.name), ...doc.joints.map((j) => j.name)];
  const taken = new Set([...names, ...names.map((n) => n.replace(SIDE, ''))]);
  for (let i = 1; ; i++) {
    const name = `${base}_${i}`;
    if (!taken.has(name)) return name;
  }
}

/** Bodies that no chain of joints connects to the pelvis (the editor marks them). */
export function disconnectedBodies(doc: EditorDoc): Set<string> {
  const connected = new Set(doc.pelvis && findBody(doc, doc.pelvis) ? subtreeOf(doc, doc.pelvis) : []);
  return new Set(doc.bodies.map((b) => b.name).filter((n) => !connected.has(n)));
}

/** The doc as stored between visits (localStorage is a boundary: what is read back is checked). */
export const storedEditorSchema = z.object({
  doc: z.object({
    id: z.string(),
    description: z.string(),
    bodies: z.array(bodySpecSchema),
    joints: z.array(jointSpecSchema),
    pelvis: z.string(),
    feet: z.array(z.string()),
    pelvisMinHeight: z.number(),
    mirror: z.array(z.tuple([z.string(), z.string()])).optional(),
    links: z.array(z.tuple([z.string(), z.string()])),
  }),
  /** The skeleton JSON the doc was last written out as: the draft's text when nothing else changed it. */
  specText: z.string(),
});

/** The bodies and joints in words: the canvas's text alternative. */
export function describeDoc(doc: EditorDoc): string {
  if (doc.bodies.length === 0) return 'Empty: no bodies yet.';
  const m = (v: number) => v.toFixed(2);
  const bodies = doc.bodies.map((b) => {
    const size = b.shape === 'box' ? `box ${m(b.width)} × ${m(b.height)} m` : `capsule of radius ${m(b.radius)} m and length ${m(b.length)} m`;
    const roles = [b.name === doc.pelvis ? 'pelvis' : '', doc.feet.includes(b.name) ? 'foot' : ''].filter(Boolean).join(', ');
    return `${b.name} (${size} at ${m(b.position.x)}, ${m(b.position.y)} m${roles ? `, ${roles}` : ''})`;
  });
  const joints = doc.joints.map((j) => `${j.name} (${j.parent} → ${j.child} at ${m(j.anchor.x)}, ${m(j.anchor.y)} m, limits ${m(j.lowerAngle)} to ${m(j.upperAngle)} rad)`);
  return `${doc.bodies.length} bod${doc.bodies.length === 1 ? 'y' : 'ies'}: ${bodies.join('; ')}. ${doc.joints.length} joint${doc.joints.length === 1 ? '' : 's'}${joints.length ? `: ${joints.join('; ')}` : ''}.`;
}
