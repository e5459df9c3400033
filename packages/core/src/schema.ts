// Entry point @crowdanim/core/schema: configs, SkeletonSpec and the built-in
// skeletons, without tfjs or planck, for code that must stay small.
export * from './skeleton/spec.js';
export * from './skeleton/registry.js';
export * from './skeleton/outline.js';
export * from './config/experiment.js';
// The optimiser registry (already a dependency of the config's validation) and its parameters as form fields.
export { optimizers } from './optim/registry.js';
export type { AnyOptimizer } from './optim/registry.js';
export * from './optim/param-fields.js';
export * from './fitness/terms.js';
export * from './fitness/presets.js';
export * from './observation/observation.js';
export * from './controller/layout.js';
export * from './controller/genome.js';
export * from './controller/actuation.js';
export * from './physics/constants.js';
export * from './scenario/scenario.js';
export * from './scenario/terrain.js';
export * from './scenario/pushes.js';
export * from './critic/features.js';
export * from './critic/model.js';
export type * from './api/contract.js';
export * from './api/seeds.js';
export * from './validation/format-issues.js';
export * from './skeleton/templates.js';
export * from './gait/body-plan.js';
export * from './gait/report.js';
export * from './gait/cycle.js';
export * from './gait/verdict.js';
export * from './gait/mirror.js';
export * from './controller/clock.js';
export * from './run/records.js';
export * from './run/result-file.js';
