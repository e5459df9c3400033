export * from './browser-pool.js';
export { EvaluationPool, PoolFailure, type EvaluateOptions, type PoolOptions } from '../pool.js';
export * from '../run-driver.js';
