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
  /** Share of samples held out for evaluation (0..0.5). */
  holdout?: number;
  id?: string;
}

export interface CriticMetrics {
  /** AUC of the score against "good" (average >= 0.5) on the held-out samples. */
  auc: number;
  /** Share of held-out samples whose class (score >= 0.5) matches. */
  accuracy: number;
  trainSamples: number;
  heldOutSamples: number;
}

/**
 * Trains a critic with tfjs (Adam, soft binary cross-entropy on the vote
 * share, each sample weighted by its votes), deterministic for a given Rng:
 * the initial weights and the batch order come from it, never from tfjs.
 */
export async function trainCritic(
  samples: readonly CriticSample[],
  rng: Rng,
  options: CriticTrainingOptions = {},
): Promise<{ model: CriticModel; metrics: CriticMetrics }> {
  const tf = await initTfjs();
  // A linear critic (logistic regression on the features) by default: on the crowd loop's ~100 rated
  // solutions it generalised better than hidden [16] or [8] (held-out AUC 0.97 vs 0.85 with the
  // default judge, 0.77 vs 0.70 with the steady one, mean of 8 splits; README "Closing the loop").
  const hidden = options.hidden ?? [];
  const epochs = options.epochs ?? 1000;
  const batchSize = options.batchSize ?? 32;
  const holdout = options.holdout ?? 0.25;
  if (samples.length < 8) throw new Error(`a critic needs at least 8 rated solutions, got ${samples.length}`);

  const order = samples.map((_, i) => i);
  shuffle(order, rng);
  const heldOutCount = Math.max(2, Math.round(samples.length * holdout));
  const heldOut = order.slice(0, heldOutCount).map((i) => samples[i]!);
  const train = order.slice(heldOutCount).map((i) => samples[i]!);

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

  const layout = criticLayout({ hidden });
  const model = buildTfjsModel(layout, randomGenome(layout, rng));
  const optimizer = tf.train.adam(options.learningRate ?? 0.01);
  const standardise = (s: CriticSample) => Array.from({ length: FEATURE_COUNT }, (_, k) => (s.features[k]! - mean[k]!) / scale[k]!);

  for (let epoch = 0; epoch < epochs; epoch++) {
    const batchOrder = train.map((_, i) => i);
    shuffle(batchOrder, rng);
    for (let start = 0; start < batchOrder.length; start += batchSize) {
      const batch = batchOrder.slice(start, start + batchSize).map((i) => train[i]!);
      const x = tf.tensor2d(batch.map(standardise));
      const y = tf.tensor2d(batch.map((s) => [s.target]));
      const w = tf.tensor2d(batch.map((s) => [Math.max(1, s.votes)]));
      optimizer.minimize(() => {
        const p = tf.clipByValue(tf.div(tf.add(model.apply(x) as import('@tensorflow/tfjs').Tensor, 1), 2), 1e-6, 1 - 1e-6);
        const loss = tf.neg(tf.add(tf.mul(y, tf.log(p)), tf.mul(tf.sub(1, y), tf.log(tf.sub(1, p)))));
        return tf.div(tf.sum(tf.mul(loss, w)), tf.sum(w)) as import('@tensorflow/tfjs').Scalar;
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

  const critic: CriticModel = {
    format: CRITIC_FORMAT_VERSION,
    featureVersion: FEATURE_VERSION,
    id: options.id ?? 'critic',
    hidden,
    mean,
    scale,
    weights: encodeGenome(weights),
  };
  const scorer = new CriticScorer(critic);
  const scores = heldOut.map((s) => scorer.score(s.features));
  const labels = heldOut.map((s) => s.target >= 0.5);
  const correct = scores.filter((score, i) => score >= 0.5 === labels[i]).length;
  return {
    model: critic,
    metrics: { auc: rocAuc(scores, labels), accuracy: correct / heldOut.length, trainSamples: train.length, heldOutSamples: heldOut.length },
  };
}

/** Fisher-Yates with the run's Rng. */
function shuffle<T>(items: T[], rng: Rng): void {
  for (let i = items.length - 1; i > 0; i--) {
    const j = Math.floor(rng.next() * (i + 1));
    [items[i], items[j]] = [items[j]!, items[i]!];
  }
}
