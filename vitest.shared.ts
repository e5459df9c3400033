import type { ViteUserConfig } from 'vitest/config';

/** Test settings every Node package shares; each package's vitest.config.ts starts from these. */
export const nodePackageTests: ViteUserConfig['test'] = {
  include: ['src/**/*.test.ts', 'test/**/*.test.ts'],
  testTimeout: 120_000,
  hookTimeout: 120_000,
  // Simulation tests are CPU-bound; two forks match the two cores here.
  pool: 'forks',
  maxWorkers: 2,
};
