/** Creating and restoring generators by kind. */
import { createBuiltinRng } from './builtin.js';
import { createChaosRng, restoreChaosRng } from './chaos.js';
import { rngStateSchema } from './schema.js';
import { createSeededRng, restoreSeededRng } from './seeded.js';
import type { Rng, RngKind, RngState } from './types.js';
import { formatZodIssues } from '../validation/format-issues.js';

export const RNG_KINDS: readonly RngKind[] = ['builtin', 'seeded', 'chaos'];

/**
 * A new generator. `seed` must be a safe integer for 'seeded' and 'chaos'
 * (all 53 bits are used); 'builtin' ignores it and is not reproducible.
 */
export function createRng(kind: RngKind, seed: number): Rng {
  switch (kind) {
    case 'builtin':
      return createBuiltinRng();
    case 'seeded':
      return createSeededRng(seed);
    case 'chaos':
      return createChaosRng(seed);
    default:
      throw new Error(`unknown rng kind ${JSON.stringify(kind)}; known: ${RNG_KINDS.join(', ')}`);
  }
}

/**
 * A generator that continues exactly where `state` was taken (validated with
 * rngStateSchema). A 'builtin' state gives a fresh, unrelated Math.random
 * generator: builtin runs cannot be replayed.
 */
export function restoreRng(state: RngState): Rng {
  const parsed = rngStateSchema.safeParse(state);
  if (!parsed.success) {
    throw new Error(`invalid rng state: ${formatZodIssues(parsed.error)}`);
  }
  const s = parsed.data;
  switch (s.kind) {
    case 'builtin':
      return createBuiltinRng();
    case 'seeded':
      return restoreSeededRng(s.words);
    case 'chaos':
      return restoreChaosRng(s);
  }
}
