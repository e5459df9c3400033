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
import { stratifiedFolds, trainCritic, type CriticPair, type CriticSample } from './train.js';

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

/** The crowd's hidden naturalness of a sample (what `crowd` thresholds at 0.1). */
const naturalness = (s: CriticSample) => s.features[1]! - 0.8 * s.features[9]!;

/**
 * `count` pair votes between random samples of `samples`, as raters would
 * answer "which looks more natural?": the side with the higher hidden
 * naturalness wins with probability sigma(8 * difference), a tie when the two
 * are within 0.02.
 */
function pairVotes(samples: readonly CriticSample[], count: number, seed: number): CriticPair[] {
  const rng = createRng('seeded', seed);
  return Array.from({ length: count }, () => {
    const a = Math.floor(rng.next() * samples.length);
    const b = (a + 1 + Math.floor(rng.next() * (samples.length - 1))) % samples.length;
    const d = naturalness(samples[a]!) - naturalness(samples[b]!);
    const outcome = Math.abs(d) < 0.02 ? 0.5 : rng.next() < 1 / (1 + Math.exp(-8 * d)) ? 1 : 0;
    return { a, b, outcome };
  });
}

/** Share of decisive pairs a scorer orders as the crowd did (equal scores half). */
function orderedRight(pairs: readonly CriticPair[], score: (i: number) => number): number {
  const decisive = pairs.filter((p) => p.outcome !== 0.5);
  const right = decisive.reduce((sum, p) => {
    const [better, worse] = p.outcome > 0.5 ? [p.a, p.b] : [p.b, p.a];
    return sum + (score(better) > score(worse) ? 1 : score(better) === score(worse) ? 0.5 : 0);
  }, 0);
  return right / decisive.length;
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
    console.log(`critic: out-of-fold AUC ${a.metrics.auc!.toFixed(3)}, accuracy ${a.metrics.accuracy.toFixed(3)} (${a.metrics.folds} folds over ${a.metrics.heldOutSamples} samples)`);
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
    expect(inSample).toBeGreaterThan(metrics.auc! + 0.1);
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
    // Counted in full from naturalnessFullAt metres on, in proportion below, nothing behind the start.
    const distance = result.terms.distance;
    const near = runEpisode({ ...config, fitness: { ...config.fitness, naturalnessFullAt: Math.max(1e-3, Math.abs(distance)) / 2 } }, genome);
    const far = runEpisode({ ...config, fitness: { ...config.fitness, naturalnessFullAt: 100 } }, genome);
    if (distance > 0) {
      expect(near.terms.naturalness).toBe(result.terms.naturalness);
      expect(far.terms.naturalness).toBe(result.terms.naturalness * (distance / 100));
    } else {
      expect(near.terms.naturalness).toBe(0);
      expect(far.terms.naturalness).toBe(0);
    }
    expect(() => parseExperimentConfig({ fitness: { naturalnessFullAt: 0 } })).toThrow(/naturalnessFullAt/);
  });
});

