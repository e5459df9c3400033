import type { Ground } from './terrain.js';

/**
 * The ground's height at x: the top of the piece under it, the ends of the
 * ground continuing flat (0 for a ground without pieces). Pieces are sorted
 * and do not overlap, so a binary search finds the piece. Imports nothing
 * that runs, so that a page that only plays clips can use it without
 * terrain.ts's RNG and its zod schema.
 */
export function groundHeightAt(ground: Ground, x: number): number {
  const { pieces } = ground;
  const first = pieces[0];
  const last = pieces[pieces.length - 1];
  if (!first || !last) return 0;
  if (x <= first.x0) return first.y0;
  if (x >= last.x1) return last.y1;
  let lo = 0;
  let hi = pieces.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (pieces[mid]!.x0 <= x) lo = mid;
    else hi = mid - 1;
  }
  const piece = pieces[lo]!;
  if (piece.y0 === piece.y1) return piece.y0;
  return piece.y0 + ((piece.y1 - piece.y0) * (x - piece.x0)) / (piece.x1 - piece.x0);
}
