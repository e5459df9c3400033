import type { DecodedClip } from '../clip/codec.js';
import type { TreeBody } from './hierarchy.js';

/**
 * The skeleton as a rig of joints, the way the skinned exports (glTF,
 * DragonBones) animate it: a joint per body at the point it hangs from its
 * parent (the revolute joint's anchor; the pelvis: its centre), its bind
 * pose the spawn pose (every joint rotation 0). A body is rigid on its
 * joint, so a recorded pose is the joint's position and rotation.
 */

/** A joint's pose: position (m, world or the parent joint's frame) and rotation from the bind pose (rad, counter-clockwise). */
export interface JointPose {
  x: number;
  y: number;
  angle: number;
}

type ClipFrames = Pick<DecodedClip, 'frames'>;

/**
 * A joint in the world in one frame: the body's pivot carried by its
 * recorded pose (centre + R(angle) · (spawn pivot − spawn centre)), and the
 * body's rotation from its spawn orientation (the clip's angle).
 */
export function jointWorldPose(clip: ClipFrames, frame: number, body: TreeBody): JointPose {
  const [x, y, angle] = clip.frames[frame]![body.index]!;
  const dx = body.pivot.x - body.centre.x;
  const dy = body.pivot.y - body.centre.y;
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  return { x: x + c * dx - s * dy, y: y + s * dx + c * dy, angle };
}

/**
 * A joint in its parent joint's frame in one frame (the pelvis's: in the
 * world). Composing these down the tree gives back each joint's world pose,
 * so a body drawn on its joint lands exactly where the clip recorded it
 * (the physics' joints stretch by millimetres under load; this keeps it).
 */
export function jointLocalPose(clip: ClipFrames, frame: number, tree: readonly TreeBody[], index: number): JointPose {
  const body = tree[index]!;
  const pose = jointWorldPose(clip, frame, body);
  if (body.parent < 0) return pose;
  const base = jointWorldPose(clip, frame, tree[body.parent]!);
  return { ...toLocal(base, pose.x, pose.y), angle: pose.angle - base.angle };
}

/** A joint's bind pose in its parent joint's frame: the offset of its pivot from the parent's at spawn, no rotation (the pelvis: its spawn centre). */
export function jointBindPose(tree: readonly TreeBody[], index: number): JointPose {
  const body = tree[index]!;
  if (body.parent < 0) return { x: body.pivot.x, y: body.pivot.y, angle: 0 };
  const parent = tree[body.parent]!;
  return { x: body.pivot.x - parent.pivot.x, y: body.pivot.y - parent.pivot.y, angle: 0 };
}

/** A world point in a pose's frame (its origin at the pose's position, turned by its angle). */
function toLocal(frame: JointPose, x: number, y: number): { x: number; y: number } {
  const dx = x - frame.x;
  const dy = y - frame.y;
  const c = Math.cos(frame.angle);
  const s = Math.sin(frame.angle);
  return { x: c * dx + s * dy, y: -s * dx + c * dy };
}
