import type { BodySpec } from './spec.js';

const HALF_SQRT3 = Math.sqrt(3) / 2;

/**
 * A body's outline in its own coordinates, as the physics collides it and
 * exports draw it: a box's four corners, or a capsule as one convex
 * octagon, the rectangle plus each end cap approximated by the points at
 * 0°, 60°, 120° and 180° of its half circle (within 13% of the radius of a
 * true cap; one fixture instead of a box and two circles makes contacts
 * several times cheaper). Counter-clockwise.
 */
export function bodyOutline(spec: BodySpec): [number, number][] {
  if (spec.shape === 'box') {
    const w = spec.width / 2;
    const h = spec.height / 2;
    return [
      [-w, -h],
      [w, -h],
      [w, h],
      [-w, h],
    ];
  }
  const r = spec.radius;
  const top = spec.length / 2;
  const capX = r / 2;
  const capY = r * HALF_SQRT3;
  return [
    [r, -top],
    [r, top],
    [capX, top + capY],
    [-capX, top + capY],
    [-r, top],
    [-r, -top],
    [-capX, -top - capY],
    [capX, -top - capY],
  ];
}

/** Which side a body is on, by its name ("thigh_left", "shin_r"): players and posters paint the far (left) side first and lighter. */
export function bodySide(name: string): 'left' | 'right' | 'centre' {
  if (/(^|_)(left|l)($|_)/.test(name)) return 'left';
  if (/(^|_)(right|r)($|_)/.test(name)) return 'right';
  return 'centre';
}
