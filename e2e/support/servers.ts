import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

/**
 * The servers the e2e tests run against (playwright.config.ts starts them):
 * the shared one, and the crowd loop's own (tests/crowd-loop.spec.ts), each
 * on a fresh temporary database with the demo set.
 */
export const PORT = Number(process.env.E2E_PORT ?? 3917);
export const BASE_URL = `http://127.0.0.1:${PORT}`;

/**
 * The crowd loop's server: its critic retrains by itself after a dozen
 * ratings, so a test can watch the crowd's ratings become a critic. Its own
 * database, so the shared server's tests and its ratings do not meet.
 */
export const CROWD_LOOP_PORT = Number(process.env.E2E_CROWD_LOOP_PORT ?? PORT + 1);
export const CROWD_LOOP_URL = `http://127.0.0.1:${CROWD_LOOP_PORT}`;

/** The crowd loop server's retraining settings (the spec reads them back from GET /api/critic/status). */
export const CROWD_LOOP_CRITIC = {
  /** A critic after 12 new ratings (the default is 200). */
  retrainRatings: 12,
  /** The server's minimum (trainCritic's 5-fold metrics need 8); the demo set has 11 solutions to rate. */
  minSolutions: 8,
  /** One vote labels a solution: the raters of the test agree by construction. */
  minVotes: 1,
} as const;

/**
 * The pair tasks' server (tests/pairs.spec.ts): every new task is a pair
 * (CROWDANIM_PAIR_SHARE=1). The shared server gives single tasks only
 * (share 0), so the other specs' Yes / No flows stay as they were.
 */
export const PAIRS_PORT = Number(process.env.E2E_PAIRS_PORT ?? PORT + 2);
export const PAIRS_URL = `http://127.0.0.1:${PAIRS_PORT}`;

export const temporaryDatabase = (name: string): string => join(mkdtempSync(join(tmpdir(), `crowdanim-${name}-`)), `${name}.db`);
