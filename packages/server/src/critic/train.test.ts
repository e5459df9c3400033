import {
  CriticScorer,
  decodeClip,
  FEATURE_COUNT,
  framesOf,
  getBuiltInSkeleton,
  initTfjs,
  motionFeatures,
  parseExperimentConfig,
} from '@crowdanim/core';
import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { binaryParser, errorCode, makeSqliteApp } from '../test-support/harness.js';
import { insertEpisodeSolutions } from '../test-support/episode-solutions.js';
import { trainCriticFromDatabase } from './train.js';

describe('naturalness critic from the database', () => {
  it('GET /api/critic is 404 until pnpm critic:train has run, then serves the newest critic', async () => {
    const { app, db } = await makeSqliteApp();
    expect(errorCode(await request(app).get('/api/critic').expect(404))).toBe('not_found');

    for (const { id, distance } of await insertEpisodeSolutions(app, 12, 5)) {
      // Votes as a crowd would have left them: a share that follows the distance.
      const yes = distance > 0 ? 8 : 2;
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

    // The tfjs LayersModel: tfjs loads it, and it scores exactly as the critic the fitness term uses.
    const modelJson = (await request(app).get('/api/critic/model.json').expect(200).expect('Content-Type', /json/)).body as {
      modelTopology: object;
      weightsManifest: { paths: string[]; weights: { name: string; shape: number[]; dtype: 'float32' }[] }[];
      userDefinedMetadata: { critic: { mean: number[]; scale: number[]; featureNames: string[] } };
    };
    expect(modelJson.weightsManifest[0]!.paths).toEqual(['weights.bin']);
    expect(modelJson.userDefinedMetadata.critic.featureNames).toHaveLength(FEATURE_COUNT);
    const weights = (await request(app).get('/api/critic/weights.bin').buffer(true).parse(binaryParser).expect(200)).body as Buffer;
    const tf = await initTfjs();
    const loaded = await tf.loadLayersModel(
      tf.io.fromMemory({
        modelTopology: modelJson.modelTopology,
        weightSpecs: modelJson.weightsManifest[0]!.weights,
        weightData: new Uint8Array(weights).buffer,
      }),
    );
    const scorer = new CriticScorer(again.model);
    const { mean, scale } = modelJson.userDefinedMetadata.critic;
    const rows = db.prepare('SELECT p.clip, p.config FROM solution_payloads p ORDER BY solution_id LIMIT 4').all() as { clip: Buffer; config: string }[];
    for (const row of rows) {
      const features = motionFeatures(framesOf(decodeClip(new Uint8Array(row.clip))), getBuiltInSkeleton('walker-v1'), parseExperimentConfig(JSON.parse(row.config)).episodeSeconds);
      const input = tf.tensor2d([Array.from(features, (x, i) => Math.fround((x - mean[i]!) / scale[i]!))]);
      const output = loaded.predict(input) as ReturnType<typeof tf.tensor2d>;
      const y = (await output.data())[0]!;
      expect((y + 1) / 2).toBe(scorer.score(features));
      tf.dispose([input, output]);
    }
    loaded.dispose();

    // Every solution now has its margin under the newest critic.
    const margins = db.prepare('SELECT critic_margin FROM solutions').pluck().all() as number[];
    expect(margins).toHaveLength(12);
    expect(margins.every((m) => m >= 0 && m <= 0.5)).toBe(true);
    expect(margins.some((m) => m > 0)).toBe(true);
  });

  it('needs enough rated solutions, and says so', async () => {
    const { app } = await makeSqliteApp();
    await expect(trainCriticFromDatabase(app.locals.repos, { seed: 1, minVotes: 1, now: Date.now })).rejects.toThrow(/at least 8 rated solutions, got 0/);
  });
});
