import { describe, expect, it } from 'vitest';
import { decodeClip } from '../clip/codec.js';
import { parseExperimentConfig, resolveExperiment } from '../config/experiment.js';
import { decodeGenome, randomGenome } from '../controller/genome.js';
import { buildTfjsModel, initTfjs, tfjsForward } from '../controller/tfjs-model.js';
import { runEpisode } from '../episode/episode.js';
import { sin } from '../math/detmath.js';
import { createRng } from '../rng/factory.js';
import { getBuiltInSkeleton } from '../skeleton/registry.js';
import { FEATURE_COUNT, FEATURE_NAMES, framesOf, motionFeatures, type FrameSource } from './features.js';
import { CriticScorer, criticLayout, rocAuc } from './model.js';
import { stratifiedFolds, trainCritic, type CriticSample } from './train.js';

const walker = getBuiltInSkeleton('walker');
const feature = (values: Float32Array, name: (typeof FEATURE_NAMES)[number]) => values[FEATURE_NAMES.indexOf(name)]!;

/** A synthetic walker clip: every body at its spawn pose, the legs' joints driven by `swing(t, side)`. */
function synthetic(seconds: number, swing: (t: number, side: 0 | 1) => number): FrameSource {
  const fps = 30;
  const frames = Math.round(seconds * fps) + 1;
  const flat: number[] = [];
  for (let f = 0; f < frames; f++) {
    const t = f / fps;
    for (const body of walker.bodies) {
      const side = body.name.endsWith('_left') ? 0 : 1;
      flat.push(body.position.x + 0.5 * t, body.position.y, body.name === 'torso' ? 0 : body.name.startsWith('thigh') ? swing(t, side) : 0);
    }
  }
  return { flat, frameCount: frames, fps };
}

describe('motion features', () => {
  it('describe a still, upright character as upright, unhurried and without jitter', () => {
    const still = motionFeatures(synthetic(4, () => 0), walker, 4);
    expect(still.length).toBe(FEATURE_COUNT);
    expect(feature(still, 'survival')).toBe(1);
    expect(feature(still, 'upright')).toBe(1);
    expect(feature(still, 'jitter')).toBe(0);
    expect(feature(still, 'flailing')).toBe(0);
    expect(feature(still, 'speed')).toBeCloseTo(0.5, 5);
  });

  it('see alternating legs, and jitter in a shaking motion', () => {
    const gait = motionFeatures(synthetic(4, (t, side) => 0.4 * sin(2 * Math.PI * t + side * Math.PI)), walker, 4);
    expect(feature(gait, 'alternation')).toBeLessThan(-0.95);
    const inStep = motionFeatures(synthetic(4, (t) => 0.4 * sin(2 * Math.PI * t)), walker, 4);
    expect(feature(inStep, 'alternation')).toBeGreaterThan(0.95);
    const shaking = motionFeatures(synthetic(4, (t) => (Math.round(t * 30) % 2 === 0 ? 0.3 : -0.3)), walker, 4);
    expect(feature(shaking, 'jitter')).toBeGreaterThan(0.9);
    expect(feature(shaking, 'jerk')).toBeGreaterThan(feature(gait, 'jerk'));
  });

  it('are computed from a real episode\'s clip the same way the episode does', () => {
    const config = parseExperimentConfig({ episodeSeconds: 3 });
    const experiment = resolveExperiment(config);
    const result = runEpisode(config, randomGenome(experiment.layout, createRng('seeded', 4)));
    const values = motionFeatures(framesOf(decodeClip(result.clip)), walker, 3);
    expect(values.every(Number.isFinite)).toBe(true);
    expect(feature(values, 'survival')).toBeLessThanOrEqual(1);
  });
});

/** Samples whose vote share is a hidden function of two features, as a crowd's would be. */
function crowd(count: number, seed: number): CriticSample[] {
  const rng = createRng('seeded', seed);
  return Array.from({ length: count }, () => {
    const features = Array.from({ length: FEATURE_COUNT }, () => rng.next());
    const natural = features[1]! - 0.8 * features[9]! > 0.1;
    return { features, target: natural ? 0.7 + 0.3 * rng.next() : 0.3 * rng.next(), votes: 10 };
  });
}

