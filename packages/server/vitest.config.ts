import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    name: '@crowdanim/server',
    include: ['src/**/*.test.ts'],
    testTimeout: 60_000,
    hookTimeout: 60_000,
    // Tests start worker threads and child processes; two forks match the two cores here.
    pool: 'forks',
    maxWorkers: 2,
    env: { NODE_ENV: 'test' },
    // One real PostgreSQL server for the run (the API tests run on it and on SQLite): started here, stopped at the end.
    globalSetup: ['src/test-support/pg-global-setup.ts'],
    // Every answer the API tests get is held to the HTTP contract (src/test-support/contract-check.ts).
    setupFiles: ['src/test-support/contract-setup.ts'],
  },
});
