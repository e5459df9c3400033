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
  type CriticPair,
  type CriticSample,
} from '@crowdanim/core';
import type { Store } from '../repositories/store.js';
import { clipFeatures, criticView, storedConfig } from './margin.js';

/** What the tfjs artefacts say about using them (model.json's userDefinedMetadata). */
export const CRITIC_TFJS_USAGE =
  'input: the motion features (featureNames, core/src/critic/features.ts) of a clip, each standardised as (x - mean) / scale; output y in [-1, 1]; score = (y + 1) / 2, the predicted share of "natural and life-like" votes';

/** A critic needs this many labelled solutions (core's trainCritic: at least one per fold of its 5-fold metrics, and a few more). */
export const MIN_CRITIC_SOLUTIONS = 8;

/**
 * A solution in at least this many pair votes (gold pairs not counted) is
 * labelled, as one with CROWDANIM_CRITIC_MIN_VOTES binary votes is (the
 * default of both is 3). A pair vote is a judgement about both of its
 * solutions, and the pairs a solution is in place it against that many
 * others: with one or two it would be one edge of a sparse graph, whose
 * order the critic can fit without learning anything. Solutions under both
 * thresholds stay out, and so do their pair votes (a pair is trained on
 * only when both of its solutions are labelled).
 */
export const MIN_CRITIC_PAIR_VOTES = 3;

/** A pair vote of a training job, by solution id. */
export interface CriticJobPair {
  left: number;
  right: number;
  choice: 'left' | 'right' | 'tie';
}

/** Everything a training reads from the database, as plain data (it crosses to a worker thread). */
export interface CriticTrainingJob {
  seed: number;
  epochs?: number | undefined;
  /**
   * The labelled solutions: id, config JSON, stored clip, binary votes
   * (0 and 0 for a solution labelled by its pair votes only, below the vote
   * threshold: it has no binary label then).
   */
  rated: { id: number; config: string; clip: Uint8Array; voteSum: number; voteCount: number }[];
  /** The non-gold pair votes between two labelled solutions, up to the job's pair watermark. */
  pairs: CriticJobPair[];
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
  comparison: CriticComparison | CriticPairComparison | null;
}

/** The two critics' AUCs on the binary labels of the solutions the incumbent never learned from. */
export interface CriticComparison {
  incumbentId: number;
  solutions: number;
  auc: number;
  incumbentAuc: number;
}

/**
 * When those solutions' binary labels cannot be compared on (too few, or too
 * few of a class): the two critics' pair accuracy on the decisive pair votes
 * between two such solutions, the new one's from its out-of-fold scores
 * (the critic that scored each side trained neither on that side nor on the
 * pair, as the pooled out-of-fold AUC does).
 */
export interface CriticPairComparison {
  incumbentId: number;
  solutions: number;
  pairs: number;
  pairAccuracy: number;
  incumbentPairAccuracy: number;
}

/** Fewer unseen solutions than this, or fewer than COMPARISON_MIN_PER_CLASS of either class, and the comparison is on pairs, or else the retrainer compares stored metrics. */
export const COMPARISON_MIN_SOLUTIONS = 10;
/** With 9 good and 1 bad, one solution would decide the comparison. */
export const COMPARISON_MIN_PER_CLASS = 3;
/** Decisive pair votes among the unseen solutions a pair comparison needs: with 20 the pair accuracy's standard error is about 0.1. */
export const COMPARISON_MIN_PAIRS = 20;

export interface TrainedCritic {
  id: number;
  model: CriticModel;
  metrics: CriticMetrics;
  ratings: number;
  solutions: number;
}

/**
 * Reads a training job: the labelled solutions (at least `minVotes` votes,
 * or in at least MIN_CRITIC_PAIR_VOTES pair votes), the pair votes between
 * them and every solution to rescore; and the newest rating's and pair
 * vote's ids (the watermarks: the pair votes read are those up to its own).
 */
