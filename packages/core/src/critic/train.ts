import { encodeGenome, randomGenome } from '../controller/genome.js';
import { buildTfjsModel, initTfjs } from '../controller/tfjs-model.js';
import type { Rng } from '../rng/types.js';
import { sqrt } from '../math/detmath.js';
import { FEATURE_COUNT, FEATURE_VERSION } from './features.js';
import { CRITIC_FORMAT_VERSION, CriticScorer, criticLayout, rocAuc, type CriticModel } from './model.js';

export interface CriticSample {
  features: ArrayLike<number>;
  /** The average vote in [0, 1]. */
  target: number;
  /** Votes behind the average; a sample's weight in training. */
  votes: number;
}

export interface CriticTrainingOptions {
  hidden?: number[];
  epochs?: number;
  learningRate?: number;
  batchSize?: number;
  /** L2 penalty on the weights (not the biases), added to the mean loss (default CRITIC_DEFAULT_L2). */
  l2?: number;
  /**
   * Cross-validation folds for the held-out metrics (2..10, default 5, at
   * most one per sample): each sample is scored by a critic trained without
   * its fold, and the metrics are computed over all of those out-of-fold
   * scores. The critic returned is trained on every sample.
   */
  folds?: number;
  id?: string;
}

export interface CriticMetrics {
  /** AUC of the out-of-fold scores against "good" (average >= 0.5), over every sample. */
  auc: number;
  /** Share of samples whose out-of-fold class (score >= 0.5) matches theirs. */
  accuracy: number;
  /** Samples the returned critic was trained on (all of them). */
  trainSamples: number;
  /** Samples scored out of fold (all of them, each once). */
  heldOutSamples: number;
  folds: number;
}

/**
 * The default L2 penalty. Votes are noisy and a loop has ~100 rated
 * solutions for 15 features: unpenalised, the logistic regression fits the
 * noise. See packages/worker/README.md, "Closing the loop", for the sweep that chose it.
 */
export const CRITIC_DEFAULT_L2 = 0.3;

type Tf = Awaited<ReturnType<typeof initTfjs>>;
type FitOptions = Required<Pick<CriticTrainingOptions, 'hidden' | 'epochs' | 'learningRate' | 'batchSize' | 'l2'>> & { id: string };

/**
 * Trains a critic with tfjs (Adam, soft binary cross-entropy on the vote
 * share, each sample weighted by its votes), deterministic for a given Rng:
 * the initial weights, the folds and the batch order come from it, never
 * from tfjs. Its metrics come from k-fold cross-validation: on the ~100
 * rated solutions of a crowd loop a single 25% split left ~25 solutions to
 * judge it by, and its AUC swung between 0.64 and 1.0 from one retraining
 * to the next.
 */
export async function trainCritic(
  samples: readonly CriticSample[],
  rng: Rng,
  options: CriticTrainingOptions = {},
): Promise<{ model: CriticModel; metrics: CriticMetrics; /** Each sample's out-of-fold score, in the samples' order. */ outOfFold: number[] }> {
  const tf = await initTfjs();
  const fit: FitOptions = {
    // A linear critic (logistic regression on the features) by default: on the crowd loop's ~100 rated
    // solutions it generalised better than hidden [16] or [8] (held-out AUC 0.97 vs 0.85 with the
    // default judge, 0.77 vs 0.70 with the steady one, mean of 8 splits; packages/worker/README.md, "Closing the loop").
    // With the L2 penalty 300 epochs do as well as 1000.
    hidden: options.hidden ?? [],
    epochs: options.epochs ?? 300,
    learningRate: options.learningRate ?? 0.01,
    batchSize: options.batchSize ?? 32,
    l2: options.l2 ?? CRITIC_DEFAULT_L2,
    id: options.id ?? 'critic',
  };
  if (samples.length < 8) throw new Error(`a critic needs at least 8 rated solutions, got ${samples.length}`);
  const requestedFolds = options.folds ?? 5;
  if (!Number.isInteger(requestedFolds) || requestedFolds < 2 || requestedFolds > 10) throw new RangeError(`folds must be an integer from 2 to 10, got ${requestedFolds}`);
  const folds = Math.min(samples.length, requestedFolds);

  const foldOf = stratifiedFolds(samples, folds, rng);
  const scores = new Array<number>(samples.length);
  for (let fold = 0; fold < folds; fold++) {
    const train = samples.filter((_, i) => foldOf[i] !== fold);
    const scorer = new CriticScorer(fitCritic(tf, train, rng, fit));
    samples.forEach((sample, i) => {
      if (foldOf[i] === fold) scores[i] = scorer.score(sample.features);
    });
  }
  const labels = samples.map((s) => s.target >= 0.5);
  const correct = scores.filter((score, i) => score >= 0.5 === labels[i]).length;
  return {
    model: fitCritic(tf, samples, rng, fit),
    metrics: { auc: rocAuc(scores, labels), accuracy: correct / samples.length, trainSamples: samples.length, heldOutSamples: samples.length, folds },
    outOfFold: scores,
  };
}

