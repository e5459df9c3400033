import {
  createRng,
  CriticScorer,
  criticLayout,
  decodeGenome,
  exportController,
  criticModelSchema,
  FEATURE_NAMES,
  FEATURE_VERSION,
  rocAuc,
  trainCritic,
  type CriticMetrics,
  type CriticModel,
  type CriticSample,
} from '@crowdanim/core';
import type { Store } from '../repositories/store.js';
import { clipFeatures, criticView, storedConfig } from './margin.js';

/** What the tfjs artefacts say about using them (model.json's userDefinedMetadata). */
export const CRITIC_TFJS_USAGE =
  'input: the motion features (featureNames, core/src/critic/features.ts) of a clip, each standardised as (x - mean) / scale; output y in [-1, 1]; score = (y + 1) / 2, the predicted share of "natural and life-like" votes';

/** A critic needs this many labelled solutions (core's trainCritic: at least one per fold of its 5-fold metrics, and a few more). */
export const MIN_CRITIC_SOLUTIONS = 8;

/** Everything a training reads from the database, as plain data (it crosses to a worker thread). */
export interface CriticTrainingJob {
  seed: number;
  epochs?: number | undefined;
  /** Solutions with enough votes: id, config JSON, stored clip, votes. */
  rated: { id: number; config: string; clip: Uint8Array; voteSum: number; voteCount: number }[];
  /** Every solution, for the new critic's view of each. */
  solutions: { id: number; config: string; clip: Uint8Array }[];
  /**
   * The newest critic when the job was read (model JSON) and the solutions it
   * learned from, so that it can be scored on the labelled solutions it never saw.
   */
  incumbent?: { id: number; model: string; learnedFrom: number[] } | undefined;
}

/** A trained critic before it is stored: the model, its metrics, its tfjs artefacts and its score of every solution. */
export interface ComputedCritic {
  model: CriticModel;
  metrics: CriticMetrics;
  /** tfjs model.json (naming weights.bin), as an object. */
  modelJson: Record<string, unknown>;
  weights: Uint8Array;
  /** [solution id, score, margin]. */
  views: [number, number, number][];
  ratings: number;
  solutions: number;
  /**
   * The new critic against the incumbent on the labelled solutions the
   * incumbent never learned from (null without an incumbent, a critic of
   * other features, fewer than COMPARISON_MIN_SOLUTIONS such solutions, or
   * fewer than COMPARISON_MIN_PER_CLASS of a class among them): the AUC of
   * each there, the new one's out of fold.
   * A 5-fold AUC on a first critic's 24 solutions is a poor yardstick for
   * one on 96: compared so, a lucky 0.688 kept every later critic out of a
   * loop (docs/crowd-loop.md).
   */
  comparison: CriticComparison | null;
}

export interface CriticComparison {
  incumbentId: number;
  solutions: number;
  auc: number;
  incumbentAuc: number;
}

/** Fewer unseen solutions than this, or fewer than COMPARISON_MIN_PER_CLASS of either class, and the retrainer compares stored AUCs instead. */
export const COMPARISON_MIN_SOLUTIONS = 10;
/** With 9 good and 1 bad, one solution would decide the comparison. */
export const COMPARISON_MIN_PER_CLASS = 3;

export interface TrainedCritic {
  id: number;
  model: CriticModel;
  metrics: CriticMetrics;
  ratings: number;
  solutions: number;
}

/** Reads a training job: the labelled solutions (at least `minVotes` votes) and every solution to rescore, and the newest rating's id. */
export async function readTrainingJob(
  repos: Store,
  options: { seed: number; minVotes: number; epochs?: number | undefined },
): Promise<{ job: CriticTrainingJob; watermark: number }> {
  const watermark = await repos.critics.ratingWatermark();
  const rated = (await repos.critics.rated(options.minVotes)).map((row) => ({ id: row.id, config: row.config, clip: row.clip, voteSum: row.vote_sum, voteCount: row.vote_count }));
  const solutions = (await repos.critics.all()).map((row) => ({ id: row.id, config: row.config, clip: row.clip }));
  const latest = await repos.critics.latest();
  const learnedFrom = latest && latest.rating_watermark > 0 ? await repos.critics.labelledAt(latest.rating_watermark, options.minVotes) : [];
  // What the newest critic learned from, told from its rating watermark and this vote threshold; when that does not
  // account for every solution it was trained on (another threshold, a critic older than the watermark, ratings stored
  // between its two reads), no incumbent: the retrainer then compares the stored 5-fold AUCs.
  const incumbent = latest && learnedFrom.length === latest.solutions ? { id: latest.id, model: latest.model, learnedFrom } : undefined;
  return { job: { seed: options.seed, epochs: options.epochs, rated, solutions, incumbent }, watermark };
}

/**
 * Trains a critic on a job's labelled solutions (features of the stored
 * clip; target the average vote, weighted by the votes), exports it as a
 * tfjs LayersModel and scores every solution with it. CPU-bound (tfjs):
 * the server runs it on a worker thread. Deterministic for a seed.
 */
