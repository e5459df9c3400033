import react from '@vitejs/plugin-react';
import { defineConfig } from 'vitest/config';
import { coreSource } from './vite.config';

export default defineConfig({
  plugins: [react()],
  resolve: { alias: [coreSource] },
  test: {
    name: '@crowdanim/client',
    environment: 'happy-dom',
    include: ['src/**/*.test.{ts,tsx}', 'test/**/*.test.{ts,tsx}'],
    setupFiles: ['./test/setup.ts'],
    testTimeout: 20_000,
    // Every project in the root run must agree on this (vitest groups projects by it).
    maxWorkers: 2,
  },
});