describe('naturalness critic from pair preferences', () => {
  it('learns the hidden rule from pairs alone (no binary vote): held-out pair accuracy, no AUC, the same model for the same Rng', async () => {
    const samples = crowd(120, 6).map((s) => ({ ...s, votes: 0 }));
    const pairs = pairVotes(samples, 400, 7);
    const a = await trainCritic(samples, createRng('seeded', 9), { epochs: 60, pairs });
    const b = await trainCritic(samples, createRng('seeded', 9), { epochs: 60, pairs });
    console.log(`pair critic: held-out pair accuracy ${a.metrics.pairAccuracy?.toFixed(3)} over ${a.metrics.heldOutPairs} pairs`);
    expect(a.metrics).toMatchObject({ auc: null, binarySamples: 0, trainPairs: 400, trainSamples: 120, folds: 5 });
    expect(a.metrics.pairAccuracy).toBeGreaterThan(0.8);
    // Nothing binary to judge by: accuracy is the pair accuracy.
    expect(a.metrics.accuracy).toBe(a.metrics.pairAccuracy);
    // About a fifth of the pairs have both samples in one fold; ties are never held out.
    const decisive = pairs.filter((p) => p.outcome !== 0.5).length;
    expect(a.metrics.heldOutPairs).toBeGreaterThan(0.1 * decisive);
    expect(a.metrics.heldOutPairs).toBeLessThan(0.35 * decisive);
    // Bit for bit the same with the same Rng, and not with another.
    expect(b.model).toEqual(a.model);
    expect(b.metrics).toEqual(a.metrics);
    expect(b.outOfFold).toEqual(a.outOfFold);
    const other = await trainCritic(samples, createRng('seeded', 10), { epochs: 60, pairs });
    expect(other.model.weights).not.toBe(a.model.weights);
    // The linear critic's output bias (the genome's last value) gets no gradient from pairs: it stays 0, so
    // the average training solution scores 0.5 rather than wherever a random level would put it.
    const genome = decodeGenome(a.model.weights);
    expect(genome[genome.length - 1]).toBe(0);
    // The returned critic ranks unseen solutions by the hidden rule.
    const fresh = crowd(60, 8);
    const scorer = new CriticScorer(a.model);
    expect(rocAuc(fresh.map((s) => scorer.score(s.features)), fresh.map((s) => s.target >= 0.5))).toBeGreaterThan(0.85);
  });

  it('trains when every binary label is in one class, as long as there are pairs: auc null, the pairs rank it', async () => {
    // Every binary-labelled solution is good; the pairs carry the order.
    const samples = crowd(100, 11).map((s) => ({ ...s, target: 0.8, votes: 5 }));
    const pairs = pairVotes(samples, 300, 12);
    const { model, metrics } = await trainCritic(samples, createRng('seeded', 4), { epochs: 60, pairs });
    expect(metrics.auc).toBeNull();
    expect(metrics.binarySamples).toBe(100);
    expect(metrics.pairAccuracy).toBeGreaterThan(0.75);
    // Accuracy stays about the binary labels: the critic learnt the level (all good) from them.
    expect(metrics.accuracy).toBeGreaterThan(0.9);
    const scorer = new CriticScorer(model);
    const fresh = crowd(60, 13);
    expect(rocAuc(fresh.map((s) => scorer.score(s.features)), fresh.map((s) => s.target >= 0.5))).toBeGreaterThan(0.8);
    // Without the pairs the same labels give no AUC and no pair metric, and still train (the server rejects that critic).
    const alone = await trainCritic(samples, createRng('seeded', 4), { epochs: 5 });
    expect(alone.metrics).toMatchObject({ auc: null, pairAccuracy: null, trainPairs: 0, heldOutPairs: 0 });
  });

  it('holds out the pairs of a fold: pairs that no feature explains give a held-out pair accuracy near chance', async () => {
    // Random outcomes: the critic can fit them in sample, never out of fold.
    const samples = crowd(60, 14).map((s) => ({ ...s, votes: 0 }));
    const rng = createRng('seeded', 15);
    const pairs = pairVotes(samples, 400, 16).map((p) => ({ ...p, outcome: rng.next() < 0.5 ? 1 : 0 }));
    const { model, metrics } = await trainCritic(samples, createRng('seeded', 17), { epochs: 100, l2: 0, pairs });
    const scorer = new CriticScorer(model);
    const inSample = orderedRight(pairs, (i) => scorer.score(samples[i]!.features));
    expect(metrics.pairAccuracy).toBeLessThan(0.62);
    expect(inSample).toBeGreaterThan(metrics.pairAccuracy! + 0.05);
  });

  it('combines binary votes and pairs in one model; ties are targets of 0.5, never held out', async () => {
    const samples = crowd(80, 18);
    const ties = pairVotes(samples, 200, 19).map((p) => ({ ...p, outcome: 0.5 }));
    const tied = await trainCritic(samples, createRng('seeded', 5), { epochs: 40, pairs: ties });
    expect(tied.metrics).toMatchObject({ pairAccuracy: null, heldOutPairs: 0, trainPairs: 200, binarySamples: 80 });
    // Ties pull every pair's scores together: the scores spread less than without them.
    const plain = await trainCritic(samples, createRng('seeded', 5), { epochs: 40 });
    const spread = (model: typeof plain.model) => {
      const scorer = new CriticScorer(model);
      const scores = samples.map((s) => scorer.score(s.features));
      return Math.max(...scores) - Math.min(...scores);
    };
    expect(spread(tied.model)).toBeLessThan(spread(plain.model));
    // A few binary labels and many pairs: the pairs, in the same model, rank unseen solutions better than the labels alone.
    const few = samples.map((s, i) => (i < 16 ? s : { ...s, votes: 0 }));
    const fresh = crowd(60, 21);
    const freshAuc = (model: typeof plain.model) => {
      const scorer = new CriticScorer(model);
      return rocAuc(fresh.map((s) => scorer.score(s.features)), fresh.map((s) => s.target >= 0.5));
    };
    const labelsOnly = await trainCritic(few, createRng('seeded', 5), { epochs: 40 });
    const both = await trainCritic(few, createRng('seeded', 5), { epochs: 40, pairs: pairVotes(samples, 300, 20) });
    expect(labelsOnly.metrics).toMatchObject({ binarySamples: 16, trainSamples: 80, pairAccuracy: null });
    expect(both.metrics).toMatchObject({ binarySamples: 16, trainPairs: 300 });
    expect(both.metrics.pairAccuracy).toBeGreaterThan(0.75);
    expect(freshAuc(both.model)).toBeGreaterThan(freshAuc(labelsOnly.model) + 0.1);
  });

  it('says what is wrong with a pair, and needs binary votes or pairs', async () => {
    const samples = crowd(10, 2);
    const rng = () => createRng('seeded', 1);
    await expect(trainCritic(samples, rng(), { pairs: [{ a: 0, b: 10, outcome: 1 }] })).rejects.toThrow('pair 0: 10 is not a sample index (0..9)');
    await expect(trainCritic(samples, rng(), { pairs: [{ a: 3, b: 3, outcome: 1 }] })).rejects.toThrow('pair 0: a solution compared with itself (3)');
    await expect(trainCritic(samples, rng(), { pairs: [{ a: 0, b: 1, outcome: 2 }] })).rejects.toThrow('pair 0: outcome must be in [0, 1], got 2');
    await expect(trainCritic(samples, rng(), { pairs: [{ a: 0, b: 1, outcome: 1, weight: 0 }] })).rejects.toThrow('pair 0: weight must be a number > 0');
    await expect(trainCritic(samples.map((s) => ({ ...s, votes: 0 })), rng())).rejects.toThrow('a critic needs binary votes or pair votes to learn from');
  });
});
