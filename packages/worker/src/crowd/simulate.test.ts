import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runExperiment } from '@crowdanim/core/sim';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { publishSolutions } from '../cli/server-api.js';
import { startCrowdServer, type CrowdServer } from './server-process.js';
import { judge as defaultJudge } from './default-judge.js';
import { simulateCrowd } from './simulate.js';

const dir = mkdtempSync(join(tmpdir(), 'crowdanim-crowd-'));
let server: CrowdServer;
let url = '';

beforeAll(async () => {
  server = await startCrowdServer({ db: join(dir, 'crowd.db'), votes: 3 });
  url = server.url;
  const run = runExperiment({ population: 4, generations: 1, episodeSeconds: 1 });
  const outcomes = await publishSolutions(url, run.hallOfFame.slice(0, 3).map((solution) => ({ config: run.config, solution })), { simulated: true });
  expect(outcomes.every((o) => o.accepted)).toBe(true);
});

afterAll(async () => {
  await server?.stop();
  rmSync(dir, { recursive: true, force: true });
});

describe('simulated crowd', () => {
  it('votes through the API as its judge says, marked as simulated, until nothing is left', async () => {
    const report = await simulateCrowd({ server: url, raters: 4, noise: 0, judge: () => 1, seed: 1, maxVotes: 4 });
    expect(report).toMatchObject({ votes: 4, yes: 4, raters: 4 });
    const rest = await simulateCrowd({ server: url, raters: 4, noise: 0.5, judge: () => 1, seed: 2 });
    // 3 solutions x 3 votes in all; label noise 0.5 flips about half.
    expect(report.votes + rest.votes).toBe(9);
    const stats = (await (await fetch(`${url}/api/stats`)).json()) as { simulation: boolean; ratings: number; simulatedRatings: number; complete: number };
    expect(stats).toMatchObject({ simulation: true, ratings: 9, simulatedRatings: 9, complete: 3 });
    const list = (await (await fetch(`${url}/api/solutions?sort=recent`)).json()) as { items: { votes: number }[] };
    expect(list.items.map((i) => i.votes)).toEqual([3, 3, 3]);
  });

  it('ships a default judge that prefers an upright, calm motion to a fallen one', () => {
    const skeleton = { bodies: [{ name: 'torso' }, { name: 'leg' }], joints: [{ name: 'hip', parent: 'torso', child: 'leg' }], pelvis: 'torso', pelvisMinHeight: 0.8 };
    const frames = (fallen: boolean): [number, number, number][][] =>
      Array.from({ length: 60 }, (_, f) => [
        [f * 0.02, fallen ? 0.3 : 1.2, fallen ? 1.5 : 0],
        [f * 0.02, 0.5, fallen ? (f % 2) * 1.2 : 0.1],
      ]);
    const upright = defaultJudge({ fps: 30, bodyNames: ['torso', 'leg'], frames: frames(false) }, skeleton);
    const fallen = defaultJudge({ fps: 30, bodyNames: ['torso', 'leg'], frames: frames(true) }, skeleton);
    expect(upright).toBeGreaterThan(0.5);
    expect(fallen).toBeLessThan(0.1);
  });
});
