import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { defineConfig } from '@playwright/test';

/**
 * The real server (packages/server) on a fresh temporary database, serving
 * the built client (packages/client/dist: run `pnpm build` first), driven by
 * Debian's Chromium: Playwright's own browser download cannot work here.
 */
const launch = JSON.parse(readFileSync(new URL('../scripts/chromium.json', import.meta.url), 'utf8')) as { executablePath: string; args: string[] };
const PORT = Number(process.env.E2E_PORT ?? 3917);
const BASE_URL = `http://127.0.0.1:${PORT}`;
const database = join(mkdtempSync(join(tmpdir(), 'crowdanim-e2e-')), 'e2e.db');

export default defineConfig({
  testDir: './tests',
  outputDir: './artifacts/results',
  timeout: 180_000,
  expect: { timeout: 30_000 },
  fullyParallel: false,
  workers: 1,
  retries: 0,
  reporter: [['list'], ['json', { outputFile: '../test-results/e2e.json' }]],
  use: {
    baseURL: BASE_URL,
    trace: 'retain-on-failure',
    launchOptions: { executablePath: process.env.CHROMIUM_PATH ?? launch.executablePath, args: launch.args },
  },
  webServer: {
    command: 'node --import tsx src/main.ts',
    cwd: '../packages/server',
    url: `${BASE_URL}/api/health`,
    reuseExistingServer: false,
    timeout: 120_000,
    stdout: 'ignore',
    stderr: 'pipe',
    env: {
      PORT: String(PORT),
      HOST: '127.0.0.1',
      CROWDANIM_DB: database,
      // Two votes complete a solution, so the "nothing left" state is quick to reach.
      CROWDANIM_TARGET_VOTES: '2',
      // The tests create many raters from one address.
      CROWDANIM_RATE_RATER_CREATION: '0',
      // Gold checks are random; the tests count votes (server tests cover gold checks).
      CROWDANIM_GOLD_RATE: '0',
      CROWDANIM_LOG_LEVEL: 'warn',
    },
  },
});
