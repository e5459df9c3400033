import { readFileSync } from 'node:fs';
import { defineConfig } from '@playwright/test';
import { BASE_URL, CROWD_LOOP_CRITIC, CROWD_LOOP_PORT, CROWD_LOOP_URL, PAIRS_PORT, PORT, temporaryDatabase } from './support/servers.js';

/**
 * The real server (packages/server) on a fresh temporary database, serving
 * the built client (packages/client/dist: run `pnpm build` first), driven by
 * Debian's Chromium: Playwright's own browser download cannot work here.
 * A second server, with a critic that retrains after a dozen ratings, is
 * the crowd loop's (tests/crowd-loop.spec.ts); a third, whose every task is
 * a pair, the pair tasks' (tests/pairs.spec.ts). The three start together.
 * The other two give single tasks only (the server's default makes half of
 * them pairs).
 */
const launch = JSON.parse(readFileSync(new URL('../scripts/chromium.json', import.meta.url), 'utf8')) as { executablePath: string; args: string[] };

const server = (port: number, env: Record<string, string>) => ({
  command: 'node --import tsx src/main.ts',
  cwd: '../packages/server',
  url: `http://127.0.0.1:${port}/api/health`,
  reuseExistingServer: false,
  timeout: 120_000,
  stdout: 'ignore' as const,
  stderr: 'pipe' as const,
  env: { PORT: String(port), HOST: '127.0.0.1', CROWDANIM_LOG_LEVEL: 'warn', ...env },
});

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
  webServer: [
    server(PORT, {
      CROWDANIM_DB: temporaryDatabase('e2e'),
      // Two votes complete a solution, so the "nothing left" state is quick to reach.
      CROWDANIM_TARGET_VOTES: '2',
      // Each test's rater may leave with two open tasks (the one on screen and the one fetched ahead); a
      // short lease hands their slots back while the suite runs, instead of after the default 10 minutes.
      CROWDANIM_LEASE_S: '90',
      // The tests create many raters from one address.
      CROWDANIM_RATE_RATER_CREATION: '0',
      // Gold checks are random; the tests count votes (server tests cover gold checks).
      CROWDANIM_GOLD_RATE: '0',
      CROWDANIM_PAIR_SHARE: '0',
    }),
    server(CROWD_LOOP_PORT, {
      CROWDANIM_DB: temporaryDatabase('crowd-loop'),
      CROWDANIM_DEMO: '1',
      CROWDANIM_TARGET_VOTES: '2',
      CROWDANIM_GOLD_RATE: '0',
      // No rate limits: three raters and a studio from one address, as fast as the browser goes.
      CROWDANIM_RATE_IP: '0',
      CROWDANIM_RATE_RATER: '0',
      CROWDANIM_RATE_RATER_CREATION: '0',
      CROWDANIM_RATE_UPLOAD: '0',
      CROWDANIM_CRITIC_RETRAIN_RATINGS: String(CROWD_LOOP_CRITIC.retrainRatings),
      CROWDANIM_CRITIC_MIN_SOLUTIONS: String(CROWD_LOOP_CRITIC.minSolutions),
      CROWDANIM_CRITIC_MIN_VOTES: String(CROWD_LOOP_CRITIC.minVotes),
      CROWDANIM_PAIR_SHARE: '0',
    }),
    server(PAIRS_PORT, {
      CROWDANIM_DB: temporaryDatabase('pairs'),
      CROWDANIM_DEMO: '1',
      CROWDANIM_PAIR_SHARE: '1',
      CROWDANIM_GOLD_RATE: '0',
      CROWDANIM_LEASE_S: '90',
      CROWDANIM_RATE_IP: '0',
      CROWDANIM_RATE_RATER: '0',
      CROWDANIM_RATE_RATER_CREATION: '0',
    }),
  ],
});
