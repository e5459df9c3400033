import type { DecodedClip } from '../clip/codec.js';
import { bodyOutline } from '../skeleton/outline.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import { checkClipSkeleton, framePose, skeletonTree, type TreeBody } from './hierarchy.js';

/** BVH lengths are in centimetres, as most motion-capture tools expect; the simulation's metres are scaled by this. */
export const BVH_UNITS_PER_METRE = 100;

const number = (value: number) => {
  const text = value.toFixed(6);
  return text === '-0.000000' ? '0.000000' : text;
};

/**
 * A clip as BVH (Biovision hierarchy): a ROOT at the pelvis's centre and a
 * JOINT per body at the revolute joint it hangs from, in the skeleton's
 * tree order; the rest pose is the spawn pose (every rotation 0). Each
 * frame has the root's position (Xposition Yposition Zposition, cm) and,
 * for every joint, Zrotation Xrotation Yrotation in degrees: the body's
 * rotation relative to its parent's (the root's: relative to its spawn
 * orientation), about Z, the simulation's plane being XY. Leaves end in an
 * End Site at the far end of their outline.
 */
export function clipToBvh(clip: DecodedClip, spec: SkeletonSpec): string {
  checkClipSkeleton(clip, spec);
  const tree = skeletonTree(spec);
  const children = tree.map((_, i) => tree.map((b, j) => (b.parent === i ? j : -1)).filter((j) => j >= 0));
  const lines: string[] = ['HIERARCHY'];
  const cm = (metres: number) => number(metres * BVH_UNITS_PER_METRE);

  const write = (i: number, depth: number) => {
    const body = tree[i]!;
    const pad = '  '.repeat(depth);
    const parentPivot = body.parent >= 0 ? tree[body.parent]!.pivot : undefined;
    const offset = parentPivot ? { x: body.pivot.x - parentPivot.x, y: body.pivot.y - parentPivot.y } : { x: 0, y: 0 };
    lines.push(`${pad}${depth === 0 ? 'ROOT' : 'JOINT'} ${body.name}`, `${pad}{`);
    lines.push(`${pad}  OFFSET ${cm(offset.x)} ${cm(offset.y)} 0.000000`);
    lines.push(depth === 0 ? `${pad}  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation` : `${pad}  CHANNELS 3 Zrotation Xrotation Yrotation`);
    if (children[i]!.length === 0) {
      const end = endSite(spec, body);
      lines.push(`${pad}  End Site`, `${pad}  {`, `${pad}    OFFSET ${cm(end.x)} ${cm(end.y)} 0.000000`, `${pad}  }`);
    }
    for (const child of children[i]!) write(child, depth + 1);
    lines.push(`${pad}}`);
  };
  write(0, 0);

  lines.push('MOTION', `Frames: ${clip.frames.length}`, `Frame Time: ${number(1 / clip.fps)}`);
  for (let f = 0; f < clip.frames.length; f++) {
    const values: string[] = [];
    tree.forEach((body, i) => {
      const pose = framePose(clip, f, body);
      if (i === 0) {
        values.push(cm(pose.x), cm(pose.y), number(0), number(degrees(pose.angle - body.spawnAngle)), number(0), number(0));
      } else {
        const parent = tree[body.parent]!;
        const relative = pose.angle - body.spawnAngle - (framePose(clip, f, parent).angle - parent.spawnAngle);
        values.push(number(degrees(relative)), number(0), number(0));
      }
    });
    lines.push(values.join(' '));
  }
  return `${lines.join('\n')}\n`;
}

const degrees = (radians: number) => (radians * 180) / Math.PI;

/** Where a leaf body ends, from its pivot: the outline point farthest from the pivot, at spawn. */
function endSite(spec: SkeletonSpec, body: TreeBody): { x: number; y: number } {
  const bodySpec = spec.bodies[body.index]!;
  const c = Math.cos(body.spawnAngle);
  const s = Math.sin(body.spawnAngle);
  let best = { x: 0, y: 0, d: -1 };
  for (const [lx, ly] of bodyOutline(bodySpec)) {
    const x = body.centre.x + c * lx - s * ly - body.pivot.x;
    const y = body.centre.y + s * lx + c * ly - body.pivot.y;
    const d = x * x + y * y;
    if (d > best.d) best = { x, y, d };
  }
  return { x: best.x, y: best.y };
}
