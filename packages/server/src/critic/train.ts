import {
  createRng,
  decodeClip,
  framesOf,
  getBuiltInSkeleton,
  motionFeatures,
  parseExperimentConfig,
  trainCritic,
  type CriticMetrics,
  type CriticModel,
  type CriticSample,
} from '@crowdanim/core';
import type { Repositories } from '../repositories/index.js';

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
 * its votes) and stores it as the newest critic. Deterministic for a seed.
 */
export async function trainCriticFromDatabase(
  repos: Repositories,
  options: { seed: number; minVotes: number; epochs?: number; now: () => number },
): Promise<TrainedCritic> {
  const samples: CriticSample[] = [];
  let ratings = 0;
  for (const row of repos.critics.rated(options.minVotes)) {
    const config = parseExperimentConfig(JSON.parse(row.config));
    const skeleton = typeof config.skeleton === 'string' ? getBuiltInSkeleton(config.skeleton) : config.skeleton;
    const clip = decodeClip(new Uint8Array(row.clip.buffer, row.clip.byteOffset, row.clip.byteLength));
    samples.push({ features: motionFeatures(framesOf(clip), skeleton, config.episodeSeconds), target: row.vote_sum / row.vote_count, votes: row.vote_count });
    ratings += row.vote_count;
  }
  const { model, metrics } = await trainCritic(samples, createRng('seeded', options.seed), {
    ...(options.epochs !== undefined ? { epochs: options.epochs } : {}),
    id: `critic-${options.now()}`,
  });
  const id = repos.critics.insert({
    createdAt: options.now(),
    ratings,
    solutions: samples.length,
    auc: Number.isFinite(metrics.auc) ? metrics.auc : null,
    accuracy: metrics.accuracy,
    metrics: JSON.stringify(metrics),
    model: JSON.stringify(model),
  });
  return { id, model, metrics, ratings, solutions: samples.length };
}