describe('naturalness critic', () => {
  it('cross-validates on folds that share out the good solutions and the vote averages evenly, the same for the same Rng', () => {
    const rng = createRng('seeded', 12);
    // A lopsided crowd: 83 good of 97, in clumps, as a loop's rounds publish them.
    const samples = Array.from({ length: 97 }, (_, i) => ({ target: i % 7 === 0 ? 0.3 * rng.next() : 0.5 + 0.5 * rng.next() }));
    const folds = stratifiedFolds(samples, 5, createRng('seeded', 3));
    expect(folds).toEqual(stratifiedFolds(samples, 5, createRng('seeded', 3)));
    expect(folds).not.toEqual(stratifiedFolds(samples, 5, createRng('seeded', 4)));
    const sizes = [0, 1, 2, 3, 4].map((k) => folds.filter((f) => f === k).length);
    expect(Math.max(...sizes) - Math.min(...sizes)).toBeLessThanOrEqual(1);
    const good = [0, 1, 2, 3, 4].map((k) => folds.filter((f, i) => f === k && samples[i]!.target >= 0.5).length);
    expect(good.reduce((a, b) => a + b, 0)).toBe(samples.filter((s) => s.target >= 0.5).length);
    expect(Math.max(...good) - Math.min(...good)).toBeLessThanOrEqual(2);
    const meanOf = (k: number) => {
      const members = samples.filter((_, i) => folds[i] === k);
      return members.reduce((sum, s) => sum + s.target, 0) / members.length;
    };
    const means = [0, 1, 2, 3, 4].map(meanOf);
    expect(Math.max(...means) - Math.min(...means)).toBeLessThan(0.05);
  });

  it('learns a hidden rule from rated samples: out-of-fold AUC above 0.85, same Rng same model and metrics', async () => {
    const samples = crowd(160, 1);
    const a = await trainCritic(samples, createRng('seeded', 9), { epochs: 60 });
    const b = await trainCritic(samples, createRng('seeded', 9), { epochs: 60 });
    console.log(`critic: out-of-fold AUC ${a.metrics.auc.toFixed(3)}, accuracy ${a.metrics.accuracy.toFixed(3)} (${a.metrics.folds} folds over ${a.metrics.heldOutSamples} samples)`);
    expect(a.metrics.auc).toBeGreaterThan(0.85);
    expect(a.metrics).toMatchObject({ folds: 5, trainSamples: 160, heldOutSamples: 160 });
    expect(b.model).toEqual(a.model);
    expect(b.metrics).toEqual(a.metrics);
    // The out-of-fold scores, in the samples' order, are what the metrics were computed from.
    expect(a.outOfFold).toHaveLength(samples.length);
    expect(rocAuc(a.outOfFold, samples.map((s) => s.target >= 0.5))).toBe(a.metrics.auc);
    expect(b.outOfFold).toEqual(a.outOfFold);
  });

  it('scores every sample out of fold: a critic told the labels of its own samples would do better', async () => {
    // Labels that no feature explains: out of fold, nothing can be learnt (AUC near 0.5), while a
    // critic scored on the samples it was trained on would look good.
    const rng = createRng('seeded', 21);
    const noise = crowd(60, 3).map((s) => ({ ...s, target: rng.next() < 0.5 ? 0.9 : 0.1 }));
    const { model, metrics } = await trainCritic(noise, createRng('seeded', 4), { epochs: 200, l2: 0 });
    const scorer = new CriticScorer(model);
    const inSample = rocAuc(noise.map((s) => scorer.score(s.features)), noise.map((s) => s.target >= 0.5));
    expect(metrics.auc).toBeLessThan(0.7);
    expect(inSample).toBeGreaterThan(metrics.auc + 0.1);
  });

  it('shrinks its weights under the L2 penalty, and checks its fold count', async () => {
    const samples = crowd(40, 2);
    const norm = (weights: string) => Array.from(decodeGenome(weights)).reduce((s, w) => s + w * w, 0);
    const free = await trainCritic(samples, createRng('seeded', 3), { epochs: 60, l2: 0 });
    const penalised = await trainCritic(samples, createRng('seeded', 3), { epochs: 60, l2: 1 });
    expect(norm(penalised.model.weights)).toBeLessThan(0.5 * norm(free.model.weights));
    await expect(trainCritic(samples, createRng('seeded', 3), { folds: 1 })).rejects.toThrow('folds must be an integer from 2 to 10, got 1');
    await expect(trainCritic(samples, createRng('seeded', 3), { folds: 11 })).rejects.toThrow('folds must be an integer from 2 to 10');
  });

  it('scores bit-identically to its tfjs model', async () => {
    const tf = await initTfjs();
    const { model } = await trainCritic(crowd(40, 2), createRng('seeded', 3), { epochs: 5 });
    const layout = criticLayout(model);
    const reference = buildTfjsModel(layout, (await import('../controller/genome.js')).decodeGenome(model.weights));
    const scorer = new CriticScorer(model);
    for (const sample of crowd(20, 5)) {
      const standardised = Float32Array.from(sample.features as number[], (x, k) => (x - model.mean[k]!) / model.scale[k]!);
      expect(scorer.score(sample.features)).toBe((tfjsForward(reference, standardised)[0]! + 1) / 2);
    }
    reference.dispose();
    expect(tf.getBackend()).toBe('cpu');
  });

  it('computes the ROC AUC with ties counted half', () => {
    expect(rocAuc([0.9, 0.8, 0.1], [true, true, false])).toBe(1);
    expect(rocAuc([0.5, 0.5], [true, false])).toBe(0.5);
    expect(rocAuc([0.2, 0.9], [true, false])).toBe(0);
    expect(rocAuc([0.2], [true])).toBeNaN();
  });

  it('becomes the naturalness fitness term, carried in the config', async () => {
    const { model } = await trainCritic(crowd(40, 2), createRng('seeded', 3), { epochs: 40 });
    expect(() => parseExperimentConfig({ fitness: { weights: { naturalness: 1 } } })).toThrow(/fitness\.critic: the naturalness term needs a critic model/);
    const config = parseExperimentConfig({ episodeSeconds: 3, fitness: { preset: 'walk', weights: { naturalness: 2 }, critic: model } });
    const genome = randomGenome(resolveExperiment(config).layout, createRng('seeded', 8));
    const result = runEpisode(config, genome);
    expect(result.terms.naturalness).toBeGreaterThan(0);
    expect(result.terms.naturalness).toBeLessThan(1);
    expect(result.fitness).toBe(result.terms.distance + 2 * result.terms.naturalness);
    const again = runEpisode(JSON.parse(JSON.stringify(config)), genome);
    expect(again.fitness).toBe(result.fitness);
    expect(runEpisode({ episodeSeconds: 3 }, genome).terms.naturalness).toBe(0);
  });
});
