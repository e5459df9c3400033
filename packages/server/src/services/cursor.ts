import { CURSOR_PATTERN } from '@crowdanim/core/api';
import { NO_COMPARISON, type SortKey } from '../repositories/solutions.js';

/**
 * Page cursors: the key columns of the last row shown,
 * `wilson_votes_fitness_id_comparison` (keyset pagination, stable while votes arrive),
 * in the form core's CURSOR_PATTERN documents. A cursor carries every
 * sort's key, so any cursor of that form is a position in every sort.
 */
export function encodeCursor(key: SortKey): string {
  return `${key.wilson}_${key.votes}_${key.fitness}_${key.id}_${key.comparison}`;
}

/** The position a cursor names; undefined when it is not of the documented form. */
export function decodeCursor(cursor: string): SortKey | undefined {
  if (!CURSOR_PATTERN.test(cursor)) return undefined;
  const [wilson, votes, fitness, id, comparison = NO_COMPARISON] = cursor.split('_').map(Number) as [number, number, number, number, number?];
  return { wilson, votes, fitness, id, comparison };
}
