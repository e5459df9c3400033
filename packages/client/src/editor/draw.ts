import type { BodySpec, JointSpec } from '@crowdanim/core-src/skeleton/spec.js';
import type { Draw2D } from '../clip/render';
import { disconnectedBodies, findBody, sideOf, type EditorDoc } from './doc';
import { GRID_M, halfExtents, toWorld } from './geometry';
import type { Selection } from './selection';
import { toScreen, type EditorView } from './view';

const COLOURS = {
  background: '#f7f9fc',
  grid: '#e3e9f1',
  gridMetre: '#c8d3e0',
  ground: '#d9cfbd',
  groundLine: '#6b5d48',
  body: '#2f6da3',
  bodyFar: '#9bbbe0',
  outline: '#0f2035',
  selected: '#d9480f',
  problem: '#c92a2a',
  joint: '#ffffff',
  limit: 'rgba(217, 72, 15, 0.18)',
  preview: 'rgba(47, 109, 163, 0.35)',
} as const;

/** Canvas-pixel radius of a joint's dot and of a handle. */
export const JOINT_RADIUS_PX = 6;
export const HANDLE_RADIUS_PX = 7;
/** How far (CSS px) from its body a rotate handle sits, and the radius of a joint's limit arc. */
export const ROTATE_HANDLE_PX = 28;
export const LIMIT_ARC_PX = 46;

/** What the canvas shows besides the doc: the selection, problems, a drag in progress. */
export interface Overlay {
  selection: Selection;
  /** Bodies and joints with a failing check. */
  problems: { bodies: ReadonlySet<string>; joints: ReadonlySet<string> };
  /** A body being dragged out, or a joint being dragged from a body to the pointer (world m). */
  preview?: { kind: 'rectangle'; shape: 'box' | 'capsule'; a: { x: number; y: number }; b: { x: number; y: number } } | { kind: 'link'; from: { x: number; y: number }; to: { x: number; y: number } };
}

/** Paths a body's outline (world m) on the canvas: a box, or a capsule as a rounded rectangle. */
function traceBody(ctx: Draw2D, view: EditorView, body: BodySpec): void {
  const { hx, hy } = halfExtents(body);
  const c = toScreen(view, body.position);
  ctx.save();
  ctx.translate(c.x, c.y);
  ctx.rotate(-body.angle);
  ctx.beginPath();
  const w = hx * view.scale;
  const h = hy * view.scale;
  if (body.shape === 'box') ctx.rect(-w, -h, 2 * w, 2 * h);
  else {
    const r = body.radius * view.scale;
    const half = (body.length / 2) * view.scale;
    ctx.moveTo(r, -half);
    ctx.lineTo(r, half);
    ctx.arc(0, half, r, 0, Math.PI);
    ctx.lineTo(-r, -half);
    ctx.arc(0, -half, r, Math.PI, 2 * Math.PI);
    ctx.closePath();
  }
  ctx.restore();
}

/** The direction (unit, world) from a joint's anchor to its child's centre; straight down when they coincide. */
export function childDirection(joint: JointSpec, child: BodySpec): { x: number; y: number } {
  const dx = child.position.x - joint.anchor.x;
  const dy = child.position.y - joint.anchor.y;
  const d = Math.hypot(dx, dy);
  return d < 1e-6 ? { x: 0, y: -1 } : { x: dx / d, y: dy / d };
}

/** Where a limit's handle sits on the canvas: the child direction turned by the limit angle, LIMIT_ARC_PX from the anchor. */
export function limitHandle(view: EditorView, joint: JointSpec, child: BodySpec, angle: number): { x: number; y: number } {
  const dir = childDirection(joint, child);
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const turned = { x: c * dir.x - s * dir.y, y: s * dir.x + c * dir.y };
  const a = toScreen(view, joint.anchor);
  return { x: a.x + turned.x * LIMIT_ARC_PX, y: a.y - turned.y * LIMIT_ARC_PX };
}

