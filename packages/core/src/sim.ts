// Entry point @crowdanim/core/sim: simulation, optimisation and runs without
// tfjs (workers and the server's re-simulation load this, not the main entry).
export * from './schema.js';
export * from './clip.js';
export * from './rng/index.js';
export * from './optim/index.js';
export * from './physics/world.js';
export * from './physics/drop-test.js';
export * from './controller/kernel.js';
export * from './episode/episode.js';
export * from './episode/live.js';
export * from './run/run.js';
export * from './run/local.js';
export * from './run/drive.js';