export async function computeCritic(job: CriticTrainingJob): Promise<ComputedCritic> {
  const samples: CriticSample[] = [];
  let ratings = 0;
  for (const row of job.rated) {
    samples.push({ features: clipFeatures(storedConfig(row.config), row.clip), target: row.voteSum / row.voteCount, votes: row.voteCount });
    ratings += row.voteCount;
  }
  const { model, metrics, outOfFold } = await trainCritic(samples, createRng('seeded', job.seed), {
    ...(job.epochs !== undefined ? { epochs: job.epochs } : {}),
    // Renamed "critic-<id>" once stored.
    id: 'critic',
  });
  // The same network as a tfjs LayersModel (bit-identical to the plain kernel the server and fitness use).
  const exported = await exportController(criticLayout(model), decodeGenome(model.weights), 'weights.bin');
  const scorer = new CriticScorer(model);
  const views: [number, number, number][] = job.solutions.map((row) => {
    const view = criticView(scorer, storedConfig(row.config), row.clip);
    return [row.id, view.score, view.margin];
  });
  return {
    model,
    metrics,
    modelJson: exported.modelJson as unknown as Record<string, unknown>,
    weights: exported.weights,
    views,
    ratings,
    solutions: samples.length,
    comparison: compareWithIncumbent(job, samples, outOfFold),
  };
}

function compareWithIncumbent(job: CriticTrainingJob, samples: readonly CriticSample[], outOfFold: readonly number[]): CriticComparison | null {
  const { incumbent } = job;
  if (!incumbent) return null;
  const parsed = criticModelSchema.safeParse(JSON.parse(incumbent.model));
  if (!parsed.success || parsed.data.featureVersion !== FEATURE_VERSION) return null;
  const seen = new Set(incumbent.learnedFrom);
  const unseen = job.rated.flatMap((row, i) => (seen.has(row.id) ? [] : [i]));
  if (unseen.length < COMPARISON_MIN_SOLUTIONS) return null;
  const labels = unseen.map((i) => samples[i]!.target >= 0.5);
  const good = labels.filter(Boolean).length;
  if (Math.min(good, labels.length - good) < COMPARISON_MIN_PER_CLASS) return null;
  const scorer = new CriticScorer(parsed.data);
  const incumbentAuc = rocAuc(
    unseen.map((i) => scorer.score(samples[i]!.features)),
    labels,
  );
  const auc = rocAuc(
    unseen.map((i) => outOfFold[i]!),
    labels,
  );
  if (!Number.isFinite(incumbentAuc) || !Number.isFinite(auc)) return null;
  return { incumbentId: incumbent.id, solutions: unseen.length, auc, incumbentAuc };
}

/** tfjs model.json with the critic's metadata (its id, features and standardisation). */
function tfjsModelJson(computed: ComputedCritic, model: CriticModel): string {
  return JSON.stringify({
    ...computed.modelJson,
    userDefinedMetadata: { critic: { id: model.id, featureVersion: model.featureVersion, featureNames: FEATURE_NAMES, mean: model.mean, scale: model.scale, usage: CRITIC_TFJS_USAGE } },
  });
}

/**
 * Stores a computed critic as the newest, named "critic-<id>" (the id a
 * config's fitness.critic then carries), and every solution's view under it,
 * in one transaction. Returns the stored model with its final id.
 */
export async function storeCritic(repos: Store, computed: ComputedCritic, options: { now: number; watermark: number }): Promise<{ id: number; model: CriticModel }> {
  const { metrics } = computed;
  const named = (id: number): CriticModel => ({ ...computed.model, id: `critic-${id}` });
  const id = await repos.storeCritic({
    createdAt: options.now,
    ratings: computed.ratings,
    solutions: computed.solutions,
    auc: Number.isFinite(metrics.auc) ? metrics.auc : null,
    accuracy: metrics.accuracy,
    metrics: JSON.stringify(metrics),
    tfjsWeights: computed.weights,
    ratingWatermark: options.watermark,
    named: (criticId) => {
      const model = named(criticId);
      return { model: JSON.stringify(model), tfjsModel: tfjsModelJson(computed, model) };
    },
    views: computed.views,
  });
  return { id, model: named(id) };
}

/**
 * Trains the naturalness critic on every solution with at least `minVotes`
 * votes and stores it as the newest critic, in this thread (pnpm
 * critic:train; the server's own retraining runs computeCritic on a worker
 * thread). Deterministic for a seed.
 */
export async function trainCriticFromDatabase(
  repos: Store,
  options: { seed: number; minVotes: number; epochs?: number; now: () => number },
): Promise<TrainedCritic> {
  const { job, watermark } = await readTrainingJob(repos, options);
  const computed = await computeCritic(job);
  const { id, model } = await storeCritic(repos, computed, { now: options.now(), watermark });
  return { id, model, metrics: computed.metrics, ratings: computed.ratings, solutions: computed.solutions };
}
