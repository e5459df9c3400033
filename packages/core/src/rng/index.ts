export type { Rng, RngKind, RngState } from './types.js';
export { createRng, restoreRng, RNG_KINDS } from './factory.js';
export { rngStateSchema } from './schema.js';
export { gaussian, gaussianVector } from './gaussian.js';
export { createSeededRng, restoreSeededRng } from './seeded.js';
export { createChaosRng, restoreChaosRng } from './chaos.js';
export { createBuiltinRng } from './builtin.js';
