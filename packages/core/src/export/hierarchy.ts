import type { DecodedClip } from '../clip/codec.js';
import type { SkeletonSpec } from '../skeleton/spec.js';

/** A body in the skeleton's tree, as the exports nest them: the pelvis first, each body after its parent. */
export interface TreeBody {
  /** Index in the skeleton's (and the clip's) body order. */
  index: number;
  name: string;
  /** Index of the parent in this list; -1 for the pelvis. */
  parent: number;
  /** Where it hangs from its parent at spawn: the joint's anchor (the pelvis: its centre), world m. */
  pivot: { x: number; y: number };
  /** Its centre at spawn, world m. */
  centre: { x: number; y: number };
  /** Its spawn orientation, rad. */
  spawnAngle: number;
}

/**
 * The skeleton as a tree hanging from the pelvis, depth first in joint
 * order. The spec's validation guarantees the joints form one such tree.
 */
export function skeletonTree(spec: SkeletonSpec): TreeBody[] {
  const index = new Map(spec.bodies.map((b, i) => [b.name, i]));
  const tree: TreeBody[] = [];
  const visit = (name: string, parent: number, pivot: { x: number; y: number }) => {
    const body = spec.bodies[index.get(name)!]!;
    const position = tree.length;
    tree.push({ index: index.get(name)!, name, parent, pivot, centre: body.position, spawnAngle: body.angle });
    for (const joint of spec.joints) if (joint.parent === name) visit(joint.child, position, joint.anchor);
  };
  const pelvis = spec.bodies[index.get(spec.pelvis)!]!;
  visit(spec.pelvis, -1, pelvis.position);
  return tree;
}

/** A body's pose in one clip frame: its centre (m) and its world angle (rad, spawn angle included). */
export function framePose(clip: DecodedClip, frame: number, body: TreeBody): { x: number; y: number; angle: number } {
  const [x, y, angle] = clip.frames[frame]![body.index]!;
  return { x, y, angle: body.spawnAngle + angle };
}

/** Checks that a clip belongs to a skeleton: same body names in the same order. */
export function checkClipSkeleton(clip: DecodedClip, spec: SkeletonSpec): void {
  const names = spec.bodies.map((b) => b.name);
  if (clip.bodyNames.length !== names.length || clip.bodyNames.some((n, i) => n !== names[i])) {
    throw new Error(`the clip's bodies (${clip.bodyNames.join(', ')}) are not skeleton ${spec.id}'s (${names.join(', ')})`);
  }
}
