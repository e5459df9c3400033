import { findBody, sideOf, type EditorDoc } from './doc';
import { bodyHandles, childDirection, HANDLE_RADIUS_PX, JOINT_RADIUS_PX, limitHandle } from './draw';
import { pointOnBody } from './geometry';
import type { Selection } from './selection';
import { toWorldPoint, type EditorView } from './view';

/** What lies under a canvas point (CSS px), handles of the selection first, then joints, then bodies front to back. */
export type Hit =
  | { kind: 'none' }
  | { kind: 'body'; name: string }
  | { kind: 'joint'; name: string }
  | { kind: 'resize' | 'rotate'; name: string }
  | { kind: 'limit'; name: string; which: 'lower' | 'upper' };

const near = (a: { x: number; y: number }, x: number, y: number, r: number) => (a.x - x) ** 2 + (a.y - y) ** 2 <= r * r;

export function hitTest(doc: EditorDoc, view: EditorView, selection: Selection, x: number, y: number): Hit {
  const grab = HANDLE_RADIUS_PX + 3;
  if (selection.kind === 'body') {
    const body = findBody(doc, selection.name);
    if (body) {
      const { resize, rotate } = bodyHandles(view, body);
      if (near(resize, x, y, grab)) return { kind: 'resize', name: body.name };
      if (near(rotate, x, y, grab)) return { kind: 'rotate', name: body.name };
    }
  }
  if (selection.kind === 'joint') {
    const joint = doc.joints.find((j) => j.name === selection.name);
    const child = joint && findBody(doc, joint.child);
    if (joint && child) {
      if (near(limitHandle(view, joint, child, joint.upperAngle), x, y, grab)) return { kind: 'limit', name: joint.name, which: 'upper' };
      if (near(limitHandle(view, joint, child, joint.lowerAngle), x, y, grab)) return { kind: 'limit', name: joint.name, which: 'lower' };
    }
  }
  for (let i = doc.joints.length - 1; i >= 0; i--) {
    const joint = doc.joints[i]!;
    const p = { x: view.originX + joint.anchor.x * view.scale, y: view.originY - joint.anchor.y * view.scale };
    if (near(p, x, y, JOINT_RADIUS_PX + 2)) return { kind: 'joint', name: joint.name };
  }
  const world = toWorldPoint(view, x, y);
  // Front to back: the near side (`_right` and unsided) over the far one, later bodies over earlier.
  const rank = (name: string) => (sideOf(name) === 'left' ? 0 : sideOf(name) === 'right' ? 2 : 1);
  const order = doc.bodies.map((b, i) => ({ b, i })).sort((p, q) => rank(q.b.name) - rank(p.b.name) || q.i - p.i);
  for (const { b } of order) if (pointOnBody(b, world, 2 / view.scale)) return { kind: 'body', name: b.name };
  return { kind: 'none' };
}

/** The limit angle (rad) a limit handle dragged to canvas (x, y) asks for: the turn from the child direction, within ±π. */
export function limitAngleAt(doc: EditorDoc, view: EditorView, jointName: string, x: number, y: number): number | undefined {
  const joint = doc.joints.find((j) => j.name === jointName);
  const child = joint && findBody(doc, joint.child);
  if (!joint || !child) return undefined;
  const dir = childDirection(joint, child);
  const a = { x: view.originX + joint.anchor.x * view.scale, y: view.originY - joint.anchor.y * view.scale };
  const pointer = Math.atan2(-(y - a.y), x - a.x); // world angle of the pointer around the anchor
  let turn = pointer - Math.atan2(dir.y, dir.x);
  while (turn > Math.PI) turn -= 2 * Math.PI;
  while (turn < -Math.PI) turn += 2 * Math.PI;
  return turn;
}
