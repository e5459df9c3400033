import { encodeGenome, randomGenome } from '../controller/genome.js';
import { buildTfjsModel, initTfjs } from '../controller/tfjs-model.js';
import type { Rng } from '../rng/types.js';
import { sqrt } from '../math/detmath.js';
import { FEATURE_COUNT, FEATURE_VERSION } from './features.js';
import { CRITIC_FORMAT_VERSION, CriticScorer, criticLayout, rocAuc, type CriticModel } from './model.js';

export interface CriticSample {
  features: ArrayLike<number>;
  /** The average vote in [0, 1]; ignored when `votes` is 0. */
  target: number;
  /**
   * Binary votes behind the average; a sample's weight in the binary loss.
   * 0: no binary label: the sample is there for its features only, as one
   * side of pair preferences (CriticTrainingOptions.pairs).
   */
  votes: number;
}

/**
 * A pair preference between two samples (indices into the samples given to
 * trainCritic): "which of these two looks more natural?".
 */
export interface CriticPair {
  a: number;
  b: number;
  /** 1: a was judged more natural; 0: b was; 0.5: a tie. Any share in [0, 1] is a soft target. */
  outcome: number;
  /** Votes behind it (default 1): its weight in the pair loss. */
  weight?: number;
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
  /**
   * Pair preferences, trained on by the same model: P(a more natural than b)
   * = sigma(f(a) - f(b)), f the logit of the critic's score (see trainCritic).
   */
  pairs?: readonly CriticPair[];
  /** Weight of one pair vote against one binary vote in the loss (default CRITIC_PAIR_WEIGHT). */
  pairWeight?: number;
}

export interface CriticMetrics {
  /**
   * AUC of the out-of-fold scores against "good" (average >= 0.5), over the
   * samples with a binary label; null when those are all in one class (or
   * there are none): the AUC is undefined then.
   */
  auc: number | null;
  /**
   * Share of the samples with a binary label whose out-of-fold class
   * (score >= 0.5) matches theirs. With no binary label at all (a critic
   * from pairs only) it is pairAccuracy, or 0.5 (chance: nothing held out to
   * judge by) when that is null too, so that it stays a number as stored and served.
   */
  accuracy: number;
  /** Samples the returned critic was trained on (all of them). */
  trainSamples: number;
  /** Samples scored out of fold (all of them, each once). */
  heldOutSamples: number;
  folds: number;
  /** Samples with a binary label (votes > 0): what auc and accuracy are computed over. */
  binarySamples: number;
  /**
   * Share of the held-out decisive pairs (not ties) whose more natural side
   * the critic scores higher (equal scores count half), weighted by their
   * votes. A pair is held out in the fold that holds both of its samples,
   * and scored by that fold's critic, which never saw either; null when no
   * decisive pair had both of its samples in one fold.
   */
  pairAccuracy: number | null;
  /** Pairs the returned critic was trained on (all of them, ties included). */
  trainPairs: number;
  /** Decisive pairs behind pairAccuracy. */
  heldOutPairs: number;
}

/**
 * The default L2 penalty. Votes are noisy and a loop has ~100 rated
 * solutions for 15 features: unpenalised, the logistic regression fits the
 * noise. See packages/worker/README.md, "Closing the loop", for the sweep that chose it.
 */
export const CRITIC_DEFAULT_L2 = 0.3;

/**
 * The default weight of one pair vote against one binary vote: equal. Both
 * loss terms are the negative log-likelihood of one rater's one answer under
 * the same model (a yes/no vote: sigma(f); a pair vote: sigma(f(a) - f(b)),
 * Bradley-Terry on the critic's logits), and each binary sample is already
 * weighted by its votes, so with equal weights the loss is the penalised
 * likelihood of every answer the crowd gave, with nothing to tune. A pair
 * vote carries no information about the score's level, only about the order,
 * so a crowd of mostly pairs still needs some binary votes for calibrated
 * scores; it needs none for a ranking.
 */
export const CRITIC_PAIR_WEIGHT = 1;

type Tf = Awaited<ReturnType<typeof initTfjs>>;
type FitOptions = Required<Pick<CriticTrainingOptions, 'hidden' | 'epochs' | 'learningRate' | 'batchSize' | 'l2' | 'pairWeight'>> & { id: string };
type Tensor = import('@tensorflow/tfjs').Tensor;

