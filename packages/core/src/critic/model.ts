import { z } from 'zod';
import { decodeGenome } from '../controller/genome.js';
import { ControllerKernel } from '../controller/kernel.js';
import { networkLayout, type NetworkLayout } from '../controller/layout.js';
import { FEATURE_COUNT, FEATURE_VERSION } from './features.js';

/**
 * The naturalness critic: a small tanh network from standardised motion
 * features (features.ts) to a score in [0, 1], the predicted share of
 * "natural and life-like" votes. Its weights use the controller's genome
 * layout, so the plain kernel runs it bit-identically to tfjs, in every
 * engine: a config that carries a critic re-simulates to the same fitness.
 *
 * score = (tanh(output) + 1) / 2, the logistic function of 2 * output.
 */
export const CRITIC_FORMAT_VERSION = 1;
export const MAX_CRITIC_UNITS = 64;

export const criticModelSchema = z
  .object({
    format: z.literal(CRITIC_FORMAT_VERSION),
    /** Which motion features (features.ts FEATURE_VERSION) it reads. */
    featureVersion: z.literal(FEATURE_VERSION),
    /** A label of the trained model, e.g. "critic-7"; informative only. */
    id: z.string().max(100).default('critic'),
    hidden: z.array(z.int().min(1).max(MAX_CRITIC_UNITS)).max(3),
    /** Per feature: (x - mean) / scale before the network. */
    mean: z.array(z.number().finite()).length(FEATURE_COUNT),
    scale: z.array(z.number().finite().positive()).length(FEATURE_COUNT),
    /** Base64 little-endian float32 weights, genome order (controller/layout.ts). */
    weights: z.string(),
  })
  .strict()
  .superRefine((model, ctx) => {
    const expected = networkLayout([FEATURE_COUNT, ...model.hidden, 1]).genomeLength;
    let length = -1;
    try {
      const genome = decodeGenome(model.weights);
      length = genome.length;
      if (genome.some((v) => !Number.isFinite(v))) ctx.addIssue({ code: 'custom', path: ['weights'], message: 'weights hold a non-finite value' });
    } catch (error) {
      ctx.addIssue({ code: 'custom', path: ['weights'], message: (error as Error).message });
      return;
    }
    if (length !== expected) {
      ctx.addIssue({ code: 'custom', path: ['weights'], message: `weights have ${length} values; hidden ${JSON.stringify(model.hidden)} needs ${expected}` });
    }
  });

export type CriticModel = z.output<typeof criticModelSchema>;

export function criticLayout(model: Pick<CriticModel, 'hidden'>): NetworkLayout {
  return networkLayout([FEATURE_COUNT, ...model.hidden, 1]);
}

/** Scores feature vectors with a critic; reusable, not re-entrant. */
export class CriticScorer {
  private readonly kernel: ControllerKernel;
  private readonly weights: Float32Array;

  constructor(readonly model: CriticModel) {
    this.kernel = new ControllerKernel(criticLayout(model));
    this.weights = decodeGenome(model.weights);
  }

  /** The critic's score in [0, 1] for one feature vector. */
  score(features: ArrayLike<number>): number {
    const input = this.kernel.input;
    for (let i = 0; i < FEATURE_COUNT; i++) input[i] = (features[i]! - this.model.mean[i]!) / this.model.scale[i]!;
    return (this.kernel.forward(this.weights)[0]! + 1) / 2;
  }
}

/** Area under the ROC curve of scores against binary labels (ties count half); NaN without both classes. */
export function rocAuc(scores: readonly number[], labels: readonly boolean[]): number {
  let positives = 0;
  let negatives = 0;
  let wins = 0;
  for (let i = 0; i < scores.length; i++) {
    if (!labels[i]) continue;
    positives++;
    for (let j = 0; j < scores.length; j++) {
      if (labels[j]) continue;
      wins += scores[i]! > scores[j]! ? 1 : scores[i] === scores[j] ? 0.5 : 0;
    }
  }
  for (const label of labels) if (!label) negatives++;
  return positives === 0 || negatives === 0 ? NaN : wins / (positives * negatives);
}