export async function readTrainingJob(
  repos: Store,
  options: { seed: number; minVotes: number; epochs?: number | undefined },
): Promise<{ job: CriticTrainingJob; watermark: number; pairWatermark: number }> {
  const [watermark, pairWatermark] = [await repos.critics.ratingWatermark(), await repos.critics.pairWatermark()];
  const rated = (await repos.critics.rated(options.minVotes, MIN_CRITIC_PAIR_VOTES, pairWatermark)).map((row) => {
    // Below the vote threshold a solution is labelled by its pairs only: its few binary votes are no label.
    const binary = row.vote_count >= options.minVotes;
    return { id: row.id, config: row.config, clip: row.clip, voteSum: binary ? row.vote_sum : 0, voteCount: binary ? row.vote_count : 0 };
  });
  const labelled = new Set(rated.map((row) => row.id));
  const pairs = (await repos.critics.pairVotes(pairWatermark))
    .filter((vote) => labelled.has(vote.left_id) && labelled.has(vote.right_id))
    .map((vote) => ({ left: vote.left_id, right: vote.right_id, choice: vote.choice }));
  const solutions = (await repos.critics.all()).map((row) => ({ id: row.id, config: row.config, clip: row.clip }));
  const latest = await repos.critics.latest();
  const known = latest !== undefined && (latest.rating_watermark > 0 || latest.pair_watermark > 0);
  const learnedFrom = known ? await repos.critics.labelledAt({ ratings: latest.rating_watermark, pairs: latest.pair_watermark }, options.minVotes, MIN_CRITIC_PAIR_VOTES) : [];
  // What the newest critic learned from, told from its watermarks and these thresholds; when that does not
  // account for every solution it was trained on (another threshold, a critic older than the watermark, ratings stored
  // between its reads), no incumbent: the retrainer then compares the stored 5-fold metrics.
  const incumbent = latest && learnedFrom.length === latest.solutions ? { id: latest.id, model: latest.model, learnedFrom } : undefined;
  return { job: { seed: options.seed, epochs: options.epochs, rated, pairs, solutions, incumbent }, watermark, pairWatermark };
}

/** The job's pair votes as core's pairs: indices into `rated`, outcome 1 when the left one was chosen. */
function corePairs(job: CriticTrainingJob): CriticPair[] {
  const index = new Map(job.rated.map((row, i) => [row.id, i]));
  return job.pairs.flatMap((pair) => {
    const a = index.get(pair.left);
    const b = index.get(pair.right);
    if (a === undefined || b === undefined) return [];
    return [{ a, b, outcome: pair.choice === 'left' ? 1 : pair.choice === 'right' ? 0 : 0.5 }];
  });
}

/**
 * Trains a critic on a job's labelled solutions (features of the stored
 * clip; target the average vote, weighted by the votes) and its pair votes
 * (core's pair loss, each vote weighted as one binary vote), exports it as a
 * tfjs LayersModel and scores every solution with it. CPU-bound (tfjs):
 * the server runs it on a worker thread. Deterministic for a seed.
 */