/**
 * Trains a critic with tfjs (Adam), deterministic for a given Rng: the
 * initial weights, the folds and the batch order come from it, never from
 * tfjs. One model, one loss, the weighted mean over every vote of the batch:
 *
 * - binary votes: soft binary cross-entropy of the score against the vote
 *   share, each sample weighted by its votes (samples with votes 0 have no
 *   binary term);
 * - pair votes (options.pairs): binary cross-entropy of sigma(f(a) - f(b))
 *   against the outcome (ties 0.5), each pair weighted by its votes times
 *   options.pairWeight (CRITIC_PAIR_WEIGHT, which says why 1). f is the
 *   logit of the score: the network's output is y = tanh(z) in [-1, 1] and
 *   score = (y + 1) / 2 = sigma(2z), so f = logit(score) = 2z, the same
 *   scale on which the binary term reads the score (computed from z itself,
 *   not from the clipped score).
 *
 * plus the L2 penalty. A pair only says which side is better, so the output
 * bias gets no gradient from pairs: without binary votes it stays at its
 * initial 0 and the linear critic scores the average training solution 0.5.
 *
 * Its metrics come from k-fold cross-validation by solution: on the ~100
 * rated solutions of a crowd loop a single 25% split left ~25 solutions to
 * judge it by, and its AUC swung between 0.64 and 1.0 from one retraining
 * to the next. A fold's critic trains on the pairs whose two samples are
 * both outside the fold; the pairs with both inside it are its held-out
 * pairs (pairAccuracy); pairs across folds are in neither.
 *
 * Trainable whenever there is something to rank by: binary labels of both
 * classes, or pairs (with binary labels of one class or none, auc is null
 * and pairAccuracy judges it). Binary labels of one class and no pairs
 * still train (auc null, as before); neither binary labels nor pairs throws.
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
    pairWeight: options.pairWeight ?? CRITIC_PAIR_WEIGHT,
    id: options.id ?? 'critic',
  };
  const pairs = options.pairs ?? [];
  if (samples.length < 8) throw new Error(`a critic needs at least 8 rated solutions, got ${samples.length}`);
  checkInputs(samples, pairs, fit.pairWeight);
  const binary = samples.flatMap((s, i) => (s.votes > 0 ? [i] : []));
  if (binary.length === 0 && pairs.length === 0) throw new Error('a critic needs binary votes or pair votes to learn from; these samples have neither');
  const requestedFolds = options.folds ?? 5;
  if (!Number.isInteger(requestedFolds) || requestedFolds < 2 || requestedFolds > 10) throw new RangeError(`folds must be an integer from 2 to 10, got ${requestedFolds}`);
  const folds = Math.min(samples.length, requestedFolds);

  const foldOf = stratifiedFolds(stratificationKeys(samples, pairs), folds, rng);
  const scores = new Array<number>(samples.length);
  let pairCorrect = 0;
  let pairTotal = 0;
  let heldOutPairs = 0;
  for (let fold = 0; fold < folds; fold++) {
    // The fold's training samples, and where each sample landed among them (-1: held out).
    const position = new Array<number>(samples.length).fill(-1);
    const train: CriticSample[] = [];
    samples.forEach((sample, i) => {
      if (foldOf[i] !== fold) position[i] = train.push(sample) - 1;
    });
    const trainPairs = pairs.flatMap((p) => (position[p.a]! >= 0 && position[p.b]! >= 0 ? [{ ...p, a: position[p.a]!, b: position[p.b]! }] : []));
    const scorer = new CriticScorer(fitCritic(tf, train, trainPairs, rng, fit));
    samples.forEach((sample, i) => {
      if (foldOf[i] === fold) scores[i] = scorer.score(sample.features);
    });
    for (const p of pairs) {
      if (p.outcome === 0.5 || foldOf[p.a] !== fold || foldOf[p.b] !== fold) continue;
      const weight = p.weight ?? 1;
      const [better, worse] = p.outcome > 0.5 ? [p.a, p.b] : [p.b, p.a];
      const agree = scores[better]! > scores[worse]! ? 1 : scores[better] === scores[worse] ? 0.5 : 0;
      pairCorrect += weight * agree;
      pairTotal += weight;
      heldOutPairs++;
    }
  }
  const labels = binary.map((i) => samples[i]!.target >= 0.5);
  const binaryScores = binary.map((i) => scores[i]!);
  const auc = rocAuc(binaryScores, labels);
  const pairAccuracy = heldOutPairs > 0 ? pairCorrect / pairTotal : null;
  const correct = binaryScores.filter((score, k) => score >= 0.5 === labels[k]).length;
  return {
    model: fitCritic(tf, samples, pairs, rng, fit),
    metrics: {
      auc: Number.isFinite(auc) ? auc : null,
      accuracy: binary.length > 0 ? correct / binary.length : (pairAccuracy ?? 0.5),
      trainSamples: samples.length,
      heldOutSamples: samples.length,
      folds,
      binarySamples: binary.length,
      pairAccuracy,
      trainPairs: pairs.length,
      heldOutPairs,
    },
    outOfFold: scores,
  };
}

/** Throws a clear error for a sample or pair that cannot be trained on. */
function checkInputs(samples: readonly CriticSample[], pairs: readonly CriticPair[], pairWeight: number): void {
  samples.forEach((s, i) => {
    if (!(Number.isFinite(s.votes) && s.votes >= 0)) throw new RangeError(`sample ${i}: votes must be a number >= 0, got ${s.votes}`);
    if (s.votes > 0 && !(s.target >= 0 && s.target <= 1)) throw new RangeError(`sample ${i}: target must be in [0, 1], got ${s.target}`);
  });
  pairs.forEach((p, k) => {
    for (const side of [p.a, p.b]) {
      if (!Number.isInteger(side) || side < 0 || side >= samples.length) throw new RangeError(`pair ${k}: ${side} is not a sample index (0..${samples.length - 1})`);
    }
    if (p.a === p.b) throw new RangeError(`pair ${k}: a solution compared with itself (${p.a})`);
    if (!(p.outcome >= 0 && p.outcome <= 1)) throw new RangeError(`pair ${k}: outcome must be in [0, 1], got ${p.outcome}`);
    if (p.weight !== undefined && !(Number.isFinite(p.weight) && p.weight > 0)) throw new RangeError(`pair ${k}: weight must be a number > 0, got ${p.weight}`);
  });
  if (!(Number.isFinite(pairWeight) && pairWeight >= 0)) throw new RangeError(`pairWeight must be a number >= 0, got ${pairWeight}`);
}

