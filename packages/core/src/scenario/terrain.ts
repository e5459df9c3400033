import { cos, PI, sin } from '../math/detmath.js';
import { PHYSICS } from '../physics/constants.js';
import { createRng } from '../rng/factory.js';
import type { Terrain } from './scenario.js';

/**
 * One convex piece of ground: its top runs straight from (x0, y0) to
 * (x1, y1) and it reaches down to `bottom`. Pieces are sorted by x and do
 * not overlap; a riser (stairs) is the side of the taller neighbour.
 */
export interface GroundPiece {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
  bottom: number;
}

/** The ground of a terrain, as planck fixtures are made from it and as a clip carries it. */
export interface Ground {
  kind: Terrain['kind'];
  pieces: GroundPiece[];
}

const { groundStart, groundEnd, groundThickness } = PHYSICS;

/** A flat piece at height y from x0 to x1. */
const level = (x0: number, x1: number, y: number, bottom = y - groundThickness): GroundPiece => ({ x0, y0: y, x1, y1: y, bottom });

/** Builds the ground of a terrain: flat from the ground's start to `start`, the terrain, then flat to the ground's end. */
export function buildGround(terrain: Terrain): Ground {
  const pieces: GroundPiece[] = [];
  switch (terrain.kind) {
    case 'flat':
      pieces.push(level(groundStart, groundEnd, 0));
      break;
    case 'slope': {
      const radians = (terrain.angle * PI) / 180;
      const rise = (terrain.length * sin(radians)) / cos(radians);
      const end = terrain.start + terrain.length;
      pieces.push(level(groundStart, terrain.start, 0));
      pieces.push({ x0: terrain.start, y0: 0, x1: end, y1: rise, bottom: Math.min(0, rise) - groundThickness });
      pieces.push(level(end, groundEnd, rise));
      break;
    }
    case 'stairs': {
      const sign = terrain.direction === 'up' ? 1 : -1;
      pieces.push(level(groundStart, terrain.start, 0));
      for (let i = 1; i <= terrain.count; i++) {
        const x0 = terrain.start + (i - 1) * terrain.stepDepth;
        const last = i === terrain.count;
        pieces.push(level(x0, last ? groundEnd : x0 + terrain.stepDepth, sign * i * terrain.stepHeight));
      }
      break;
    }
    case 'rough': {
      const rng = createRng('seeded', terrain.seed);
      const spacing = terrain.wavelength / 2;
      const points = Math.max(1, Math.ceil(terrain.length / spacing));
      pieces.push(level(groundStart, terrain.start, 0));
      let x = terrain.start;
      let y = 0;
      for (let k = 1; k <= points; k++) {
        const nextX = terrain.start + k * spacing;
        // Back to 0 at the end, so the flat ground after it meets it.
        const nextY = k === points ? 0 : terrain.amplitude * (2 * rng.next() - 1);
        pieces.push({ x0: x, y0: y, x1: nextX, y1: nextY, bottom: Math.min(y, nextY) - groundThickness });
        x = nextX;
        y = nextY;
      }
      pieces.push(level(x, groundEnd, 0));
      break;
    }
    case 'gaps': {
      // Platforms reach below the pits' floor, so nothing in a pit slides under them.
      const bottom = -terrain.depth - groundThickness;
      let x = terrain.start;
      pieces.push(level(groundStart, x, 0, bottom));
      for (let i = 0; i < terrain.count; i++) {
        pieces.push(level(x, x + terrain.width, -terrain.depth, bottom));
        x += terrain.width;
        const last = i === terrain.count - 1;
        pieces.push(level(x, last ? groundEnd : x + terrain.spacing, 0, bottom));
        x += terrain.spacing;
      }
      break;
    }
  }
  return { kind: terrain.kind, pieces };
}

// The height under a point has a file of its own (no RNG, no zod): the rating page's players import it alone.
export { groundHeightAt } from './ground-height.js';
