import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['src/**/*.test.ts', 'test/**/*.test.ts'],
    testTimeout: 120_000,
    hookTimeout: 120_000,
    // Simulation tests are CPU-bound; two forks match the two cores here.
    pool: 'forks',
    maxWorkers: 2,
  },
});
