/**
 * Reliability-weighted aggregation: the Dawid–Skene model (A. P. Dawid and
 * A. M. Skene, "Maximum likelihood estimation of observer error-rates using
 * the EM algorithm", Applied Statistics 28(1), 1979) for two classes, with
 * two "coins" per rater: sensitivity s_j = P(yes | good) and specificity
 * t_j = P(no | poor). The one-coin form (s_j = t_j) cannot see that a rater
 * who always says yes carries no information when most solutions are good;
 * with two coins that rater has s = 1, t = 0 and weighs nothing.
 *
 * Each solution i has a hidden class z_i. EM alternates
 *
 *   E: logit P(z_i = good) = logit(prior) + sum over i's votes of
 *        weight_j * log(s_j / (1 - t_j))       for a yes,
 *        weight_j * log((1 - s_j) / t_j)       for a no;
 *      a rater no better than chance (s_j + t_j <= 1) counts 0, never backwards.
 *   M: s_j = (a + sum over j's yes votes of q_i) / (a + b + sum over j's votes of q_i),
 *      t_j likewise with 1 - q_i and no votes, a Beta(a, b) prior on each;
 *      prior = (1 + sum_i q_i) / (2 + N).
 *
 * A rater's reliability is the balanced accuracy (s_j + t_j) / 2: 0.5 for a
 * spammer voting at random and for an always-yes rater, 1 for a perfect one.
 * Gold solutions enter with their class fixed, and the first M step reads
 * only gold votes, so gold checks anchor the fit. A rater whose gold accuracy
 * is clearly below the threshold (the top of its 95% Wilson interval is
 * below it, with enough gold votes) or whose reliability is below it, or who
 * is banned, is down-weighted (weight_j = downWeight, 0 when banned): their
 * votes stay stored, exported and in the plain average, and count less here.
 */
import { wilsonInterval } from './wilson.js';

export interface ReliabilityVote {
  /** Index into the raters. */
  rater: number;
  /** Index into the items (solutions). */
  item: number;
  value: 0 | 1;
}

export interface ReliabilityOptions {
  /** Beta prior on a rater's accuracy: a pseudo-agreements, b pseudo-disagreements (default 4, 2: mean 0.67). */
  priorAgree?: number;
  priorDisagree?: number;
  /** Below this gold accuracy or fitted reliability a rater is down-weighted (default 0.6). */
  threshold?: number;
  /** Gold votes needed before the gold accuracy can down-weight a rater (default 3). */
  minGoldVotes?: number;
  /** A down-weighted rater's weight factor (default 0.1). */
  downWeight?: number;
  /** EM stops when no posterior moves more than this (default 1e-6) or after maxIterations (default 200). */
  tolerance?: number;
  maxIterations?: number;
}

export interface ReliabilityInput {
  raters: number;
  items: number;
  votes: readonly ReliabilityVote[];
  /** Known classes (gold): item index -> 1 good, 0 poor. */
  gold?: ReadonlyMap<number, 0 | 1>;
  /**
   * Answers to gold pairs (a poor gold against a good one): right when the
   * rater chose the good one. They count in the gold accuracy, as gold votes
   * do, but not in the fit's confusion (a comparison is no yes or no).
   */
  goldPairs?: readonly { rater: number; correct: boolean }[];
  /** Banned raters (weight 0). */
  banned?: ReadonlySet<number>;
}

export interface RaterFit {
  /** Balanced accuracy (sensitivity + specificity) / 2. */
  reliability: number;
  /** P(yes | good). */
  sensitivity: number;
  /** P(no | poor). */
  specificity: number;
  votes: number;
  goldVotes: number;
  /** Correct gold votes / gold votes; null without gold votes. */
  goldAccuracy: number | null;
  /** The weight factor applied (1, downWeight or 0). */
  weight: number;
  downWeighted: boolean;
}

export interface ReliabilityFit {
  /** P(good) per item; NaN for an item without votes (and not gold). */
  posterior: Float64Array;
  raters: RaterFit[];
  prior: number;
  iterations: number;
}

const EPSILON = 1e-4;
const clamp = (p: number) => Math.min(1 - EPSILON, Math.max(EPSILON, p));
const logit = (p: number) => Math.log(p / (1 - p));
const sigmoid = (x: number) => 1 / (1 + Math.exp(-x));

