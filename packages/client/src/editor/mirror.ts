import type { BodySpec, JointSpec } from '@crowdanim/core-src/skeleton/spec.js';
import { EditError, findBody, findJoint, linkedTwin, parentJointOf, requireBody, sideOf, subtreeOf, twinName, type EditorDoc } from './doc';

/**
 * "Add the other side": a limb chain (a body and all that hangs below it)
 * gets a twin chain on the other side, `_left` <-> `_right` in every name,
 * in the same place (in a side view the far leg is behind the near one),
 * hanging from the same parent, and linked to it: an edit to one side
 * applies to both until they are unlinked. A chain whose names carry no
 * side yet becomes the `_left` one. Returns the doc and the twin's root.
 */
export function mirrorChain(doc: EditorDoc, root: string): { doc: EditorDoc; twinRoot: string } {
  requireBody(doc, root);
  if (root === doc.pelvis) throw new EditError('the pelvis has no other side: mirror a limb that hangs from it');
  if (!parentJointOf(doc, root)) throw new EditError(`join "${root}" to the body it hangs from before adding its other side`);
  const chain = subtreeOf(doc, root);
  if (chain.some((n) => linkedTwin(doc, n) !== undefined)) throw new EditError('this chain already has its other side');

  // Names without a side become `_left`.
  let next = doc;
  const sided = (n: string) => (sideOf(n) ? n : `${n}_left`);
  const renames = new Map(chain.map((n) => [n, sided(n)]));
  const chainJoints = next.joints.filter((j) => renames.has(j.child));
  const jointRenames = new Map(chainJoints.map((j) => [j.name, sided(j.name)]));
  const taken = new Set([...next.bodies.map((b) => b.name), ...next.joints.map((j) => j.name)]);
  for (const [from, to] of [...renames, ...jointRenames]) {
    if (from !== to && taken.has(to)) throw new EditError(`cannot name "${from}" "${to}": that name is taken`);
    if (taken.has(twinName(to))) throw new EditError(`the other side's "${twinName(to)}" exists already`);
  }
  const r = (n: string) => renames.get(n) ?? n;
  next = {
    ...next,
    bodies: next.bodies.map((b) => ({ ...b, name: r(b.name) })),
    joints: next.joints.map((j) => ({ ...j, name: jointRenames.get(j.name) ?? j.name, parent: r(j.parent), child: r(j.child) })),
    feet: next.feet.map(r),
  };

  const chainNames = new Set(chain.map(r));
  const twinBodies: BodySpec[] = next.bodies.filter((b) => chainNames.has(b.name)).map((b) => ({ ...b, position: { ...b.position }, name: twinName(b.name) }));
  const twinJoints: JointSpec[] = next.joints
    .filter((j) => chainNames.has(j.child))
    .map((j) => ({ ...j, anchor: { ...j.anchor }, name: twinName(j.name), child: twinName(j.child), parent: chainNames.has(j.parent) ? twinName(j.parent) : j.parent }));
  const twinFeet = next.feet.filter((f) => chainNames.has(f)).map(twinName);
  const links: [string, string][] = [...chainNames].map((n) => (sideOf(n) === 'left' ? [n, twinName(n)] : [twinName(n), n]));
  next = { ...next, bodies: [...next.bodies, ...twinBodies], joints: [...next.joints, ...twinJoints], feet: [...next.feet, ...twinFeet], links: [...next.links, ...links] };
  return { doc: next, twinRoot: twinName(r(root)) };
}

/** Edits to a body and its twin stop applying to both. */
export function unlinkBody(doc: EditorDoc, name: string): EditorDoc {
  if (linkedTwin(doc, name) === undefined) throw new EditError(`"${name}" is not linked to another side`);
  return { ...doc, links: doc.links.filter(([a, b]) => a !== name && b !== name) };
}

/** Links a `_left` body with its `_right` namesake again (the twin takes this body's shape, size, place and material). */
export function linkBody(doc: EditorDoc, name: string): EditorDoc {
  const body = requireBody(doc, name);
  const side = sideOf(name);
  const twin = side ? findBody(doc, twinName(name)) : undefined;
  if (!side || !twin) throw new EditError(`"${name}" has no namesake on the other side to link to`);
  if (linkedTwin(doc, name) !== undefined) return doc;
  const copy: BodySpec = { ...body, position: { ...body.position }, name: twin.name };
  const pair: [string, string] = side === 'left' ? [name, twin.name] : [twin.name, name];
  let joints = doc.joints;
  const own = parentJointOf(doc, name);
  const other = parentJointOf(doc, twin.name);
  if (own && other && findJoint(doc, other.name)) {
    joints = joints.map((j) => (j.name === other.name ? { ...j, anchor: { ...own.anchor }, lowerAngle: own.lowerAngle, upperAngle: own.upperAngle, maxTorque: own.maxTorque } : j));
  }
  return { ...doc, bodies: doc.bodies.map((b) => (b.name === twin.name ? copy : b)), joints, links: [...doc.links, pair] };
}