/** One critic fitted on `train`: standardisation from these samples only, then Adam. */
function fitCritic(tf: Tf, train: readonly CriticSample[], rng: Rng, options: FitOptions): CriticModel {
  const mean = new Array<number>(FEATURE_COUNT).fill(0);
  const scale = new Array<number>(FEATURE_COUNT).fill(0);
  for (const s of train) for (let k = 0; k < FEATURE_COUNT; k++) mean[k]! += s.features[k]!;
  for (let k = 0; k < FEATURE_COUNT; k++) mean[k] = Math.fround(mean[k]! / train.length);
  for (const s of train) {
    for (let k = 0; k < FEATURE_COUNT; k++) {
      const d = s.features[k]! - mean[k]!;
      scale[k]! += d * d;
    }
  }
  for (let k = 0; k < FEATURE_COUNT; k++) scale[k] = Math.fround(Math.max(1e-3, sqrt(scale[k]! / train.length)));

  const layout = criticLayout({ hidden: options.hidden });
  const model = buildTfjsModel(layout, randomGenome(layout, rng));
  const optimizer = tf.train.adam(options.learningRate);
  const kernels = model.trainableWeights.filter((v) => v.name.includes('kernel'));
  const standardise = (s: CriticSample) => Array.from({ length: FEATURE_COUNT }, (_, k) => (s.features[k]! - mean[k]!) / scale[k]!);

  for (let epoch = 0; epoch < options.epochs; epoch++) {
    const batchOrder = train.map((_, i) => i);
    shuffle(batchOrder, rng);
    for (let start = 0; start < batchOrder.length; start += options.batchSize) {
      const batch = batchOrder.slice(start, start + options.batchSize).map((i) => train[i]!);
      const x = tf.tensor2d(batch.map(standardise));
      const y = tf.tensor2d(batch.map((s) => [s.target]));
      const w = tf.tensor2d(batch.map((s) => [Math.max(1, s.votes)]));
      optimizer.minimize(() => {
        const p = tf.clipByValue(tf.div(tf.add(model.apply(x) as import('@tensorflow/tfjs').Tensor, 1), 2), 1e-6, 1 - 1e-6);
        const loss = tf.neg(tf.add(tf.mul(y, tf.log(p)), tf.mul(tf.sub(1, y), tf.log(tf.sub(1, p)))));
        let total = tf.div(tf.sum(tf.mul(loss, w)), tf.sum(w));
        if (options.l2 > 0) for (const kernel of kernels) total = tf.add(total, tf.mul(options.l2, tf.sum(tf.square(kernel.read()))));
        return total as import('@tensorflow/tfjs').Scalar;
      });
      tf.dispose([x, y, w]);
    }
  }

  const weights = new Float32Array(layout.genomeLength);
  let offset = 0;
  for (const tensor of model.getWeights()) {
    const values = tensor.dataSync();
    weights.set(values, offset);
    offset += values.length;
  }
  model.dispose();
  optimizer.dispose();
  return {
    format: CRITIC_FORMAT_VERSION,
    featureVersion: FEATURE_VERSION,
    id: options.id,
    hidden: options.hidden,
    mean,
    scale,
    weights: encodeGenome(weights),
  };
}

/**
 * Each sample's fold, stratified on the vote share: the samples sorted by
 * their average vote (ties in random order), and every run of `folds`
 * consecutive ones dealt to the folds in a random order, so each fold holds
 * about the same share of good solutions and the same spread of averages.
 * Random folds are pessimistic when the signal is weak (Parker, Günter and
 * Bedo, "Stratification bias in low signal microarray studies", BMC
 * Bioinformatics 8:326, 2007): a fold that happens to hold more good
 * solutions leaves a training set with fewer, whose critic then scores
 * that fold lower. On a kept loop database of the steady judge (96 rated
 * solutions, 20% label noise) random folds gave a 5-fold AUC of 0.707-0.730
 * over 4 seeds and these folds 0.724-0.757, against the judge's own 0.803
 * (docs/crowd-loop.md).
 */
export function stratifiedFolds(samples: readonly Pick<CriticSample, 'target'>[], folds: number, rng: Rng): number[] {
  const order = samples.map((_, i) => i);
  shuffle(order, rng);
  // Array.prototype.sort is stable, so equal averages keep their shuffled order.
  order.sort((a, b) => samples[a]!.target - samples[b]!.target);
  const foldOf = new Array<number>(samples.length);
  for (let start = 0; start < order.length; start += folds) {
    const deal = Array.from({ length: folds }, (_, k) => k);
    shuffle(deal, rng);
    for (let j = 0; j < folds && start + j < order.length; j++) foldOf[order[start + j]!] = deal[j]!;
  }
  return foldOf;
}

/** Fisher-Yates with the run's Rng. */
function shuffle<T>(items: T[], rng: Rng): void {
  for (let i = items.length - 1; i > 0; i--) {
    const j = Math.floor(rng.next() * (i + 1));
    [items[i], items[j]] = [items[j]!, items[i]!];
  }
}
