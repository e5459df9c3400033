// @crowdanim/core: everything. Lighter entry points: ./schema.ts and ./clip.ts
// (no tfjs, no planck) and ./sim.ts (no tfjs).
export * from './sim.js';
export * from './math/detmath.js';
export * from './controller/tfjs-model.js';
export * from './critic/train.js';
