export * from './protocol.js';
export * from './evaluator.js';
export * from './pool.js';
export * from './run-driver.js';