/** A body's handles on the canvas: its top-right corner (resize) and a knob above it (rotate). */
export function bodyHandles(view: EditorView, body: BodySpec): { resize: { x: number; y: number }; rotate: { x: number; y: number } } {
  const { hx, hy } = halfExtents(body);
  const resize = toScreen(view, toWorld(body, { x: hx, y: hy }));
  const top = toWorld(body, { x: 0, y: hy + ROTATE_HANDLE_PX / view.scale });
  return { resize, rotate: toScreen(view, top) };
}

/** Draws the editor's stage: grid, ground, bodies (the far side lighter, behind), joints, the selection's handles. */
export function drawEditor(ctx: Draw2D, width: number, height: number, view: EditorView, doc: EditorDoc, overlay: Overlay): void {
  ctx.fillStyle = COLOURS.background;
  ctx.fillRect(0, 0, width, height);

  // The grid: a line every GRID_M, darker every metre (when lines are at least 6 px apart).
  const step = GRID_M * view.scale;
  if (step >= 6) {
    const first = Math.ceil(-view.originX / step);
    const last = Math.floor((width - view.originX) / step);
    for (let i = first; i <= last; i++) {
      const x = view.originX + i * step;
      ctx.strokeStyle = i % 10 === 0 ? COLOURS.gridMetre : COLOURS.grid;
      ctx.beginPath();
      ctx.moveTo(x, 0);
      ctx.lineTo(x, height);
      ctx.stroke();
    }
    const top = Math.ceil((view.originY - height) / step);
    const bottom = Math.floor(view.originY / step);
    for (let i = top; i <= bottom; i++) {
      const y = view.originY - i * step;
      ctx.strokeStyle = i % 10 === 0 ? COLOURS.gridMetre : COLOURS.grid;
      ctx.beginPath();
      ctx.moveTo(0, y);
      ctx.lineTo(width, y);
      ctx.stroke();
    }
  }
  // The ground: y = 0 and below.
  ctx.fillStyle = COLOURS.ground;
  ctx.fillRect(0, view.originY, width, Math.max(0, height - view.originY));
  ctx.strokeStyle = COLOURS.groundLine;
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(0, view.originY);
  ctx.lineTo(width, view.originY);
  ctx.stroke();
  ctx.lineWidth = 1;

  const disconnected = disconnectedBodies(doc);
  const rank = (b: BodySpec) => (sideOf(b.name) === 'left' ? 0 : sideOf(b.name) === 'right' ? 2 : 1);
  const order = [...doc.bodies].sort((a, b) => rank(a) - rank(b));
  const selectedBodies = new Set(overlay.selection.kind === 'body' ? [overlay.selection.name] : []);
  for (const body of order) {
    traceBody(ctx, view, body);
    ctx.globalAlpha = sideOf(body.name) === 'left' ? 0.55 : 0.9;
    ctx.fillStyle = sideOf(body.name) === 'left' ? COLOURS.bodyFar : COLOURS.body;
    ctx.fill();
    ctx.globalAlpha = 1;
    const problem = overlay.problems.bodies.has(body.name);
    ctx.strokeStyle = selectedBodies.has(body.name) ? COLOURS.selected : problem ? COLOURS.problem : COLOURS.outline;
    ctx.lineWidth = selectedBodies.has(body.name) || problem ? 2.5 : 1;
    ctx.setLineDash(disconnected.has(body.name) && doc.bodies.length > 1 ? [6, 4] : []);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.lineWidth = 1;
    if (body.name === doc.pelvis || doc.feet.includes(body.name)) {
      const c = toScreen(view, body.position);
      ctx.fillStyle = COLOURS.outline;
      ctx.font = '11px system-ui, sans-serif';
      ctx.fillText(body.name === doc.pelvis ? 'pelvis' : 'foot', c.x + 4, c.y - 4);
    }
  }

  for (const joint of doc.joints) {
    const a = toScreen(view, joint.anchor);
    const selected = overlay.selection.kind === 'joint' && overlay.selection.name === joint.name;
    const child = findBody(doc, joint.child);
    if (selected && child) {
      const dir = childDirection(joint, child);
      const base = Math.atan2(-dir.y, dir.x); // canvas angle of the child direction (y down)
      ctx.fillStyle = COLOURS.limit;
      ctx.beginPath();
      ctx.moveTo(a.x, a.y);
      // Canvas angles turn clockwise; joint angles counter-clockwise.
      ctx.arc(a.x, a.y, LIMIT_ARC_PX, base - joint.upperAngle, base - joint.lowerAngle);
      ctx.closePath();
      ctx.fill();
      for (const angle of [joint.lowerAngle, joint.upperAngle]) {
        const h = limitHandle(view, joint, child, angle);
        ctx.strokeStyle = COLOURS.selected;
        ctx.beginPath();
        ctx.moveTo(a.x, a.y);
        ctx.lineTo(h.x, h.y);
        ctx.stroke();
        handle(ctx, h.x, h.y);
      }
    }
    ctx.beginPath();
    ctx.arc(a.x, a.y, JOINT_RADIUS_PX, 0, 2 * Math.PI);
    ctx.fillStyle = COLOURS.joint;
    ctx.fill();
    ctx.strokeStyle = selected ? COLOURS.selected : overlay.problems.joints.has(joint.name) ? COLOURS.problem : COLOURS.outline;
    ctx.lineWidth = selected ? 2.5 : 1.5;
    ctx.stroke();
    ctx.lineWidth = 1;
  }

  if (overlay.selection.kind === 'body') {
    const body = findBody(doc, overlay.selection.name);
    if (body) {
      const { resize, rotate } = bodyHandles(view, body);
      const c = toScreen(view, body.position);
      ctx.strokeStyle = COLOURS.selected;
      ctx.beginPath();
      ctx.moveTo(c.x, c.y);
      ctx.lineTo(rotate.x, rotate.y);
      ctx.stroke();
      handle(ctx, resize.x, resize.y);
      handle(ctx, rotate.x, rotate.y, true);
    }
  }

  const preview = overlay.preview;
  if (preview?.kind === 'rectangle') {
    const a = toScreen(view, preview.a);
    const b = toScreen(view, preview.b);
    ctx.fillStyle = COLOURS.preview;
    ctx.strokeStyle = COLOURS.outline;
    ctx.setLineDash([4, 3]);
    ctx.fillRect(Math.min(a.x, b.x), Math.min(a.y, b.y), Math.abs(b.x - a.x), Math.abs(b.y - a.y));
    ctx.strokeRect(Math.min(a.x, b.x), Math.min(a.y, b.y), Math.abs(b.x - a.x), Math.abs(b.y - a.y));
    ctx.setLineDash([]);
  } else if (preview?.kind === 'link') {
    const a = toScreen(view, preview.from);
    const b = toScreen(view, preview.to);
    ctx.strokeStyle = COLOURS.selected;
    ctx.setLineDash([5, 4]);
    ctx.beginPath();
    ctx.moveTo(a.x, a.y);
    ctx.lineTo(b.x, b.y);
    ctx.stroke();
    ctx.setLineDash([]);
    handle(ctx, b.x, b.y);
  }
}

function handle(ctx: Draw2D, x: number, y: number, round = false): void {
  ctx.fillStyle = '#ffffff';
  ctx.strokeStyle = COLOURS.selected;
  ctx.lineWidth = 2;
  ctx.beginPath();
  if (round) ctx.arc(x, y, HANDLE_RADIUS_PX - 1, 0, 2 * Math.PI);
  else ctx.rect(x - HANDLE_RADIUS_PX + 1, y - HANDLE_RADIUS_PX + 1, 2 * HANDLE_RADIUS_PX - 2, 2 * HANDLE_RADIUS_PX - 2);
  ctx.fill();
  ctx.stroke();
  ctx.lineWidth = 1;
}
