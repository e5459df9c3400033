/**
 * `Math.random` behind the Rng interface, for quick interactive runs.
 *
 * NOT reproducible: Math.random cannot be seeded and its internal state
 * (xorshift128+ in V8) is not observable, so `getState()` returns just
 * `{ kind: 'builtin' }` and restoring that state yields a fresh, unrelated
 * builtin generator. Runs that must replay or resume bit-identically have to
 * use 'seeded' or 'chaos'.
 */
import type { Rng, RngState } from './types.js';

const BUILTIN_STATE: RngState = { kind: 'builtin' };

export function createBuiltinRng(): Rng {
  return {
    kind: 'builtin',
    next: () => Math.random(),
    getState: (): RngState => ({ ...BUILTIN_STATE }),
  };
}
