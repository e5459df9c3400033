// @crowdanim/core: everything. Light entry points: ./schema.ts and ./clip.ts.
export * from './schema.js';
export * from './clip.js';
export * from './math/detmath.js';
export * from './rng/index.js';
export * from './optim/index.js';
export * from './physics/world.js';
export * from './controller/kernel.js';
export * from './controller/tfjs-model.js';
export * from './episode/episode.js';
export * from './run/run.js';
export * from './run/local.js';
