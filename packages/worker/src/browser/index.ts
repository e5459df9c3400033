export * from './browser-pool.js';
