import { defineConfig } from 'vitest/config';

// One run over every package's own vitest config, so `pnpm test` gives one report.
export default defineConfig({
  test: {
    projects: ['packages/*/vitest.config.ts'],
  },
});
