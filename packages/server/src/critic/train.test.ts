import { createRng, genomeToBytes, parseExperimentConfig, randomGenome, resolveExperiment, runEpisode } from '@crowdanim/core';
import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { errorCode, makeApp } from '../test-support/harness.js';
import { drawShuffle } from '../services/tasks.js';
import { trainCriticFromDatabase } from './train.js';

describe('naturalness critic from the database', () => {
  it('GET /api/critic is 404 until pnpm critic:train has run, then serves the newest critic', async () => {
    const { app, db } = makeApp();
    expect(errorCode(await request(app).get('/api/critic').expect(404))).toBe('not_found');

    const config = parseExperimentConfig({ episodeSeconds: 1 });
    const layout = resolveExperiment(config).layout;
    const rng = createRng('seeded', 5);
    for (let i = 0; i < 12; i++) {
      const genome = randomGenome(layout, rng);
      const episode = runEpisode(config, genome);
      const id = app.locals.repos.solutions.insert({
        skeleton: 'walker-v1',
        network: layout.sizes.join(':'),
        fitness: episode.fitness,
        source: 'api',
        parentId: null,
        generation: 0,
        contributorId: null,
        createdAt: Date.UTC(2026, 0, 1),
        shuffle: drawShuffle(),
        terms: JSON.stringify(episode.terms),
        config: JSON.stringify(config),
        genome: genomeToBytes(genome),
        clip: episode.clip,
      });
      // Votes as a crowd would have left them: a share that follows the distance.
      const yes = episode.terms.distance > 0 ? 8 : 2;
      db.prepare('UPDATE solutions SET vote_sum = ?, vote_count = 10, load = 10 WHERE id = ?').run(yes, id);
    }

    const trained = await trainCriticFromDatabase(app.locals.repos, { seed: 3, minVotes: 5, epochs: 20, now: () => Date.UTC(2026, 1, 1) });
    expect(trained).toMatchObject({ solutions: 12, ratings: 120 });
    const served = (await request(app).get('/api/critic').expect(200)).body as { id: number; ratings: number; model: { format: number; weights: string }; metrics: { heldOutSamples: number } };
    expect(served.id).toBe(trained.id);
    expect(served.ratings).toBe(120);
    expect(served.model).toEqual(trained.model);
    expect(served.metrics.heldOutSamples).toBeGreaterThan(0);
    // The served model is what a config's fitness.critic takes.
    expect(() => parseExperimentConfig({ fitness: { weights: { naturalness: 1 }, critic: served.model } })).not.toThrow();
    const again = await trainCriticFromDatabase(app.locals.repos, { seed: 3, minVotes: 5, epochs: 20, now: () => Date.UTC(2026, 1, 1) });
    expect(again.model.weights).toBe(trained.model.weights);
  });

  it('needs enough rated solutions, and says so', async () => {
    const { app } = makeApp();
    await expect(trainCriticFromDatabase(app.locals.repos, { seed: 1, minVotes: 1, now: Date.now })).rejects.toThrow(/at least 8 rated solutions, got 0/);
  });
});