export function fitReliability(input: ReliabilityInput, options: ReliabilityOptions = {}): ReliabilityFit {
  const a = options.priorAgree ?? 4;
  const b = options.priorDisagree ?? 2;
  const threshold = options.threshold ?? 0.6;
  const minGold = options.minGoldVotes ?? 3;
  const downWeight = options.downWeight ?? 0.1;
  const tolerance = options.tolerance ?? 1e-6;
  const maxIterations = options.maxIterations ?? 200;
  const gold = input.gold ?? new Map<number, 0 | 1>();
  const banned = input.banned ?? new Set<number>();
  const { votes } = input;

  const votesOf = new Int32Array(input.raters);
  const goldVotes = new Int32Array(input.raters);
  const goldCorrect = new Int32Array(input.raters);
  const sum = new Float64Array(input.items);
  const count = new Int32Array(input.items);
  for (const vote of votes) {
    votesOf[vote.rater]!++;
    sum[vote.item]! += vote.value;
    count[vote.item]!++;
    const label = gold.get(vote.item);
    if (label !== undefined) {
      goldVotes[vote.rater]!++;
      if (label === vote.value) goldCorrect[vote.rater]!++;
    }
  }
  for (const answer of input.goldPairs ?? []) {
    goldVotes[answer.rater]!++;
    if (answer.correct) goldCorrect[answer.rater]!++;
  }

  // Start from the plain average (the gold class where known).
  const posterior = new Float64Array(input.items);
  for (let i = 0; i < input.items; i++) {
    const label = gold.get(i);
    posterior[i] = label !== undefined ? label : count[i]! > 0 ? sum[i]! / count[i]! : Number.NaN;
  }

  const goldAccuracy = (j: number) => (goldVotes[j]! > 0 ? goldCorrect[j]! / goldVotes[j]! : null);
  // Only clear evidence counts: the 95% Wilson interval of the gold accuracy lies below the threshold.
  const lowGold = (j: number) => goldVotes[j]! >= minGold && wilsonInterval(goldCorrect[j]!, goldVotes[j]!).upper < threshold;
  const prior0 = a / (a + b);
  const sensitivity = new Float64Array(input.raters).fill(prior0);
  const specificity = new Float64Array(input.raters).fill(prior0);
  const factor = new Float64Array(input.raters);
  const yesGood = new Float64Array(input.raters);
  const good = new Float64Array(input.raters);
  const noPoor = new Float64Array(input.raters);
  const poor = new Float64Array(input.raters);
  const score = new Float64Array(input.items);
  const balanced = (j: number) => (sensitivity[j]! + specificity[j]!) / 2;
  let prior = 0.5;
  let iterations = 0;

  for (; iterations < maxIterations; iterations++) {
    // M step. The first reads the gold votes only (when there are any):
    // started from the plain average, raters who always say yes would agree
    // with its bias and EM could settle on their side.
    const goldOnly = iterations === 0 && gold.size > 0;
    yesGood.fill(0);
    good.fill(0);
    noPoor.fill(0);
    poor.fill(0);
    for (const vote of votes) {
      if (goldOnly && !gold.has(vote.item)) continue;
      const q = posterior[vote.item]!;
      good[vote.rater]! += q;
      poor[vote.rater]! += 1 - q;
      if (vote.value === 1) yesGood[vote.rater]! += q;
      else noPoor[vote.rater]! += 1 - q;
    }
    let goodMass = 0;
    let items = 0;
    for (let i = 0; i < input.items; i++) {
      if (Number.isNaN(posterior[i]!)) continue;
      goodMass += posterior[i]!;
      items++;
    }
    prior = (1 + goodMass) / (2 + items);
    for (let j = 0; j < input.raters; j++) {
      sensitivity[j] = clamp((a + yesGood[j]!) / (a + b + good[j]!));
      specificity[j] = clamp((a + noPoor[j]!) / (a + b + poor[j]!));
      factor[j] = banned.has(j) ? 0 : lowGold(j) || balanced(j) < threshold ? downWeight : 1;
    }
    // E step.
    score.fill(logit(clamp(prior)));
    for (const vote of votes) {
      const j = vote.rater;
      const s = sensitivity[j]!;
      const t = specificity[j]!;
      if (s + t <= 1) continue;
      score[vote.item]! += factor[j]! * (vote.value === 1 ? Math.log(s / (1 - t)) : Math.log((1 - s) / t));
    }
    let moved = 0;
    for (let i = 0; i < input.items; i++) {
      if (gold.has(i) || count[i] === 0) continue;
      const next = sigmoid(score[i]!);
      moved = Math.max(moved, Math.abs(next - posterior[i]!));
      posterior[i] = next;
    }
    if (moved < tolerance && !goldOnly) {
      iterations++;
      break;
    }
  }

  const raters: RaterFit[] = [];
  for (let j = 0; j < input.raters; j++) {
    raters.push({
      reliability: balanced(j),
      sensitivity: sensitivity[j]!,
      specificity: specificity[j]!,
      votes: votesOf[j]!,
      goldVotes: goldVotes[j]!,
      goldAccuracy: goldAccuracy(j),
      weight: factor[j]!,
      downWeighted: factor[j]! < 1,
    });
  }
  return { posterior, raters, prior, iterations };
}
