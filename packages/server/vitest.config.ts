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
  },
});
