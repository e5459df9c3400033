import type { BodySpec, Vec2Spec } from '@crowdanim/core-src/skeleton/spec.js';

/** The editor's grid (m): positions and sizes snap to it while snapping is on. */
export const GRID_M = 0.1;
/** The smallest body side (m) a drag makes; smaller drags make no body. */
export const MIN_SIZE_M = 0.02;

/**
 * A value rounded to the grid, without binary noise (0.30000000000000004
 * would be saved in a file and shown in a field as is).
 */
export function snap(value: number, grid = GRID_M): number {
  return roundTo(Math.round(value / grid) * grid);
}

/** Rounded to 1e-6 m, the precision the editor keeps: drags make no 17-digit numbers. */
export function roundTo(value: number, digits = 6): number {
  const f = 10 ** digits;
  const r = Math.round(value * f) / f;
  return Object.is(r, -0) ? 0 : r;
}

/** Half the body's extent along its own x and y (m): a capsule's caps included. */
export function halfExtents(body: BodySpec): { hx: number; hy: number } {
  return body.shape === 'box' ? { hx: body.width / 2, hy: body.height / 2 } : { hx: body.radius, hy: body.length / 2 + body.radius };
}

/** A world point in the body's own frame. */
export function toLocal(body: BodySpec, point: Vec2Spec): Vec2Spec {
  const dx = point.x - body.position.x;
  const dy = point.y - body.position.y;
  const c = Math.cos(body.angle);
  const s = Math.sin(body.angle);
  return { x: c * dx + s * dy, y: -s * dx + c * dy };
}

/** A point of the body's own frame in the world. */
export function toWorld(body: BodySpec, local: Vec2Spec): Vec2Spec {
  const c = Math.cos(body.angle);
  const s = Math.sin(body.angle);
  return { x: body.position.x + c * local.x - s * local.y, y: body.position.y + s * local.x + c * local.y };
}

/** Whether a world point lies on the body's outline (a capsule as its true rounded shape), with `slack` metres to spare. */
export function pointOnBody(body: BodySpec, point: Vec2Spec, slack = 0): boolean {
  const p = toLocal(body, point);
  if (body.shape === 'box') return Math.abs(p.x) <= body.width / 2 + slack && Math.abs(p.y) <= body.height / 2 + slack;
  const half = body.length / 2;
  const dy = Math.max(0, Math.abs(p.y) - half);
  return p.x * p.x + dy * dy <= (body.radius + slack) ** 2;
}

/** The body's lowest point in the world (m). */
export function bottomOf(body: BodySpec): number {
  const { hx, hy } = halfExtents(body);
  if (body.shape === 'capsule') {
    // The segment's lower end less the radius.
    const half = body.length / 2;
    return body.position.y - Math.abs(Math.cos(body.angle)) * half - body.radius;
  }
  return body.position.y - Math.abs(Math.sin(body.angle)) * hx - Math.abs(Math.cos(body.angle)) * hy;
}

/** The body's highest point in the world (m). */
export function topOf(body: BodySpec): number {
  return 2 * body.position.y - bottomOf(body);
}

/**
 * The body a drag's rectangle (two corners, world m) makes: a box of that
 * size, or a capsule along the rectangle's longer side (radius half the
 * shorter side). Undefined when a side is under MIN_SIZE_M.
 */
export function bodyFromRectangle(shape: 'box' | 'capsule', a: Vec2Spec, b: Vec2Spec): Pick<BodySpec, 'shape' | 'position' | 'angle'> & ({ shape: 'box'; width: number; height: number } | { shape: 'capsule'; radius: number; length: number }) | undefined {
  const width = roundTo(Math.abs(b.x - a.x));
  const height = roundTo(Math.abs(b.y - a.y));
  if (width < MIN_SIZE_M || height < MIN_SIZE_M) return undefined;
  const position = { x: roundTo((a.x + b.x) / 2), y: roundTo((a.y + b.y) / 2) };
  if (shape === 'box') return { shape, position, angle: 0, width, height };
  const along = Math.max(width, height);
  const across = Math.min(width, height);
  const radius = roundTo(across / 2);
  const length = roundTo(Math.max(MIN_SIZE_M, along - across));
  return { shape, position, angle: width > height ? roundTo(Math.PI / 2) : 0, radius, length };
}

/** The angle (rad) of `point` around `centre`, measured from straight up, counter-clockwise. */
export function angleFromUp(centre: Vec2Spec, point: Vec2Spec): number {
  return Math.atan2(-(point.x - centre.x), point.y - centre.y);
}
