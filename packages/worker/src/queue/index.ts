// @crowdanim/worker/queue (Node only): evaluation through a BullMQ queue on Redis.
export * from './protocol.js';
export * from './connection.js';
export * from './queue-pool.js';
export * from './serve.js';
export * from './redis-server.js';
