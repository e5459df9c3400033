import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createRng, runExperiment } from '@crowdanim/core/sim';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { publishSolutions } from '../cli/server-api.js';
import { startCrowdServer, type CrowdServer } from './server-process.js';
import { judge as defaultJudge } from './default-judge.js';
import { pairChoice, simulateCrowd } from './simulate.js';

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

  it('answers pairs on a perceptual scale: the less bad of two bad motions, ties when the judge cannot tell', () => {
    const rng = createRng('seeded', 7);
    const picks = Array.from({ length: 400 }, () => pairChoice(0.05, 0.01, rng, 0));
    // logit 0.05 - logit 0.01 = 1.65: P(left) = 0.84 at τ = 1, although both would get a "no".
    const left = picks.filter((c) => c === 'left').length / picks.length;
    expect(left).toBeGreaterThan(0.76);
    expect(left).toBeLessThan(0.92);
    expect(pairChoice(0.3, 0.3, rng, 0)).toBe('tie');
    // Label noise 0.5 leaves a coin.
    const noisy = Array.from({ length: 400 }, () => pairChoice(0.9, 0.01, rng, 0.5)).filter((c) => c === 'left').length / 400;
    expect(noisy).toBeGreaterThan(0.4);
    expect(noisy).toBeLessThan(0.6);
  });

  it('answers pair tasks through the API when the server gives them', async () => {
    const pairServer = await startCrowdServer({ db: join(dir, 'pairs.db'), votes: 2, env: { CROWDANIM_PAIR_SHARE: '1' } });
    try {
      const run = runExperiment({ population: 4, generations: 1, episodeSeconds: 1 });
      await publishSolutions(pairServer.url, run.hallOfFame.slice(0, 3).map((solution) => ({ config: run.config, solution })), { simulated: true });
      const report = await simulateCrowd({ server: pairServer.url, raters: 4, noise: 0, judge: () => 0.5, seed: 3, pairs: true });
      // Three solutions, two comparisons each: three pairs, all of them ties for a judge that says 0.5 to everything;
      // then, with no pair left, the single tasks (two votes each).
      expect(report).toMatchObject({ votes: 9, pairVotes: 3 });
      const exported = (await (await fetch(`${pairServer.url}/api/export/pair-votes`)).json()) as { choice: string; simulated: boolean }[];
      expect(exported.map((v) => [v.choice, v.simulated])).toEqual([
        ['tie', true],
        ['tie', true],
        ['tie', true],
      ]);
    } finally {
      await pairServer.stop();
    }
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
