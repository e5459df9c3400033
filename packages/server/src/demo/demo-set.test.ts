import { decodeClip, decodeGenome, describeGait, findCycle, parseExperimentConfig, runEpisode, skeletonIdOf, skeletonSpecOf, builtInSkeletons } from '@crowdanim/core/sim';
import { pino } from 'pino';
import request from 'supertest';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ResimPool } from '../resim/pool.js';
import { makeSqliteApp } from '../test-support/harness.js';
import { loadDemoSet, readDemoSet } from './load.js';

const set = readDemoSet();

describe('the committed demo set', () => {
  it('has solutions for every built-in skeleton', () => {
    for (const id of Object.keys(builtInSkeletons)) {
      expect(set.solutions.filter((s) => s.skeleton === id).length, id).toBeGreaterThanOrEqual(3);
    }
    expect(set.command).toBe('pnpm seed:demo');
    // Gold checks of both classes ship with it.
    expect(set.solutions.filter((s) => s.gold === 'good').length).toBeGreaterThanOrEqual(1);
    expect(set.solutions.filter((s) => s.gold === 'poor').length).toBeGreaterThanOrEqual(1);
  });

  it('has motions worth rating: several walkers that walk 10 m in 10 s without falling, a hopper that hops on, a dinosaur that walks', () => {
    const walks = (skeleton: string, metres: number) =>
      set.solutions.filter((s) => s.skeleton === skeleton && s.claim !== undefined && s.claim.noFall && s.claim.minDistance >= metres);
    expect(walks('walker-v1', 10).length).toBeGreaterThanOrEqual(3);
    expect(walks('hopper-v1', 5).length).toBeGreaterThanOrEqual(1);
    expect(walks('dinosaur-v1', 5).length).toBeGreaterThanOrEqual(1);
    for (const s of set.solutions.filter((s) => s.claim)) expect(parseExperimentConfig(s.config).episodeSeconds, s.name).toBe(10);
  });

  it('has motions for the world: a stair climber and a walker that recovers from pushes, each walking 10 m without a fall', () => {
    const withScenario = (test: (scenario: { terrain?: { kind?: string }; pushes?: unknown[] }) => boolean) =>
      set.solutions.filter((s) => {
        const scenarios = (s.config as { scenarios?: { terrain?: { kind?: string }; pushes?: unknown[] }[] }).scenarios ?? [];
        return s.claim?.noFall === true && s.claim.minDistance >= 10 && scenarios.some(test);
      });
    expect(withScenario((scenario) => scenario.terrain?.kind === 'stairs')).toHaveLength(1);
    const pushed = withScenario((scenario) => (scenario.pushes?.length ?? 0) > 0);
    expect(pushed).toHaveLength(1);
    // Judged by its worse episode, so it walks whether or not it is shoved.
    expect(parseExperimentConfig(pushed[0]!.config).fitness.acrossScenarios).toBe('worst');
  });

  it.each(set.solutions.map((s) => [s.name, s] as const))('%s re-simulates to its stored fitness and keeps its claim', (_name, demo) => {
    const config = parseExperimentConfig(demo.config);
    expect(skeletonIdOf(config)).toBe(demo.skeleton);
    const episode = runEpisode(config, decodeGenome(demo.genome));
    expect(episode.fitness).toBe(demo.fitness);
    if (demo.claim) {
      expect(episode.terms.distance).toBeGreaterThanOrEqual(demo.claim.minDistance);
      if (demo.claim.noFall) expect(episode.terminated).toBe(false);
      const gait = describeGait(decodeClip(episode.clip), skeletonSpecOf(config), { terms: episode.terms });
      if (demo.claim.onFeet) expect(gait.nonFootContacts).toEqual([]);
      if (demo.claim.minPelvisHeight !== undefined) expect(gait.pelvisHeight.mean).toBeGreaterThanOrEqual(demo.claim.minPelvisHeight);
    }
  });

  it('has a seamless gait cycle for every walker, hopper and dinosaur that moves without falling, and "no cycle" with a reason for the others', () => {
    const seams: number[] = [];
    for (const demo of set.solutions.filter((s) => ['walker-v1', 'hopper-v1', 'dinosaur-v1'].includes(s.skeleton))) {
      const config = parseExperimentConfig(demo.config);
      const episode = runEpisode(config, decodeGenome(demo.genome));
      const cycle = findCycle(decodeClip(episode.clip), skeletonSpecOf(config), { fell: episode.terminated });
      const moves = demo.claim !== undefined && demo.claim.noFall && demo.claim.minDistance >= 5;
      expect(cycle.found, `${demo.name}: ${cycle.found ? '' : cycle.message}`).toBe(moves);
      if (cycle.found) seams.push(cycle.seamErrorRad);
      else expect(cycle.reason, demo.name).toBe(episode.terminated ? 'fell' : 'stands');
    }
    seams.sort((a, b) => a - b);
    expect(seams.length).toBeGreaterThanOrEqual(8);
    // The bench's cycle_seam_error_rad_median, its goal.
    expect(seams[Math.floor(seams.length / 2)]!).toBeLessThanOrEqual(0.05);
  });

  it('is made with config version 3, but for the paper\'s setting, kept as the walker that falls', () => {
    const paper = set.solutions.filter((s) => /the paper's setting/.test(s.name));
    expect(paper).toHaveLength(1);
    expect(parseExperimentConfig(paper[0]!.config).version).toBe(1);
    expect(runEpisode(parseExperimentConfig(paper[0]!.config), decodeGenome(paper[0]!.genome)).terminated).toBe(true);
    for (const s of set.solutions.filter((s) => s.claim)) expect(parseExperimentConfig(s.config).version, s.name).toBe(3);
    // Every claim of walking says it stays on its feet and does not crouch.
    for (const s of set.solutions.filter((s) => s.claim)) expect(s.claim, s.name).toMatchObject({ onFeet: true, minPelvisHeight: 0.8 });
  });
});

describe('loadDemoSet', () => {
  let pool: ResimPool;
  beforeAll(async () => {
    pool = new ResimPool({ size: 1 });
    await pool.ready();
  });
  afterAll(() => pool.close());

  it('loads a fresh database once, verifying each solution, and skips one that does not re-simulate', async () => {
    const h = await makeSqliteApp({ resim: pool });
    const tampered = structuredClone(set);
    tampered.solutions[0]!.fitness += 1;
    const logger = pino({ level: 'silent' });
    const first = await loadDemoSet(h.app.locals.repos, h.app.locals.services.solutions, logger, tampered);
    expect(first.ran).toBe(true);
    expect(first.loaded).toBe(set.solutions.length - 1);
    expect(first.skipped).toEqual([{ name: set.solutions[0]!.name, reason: expect.stringContaining('re-simulated fitness') as unknown }]);
    const again = await loadDemoSet(h.app.locals.repos, h.app.locals.services.solutions, logger, set);
    expect(again).toEqual({ ran: false, loaded: 0, skipped: [] });
    // Gold checks are marked and stay out of the gallery.
    const gold = set.solutions.slice(1).filter((s) => s.gold !== undefined);
    expect(h.db.prepare('SELECT count(*) FROM solutions WHERE gold IS NOT NULL').pluck().get()).toBe(gold.length);
    const page = (await request(h.app).get('/api/solutions?limit=100').expect(200)).body as { items: { id: number; fitness: number }[] };
    expect(page.items).toHaveLength(set.solutions.length - 1 - gold.length);
    const detail = (await request(h.app).get(`/api/solutions/${page.items[0]!.id}`)).body as { source: string };
    expect(detail.source).toBe('demo');
  });
});