/**
 * What the folds are stratified on, per sample: its vote share when it has
 * binary votes, else its share of pair wins (ties half), 0.5 without either.
 * With binary votes only these are the targets, and the folds as before.
 */
function stratificationKeys(samples: readonly CriticSample[], pairs: readonly CriticPair[]): { target: number }[] {
  const won = new Array<number>(samples.length).fill(0);
  const played = new Array<number>(samples.length).fill(0);
  for (const p of pairs) {
    const weight = p.weight ?? 1;
    won[p.a]! += weight * p.outcome;
    won[p.b]! += weight * (1 - p.outcome);
    played[p.a]! += weight;
    played[p.b]! += weight;
  }
  return samples.map((s, i) => ({ target: s.votes > 0 ? s.target : played[i]! > 0 ? won[i]! / played[i]! : 0.5 }));
}

/** The `step`-th batch of `size` items of a shuffled order (the last ones may be short or empty). */
function batchOf(order: readonly number[], step: number, size: number): number[] {
  return order.slice(step * size, (step + 1) * size);
}

/** One critic fitted on `train` and its `pairs` (indices into `train`): standardisation from these samples only, then Adam. */
function fitCritic(tf: Tf, train: readonly CriticSample[], pairs: readonly CriticPair[], rng: Rng, options: FitOptions): CriticModel {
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
  const standardised = train.map((s) => Array.from({ length: FEATURE_COUNT }, (_, k) => (s.features[k]! - mean[k]!) / scale[k]!));
  const labelled = train.flatMap((s, i) => (s.votes > 0 ? [i] : []));
  // The score, clipped away from 0 and 1 so that its logs stay finite.
  const scoreOf = (x: Tensor) => tf.clipByValue(tf.div(tf.add(model.apply(x) as Tensor, 1), 2), 1e-6, 1 - 1e-6);
  // f = logit(score) = 2z, z the output unit's pre-activation, computed as the network does up to its last tanh:
  // exact where a logit of the clipped score would saturate, and the output bias cancels in f(a) - f(b)
  // bit for bit (Adam would otherwise take full steps on its rounding-error gradient).
  const layers = model.layers;
  const output = layers[layers.length - 1]!;
  const outputKernel = output.trainableWeights.find((v) => v.name.includes('kernel'))!;
  const outputBias = output.trainableWeights.find((v) => v.name.includes('bias'))!;
  const logitOf = (x: Tensor) => {
    const hidden = layers.slice(0, -1).reduce((h, layer) => layer.apply(h) as Tensor, x);
    return tf.mul(2, tf.add(tf.matMul(hidden, outputKernel.read()), outputBias.read()));
  };
  const pairWeight = (p: CriticPair) => options.pairWeight * (p.weight ?? 1);

  // Binary samples in batches of batchSize as without pairs; with pairs, as many steps as the larger of
  // the two needs in batches of batchSize, each list spread evenly over them.
  const binarySteps = Math.ceil(labelled.length / options.batchSize);
  const steps = Math.max(binarySteps, Math.ceil(pairs.length / options.batchSize));
  const binarySize = steps === binarySteps ? options.batchSize : Math.ceil(labelled.length / steps);
  const pairSize = Math.ceil(pairs.length / steps);

  for (let epoch = 0; epoch < options.epochs; epoch++) {
    // Each epoch shuffles the samples' own order afresh (as before pairs: the same draws without them).
    const binaryOrder = [...labelled];
    shuffle(binaryOrder, rng);
    const pairOrder = pairs.map((_, k) => k);
    if (pairs.length > 0) shuffle(pairOrder, rng);
    for (let step = 0; step < steps; step++) {
      const batchIndices = batchOf(binaryOrder, step, binarySize);
      const batch = batchIndices.map((i) => train[i]!);
      const pairBatch = batchOf(pairOrder, step, pairSize).map((k) => pairs[k]!);
      const totalWeight = batch.reduce((sum, s) => sum + Math.max(1, s.votes), 0) + pairBatch.reduce((sum, p) => sum + pairWeight(p), 0);
      if (totalWeight === 0) continue;
      const inputs: Tensor[] = [];
      const tensor = (values: number[][]) => {
        const t = tf.tensor2d(values);
        inputs.push(t);
        return t;
      };
      const x = batch.length > 0 ? tensor(batchIndices.map((i) => standardised[i]!)) : null;
      const y = batch.length > 0 ? tensor(batch.map((s) => [s.target])) : null;
      const w = batch.length > 0 ? tensor(batch.map((s) => [Math.max(1, s.votes)])) : null;
      const xa = pairBatch.length > 0 ? tensor(pairBatch.map((p) => standardised[p.a]!)) : null;
      const xb = pairBatch.length > 0 ? tensor(pairBatch.map((p) => standardised[p.b]!)) : null;
      const t = pairBatch.length > 0 ? tensor(pairBatch.map((p) => [p.outcome])) : null;
      const wp = pairBatch.length > 0 ? tensor(pairBatch.map((p) => [pairWeight(p)])) : null;
      optimizer.minimize(() => {
        let sum: Tensor = tf.scalar(0);
        if (x && y && w) {
          const p = scoreOf(x);
          const loss = tf.neg(tf.add(tf.mul(y, tf.log(p)), tf.mul(tf.sub(1, y), tf.log(tf.sub(1, p)))));
          sum = tf.add(sum, tf.sum(tf.mul(loss, w)));
        }
        if (xa && xb && t && wp) {
          // Cross-entropy of sigma(d) against t, d = f(a) - f(b): softplus(d) - t * d, stable for any d.
          const d = tf.sub(logitOf(xa), logitOf(xb));
          const loss = tf.sub(tf.softplus(d), tf.mul(t, d));
          sum = tf.add(sum, tf.sum(tf.mul(loss, wp)));
        }
        let total = tf.div(sum, totalWeight);
        if (options.l2 > 0) for (const kernel of kernels) total = tf.add(total, tf.mul(options.l2, tf.sum(tf.square(kernel.read()))));
        return total as import('@tensorflow/tfjs').Scalar;
      });
      tf.dispose(inputs);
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