export async function computeCritic(job: CriticTrainingJob): Promise<ComputedCritic> {
  const samples: CriticSample[] = [];
  let ratings = 0;
  for (const row of job.rated) {
    samples.push({ features: clipFeatures(storedConfig(row.config), row.clip), target: row.voteCount > 0 ? row.voteSum / row.voteCount : 0.5, votes: row.voteCount });
    ratings += row.voteCount;
  }
  const pairs = corePairs(job);
  // Pair votes are ratings too (the votes behind the critic, and what the retraining trigger counts).
  ratings += pairs.length;
  const { model, metrics, outOfFold } = await trainCritic(samples, createRng('seeded', job.seed), {
    ...(job.epochs !== undefined ? { epochs: job.epochs } : {}),
    pairs,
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
    comparison: compareWithIncumbent(job, samples, pairs, outOfFold),
  };
}

/**
 * The new critic against the incumbent on the labelled solutions the
 * incumbent never learned from: on their binary labels when there are
 * enough of each class, else on the decisive pair votes between two of them.
 */
function compareWithIncumbent(
  job: CriticTrainingJob,
  samples: readonly CriticSample[],
  pairs: readonly CriticPair[],
  outOfFold: readonly number[],
): CriticComparison | CriticPairComparison | null {
  const { incumbent } = job;
  if (!incumbent) return null;
  const parsed = criticModelSchema.safeParse(JSON.parse(incumbent.model));
  if (!parsed.success || parsed.data.featureVersion !== FEATURE_VERSION) return null;
  const seen = new Set(incumbent.learnedFrom);
  const isUnseen = job.rated.map((row) => !seen.has(row.id));
  const unseen = job.rated.flatMap((_, i) => (isUnseen[i] ? [i] : []));
  if (unseen.length < COMPARISON_MIN_SOLUTIONS) return null;
  const scorer = new CriticScorer(parsed.data);
  const incumbentScore = new Map<number, number>();
  const scoreOf = (i: number) => {
    let score = incumbentScore.get(i);
    if (score === undefined) incumbentScore.set(i, (score = scorer.score(samples[i]!.features)));
    return score;
  };
  const binary = unseen.filter((i) => samples[i]!.votes > 0);
  const labels = binary.map((i) => samples[i]!.target >= 0.5);
  const good = labels.filter(Boolean).length;
  if (binary.length >= COMPARISON_MIN_SOLUTIONS && Math.min(good, labels.length - good) >= COMPARISON_MIN_PER_CLASS) {
    const incumbentAuc = rocAuc(binary.map(scoreOf), labels);
    const auc = rocAuc(
      binary.map((i) => outOfFold[i]!),
      labels,
    );
    if (Number.isFinite(incumbentAuc) && Number.isFinite(auc)) return { incumbentId: incumbent.id, solutions: unseen.length, auc, incumbentAuc };
  }
  const decisive = pairs.filter((p) => p.outcome !== 0.5 && isUnseen[p.a] && isUnseen[p.b]);
  if (decisive.length < COMPARISON_MIN_PAIRS) return null;
  return {
    incumbentId: incumbent.id,
    solutions: unseen.length,
    pairs: decisive.length,
    pairAccuracy: pairAccuracy(decisive, (i) => outOfFold[i]!),
    incumbentPairAccuracy: pairAccuracy(decisive, scoreOf),
  };
}

/** Share of decisive pairs whose chosen side `score` puts higher (equal scores count half), as core's pairAccuracy. */
export function pairAccuracy(pairs: readonly CriticPair[], score: (index: number) => number): number {
  let right = 0;
  for (const p of pairs) {
    const [better, worse] = p.outcome > 0.5 ? [p.a, p.b] : [p.b, p.a];
    const [high, low] = [score(better), score(worse)];
    right += high > low ? 1 : high === low ? 0.5 : 0;
  }
  return right / pairs.length;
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
export async function storeCritic(repos: Store, computed: ComputedCritic, options: { now: number; watermark: number; pairWatermark?: number | undefined }): Promise<{ id: number; model: CriticModel }> {
  const { metrics } = computed;
  const named = (id: number): CriticModel => ({ ...computed.model, id: `critic-${id}` });
  const id = await repos.storeCritic({
    createdAt: options.now,
    ratings: computed.ratings,
    solutions: computed.solutions,
    auc: metrics.auc !== null && Number.isFinite(metrics.auc) ? metrics.auc : null,
    accuracy: metrics.accuracy,
    metrics: JSON.stringify(metrics),
    tfjsWeights: computed.weights,
    ratingWatermark: options.watermark,
    pairWatermark: options.pairWatermark ?? 0,
    named: (criticId) => {
      const model = named(criticId);
      return { model: JSON.stringify(model), tfjsModel: tfjsModelJson(computed, model) };
    },
    views: computed.views,
  });
  return { id, model: named(id) };
}

/**
 * Trains the naturalness critic on every labelled solution (at least
 * `minVotes` votes, or in MIN_CRITIC_PAIR_VOTES pair votes) and the pair
 * votes between them, and stores it as the newest critic, in this thread (pnpm
 * critic:train; the server's own retraining runs computeCritic on a worker
 * thread). Deterministic for a seed.
 */
export async function trainCriticFromDatabase(
  repos: Store,
  options: { seed: number; minVotes: number; epochs?: number; now: () => number },
): Promise<TrainedCritic> {
  const { job, watermark, pairWatermark } = await readTrainingJob(repos, options);
  const computed = await computeCritic(job);
  const { id, model } = await storeCritic(repos, computed, { now: options.now(), watermark, pairWatermark });
  return { id, model, metrics: computed.metrics, ratings: computed.ratings, solutions: computed.solutions };
}
