import {
  createRng,
  CriticScorer,
  criticLayout,
  decodeGenome,
  exportController,
  FEATURE_NAMES,
  trainCritic,
  type CriticMetrics,
  type CriticModel,
  type CriticSample,
} from '@crowdanim/core';
import type { Repositories } from '../repositories/index.js';
import { clipFeatures, criticMargin, storedConfig } from './margin.js';

/** What the tfjs artefacts say about using them (model.json's userDefinedMetadata). */
export const CRITIC_TFJS_USAGE =
  'input: the motion features (featureNames, core/src/critic/features.ts) of a clip, each standardised as (x - mean) / scale; output y in [-1, 1]; score = (y + 1) / 2, the predicted share of "natural and life-like" votes';

export interface TrainedCritic {
  id: number;
  model: CriticModel;
  metrics: CriticMetrics;
  ratings: number;
  solutions: number;
}

/**
 * Trains the naturalness critic on every solution with at least `minVotes`
 * votes (features of its stored clip; target its average vote, weighted by
 * its votes) and stores it as the newest critic, with its tfjs LayersModel
 * artefacts, and rescores every solution's critic margin. Deterministic for
 * a seed.
 */
export async function trainCriticFromDatabase(
  repos: Repositories,
  options: { seed: number; minVotes: number; epochs?: number; now: () => number },
): Promise<TrainedCritic> {
  const samples: CriticSample[] = [];
  let ratings = 0;
  for (const row of repos.critics.rated(options.minVotes)) {
    samples.push({ features: clipFeatures(storedConfig(row.config), row.clip), target: row.vote_sum / row.vote_count, votes: row.vote_count });
    ratings += row.vote_count;
  }
  const { model, metrics } = await trainCritic(samples, createRng('seeded', options.seed), {
    ...(options.epochs !== undefined ? { epochs: options.epochs } : {}),
    id: `critic-${options.now()}`,
  });
  // The same network as a tfjs LayersModel (bit-identical to the plain kernel the server and fitness use).
  const exported = await exportController(criticLayout(model), decodeGenome(model.weights), 'weights.bin');
  const modelJson = {
    ...exported.modelJson,
    userDefinedMetadata: { critic: { id: model.id, featureVersion: model.featureVersion, featureNames: FEATURE_NAMES, mean: model.mean, scale: model.scale, usage: CRITIC_TFJS_USAGE } },
  };
  // Every solution's margin under the new critic (policy `active` asks about the least sure first).
  const scorer = new CriticScorer(model);
  const margins: [number, number][] = [];
  for (const row of repos.critics.all()) margins.push([row.id, criticMargin(scorer, storedConfig(row.config), row.clip)]);
  const id = repos.db.transaction(() => {
    const stored = repos.critics.insert({
      createdAt: options.now(),
      ratings,
      solutions: samples.length,
      auc: Number.isFinite(metrics.auc) ? metrics.auc : null,
      accuracy: metrics.accuracy,
      metrics: JSON.stringify(metrics),
      model: JSON.stringify(model),
      tfjsModel: JSON.stringify(modelJson),
      tfjsWeights: exported.weights,
    });
    for (const [solutionId, margin] of margins) repos.critics.setMargin(solutionId, margin);
    return stored;
  }).immediate();
  return { id, model, metrics, ratings, solutions: samples.length };
}
