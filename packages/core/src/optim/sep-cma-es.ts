/**
 * Separable CMA-ES (sep-CMA-ES): CMA-ES with a diagonal covariance matrix.
 *
 * References:
 * - R. Ros and N. Hansen, "A Simple Modification in CMA-ES Achieving Linear
 *   Time and Space Complexity", PPSN X, LNCS 5199, 296-305 (2008): the
 *   diagonal restriction and the (n + 2) / 3 larger covariance learning rate.
 * - N. Hansen, "The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772
 *   (2016): the update equations and the default constants, the same as
 *   evosax's CMA_ES (eqs. 48-58 and p. 28 there).
 *
 * The search distribution is N(m, sigma^2 diag(C)); m, sigma, C and the two
 * evolution paths are doubles in the state. A diagonal C costs O(n) time and
 * memory per candidate instead of O(n^2) and no eigendecomposition, so it
 * scales to networks with thousands of weights, and since C can only stretch
 * along the axes it learns n variances fast instead of n^2 / 2 entries
 * slowly. One generation (maximising fitness), with lambda = populationSize:
 * 1. Sampling: x_k = m + sigma D z_k, D = sqrt(C), z_k ~ N(0, I), rounded
 *    to float32. In tell, y_k = (x_k - m) / sigma is recomputed from the
 *    float32 candidates that were scored, so nothing is stored between ask
 *    and tell and the update uses exactly what was evaluated.
 * 2. Weighted recombination of the best mu = floor(lambda / 2):
 *    w_i proportional to ln((lambda + 1) / 2) - ln i, summing to 1,
 *    mu_eff = 1 / sum w_i^2; y_w = sum_i w_i y_(i); m += sigma y_w (c_m = 1).
 *    Positive weights only (no active CMA, like Ros & Hansen and evosax's
 *    Sep_CMA_ES: negative weights can drive a diagonal variance below zero).
 *    Ties keep index order (rankDescending), so -Infinity is the worst and a
 *    generation where everything fails moves m by a random step, as in pycma.
 * 3. Cumulative step-size adaptation:
 *    p_s = (1 - c_s) p_s + sqrt(c_s (2 - c_s) mu_eff) y_w / D,
 *    sigma *= exp((c_s / d_s) (|p_s| / E|N(0, I)| - 1)), with
 *    c_s = (mu_eff + 2) / (n + mu_eff + 5),
 *    d_s = 1 + 2 max(0, sqrt((mu_eff - 1) / (n + 1)) - 1) + c_s,
 *    E|N(0, I)| ~ sqrt(n) (1 - 1 / (4n) + 1 / (21 n^2)).
 * 4. Rank-one and rank-mu updates of the diagonal:
 *    h_s = 1 when |p_s| / sqrt(1 - (1 - c_s)^(2t)) < (1.4 + 2 / (n + 1)) E|N(0, I)|
 *    (t = this update's number), else 0, which stalls p_c while sigma is
 *    still growing fast;
 *    p_c = (1 - c_c) p_c + h_s sqrt(c_c (2 - c_c) mu_eff) y_w,
 *    C = (1 + c_1 delta(h_s) - c_1 - c_mu) C + c_1 p_c^2 + c_mu sum_i w_i y_(i)^2
 *    (squares elementwise), delta(h_s) = (1 - h_s) c_c (2 - c_c), with
 *    c_c = (4 + mu_eff / n) / (n + 4 + 2 mu_eff / n),
 *    c_1 = 2 / ((n + 1.3)^2 + mu_eff),
 *    c_mu = 2 (mu_eff - 2 + 1 / mu_eff) / ((n + 2)^2 + mu_eff),
 *    then both multiplied by (n + 2) / 3 as Ros & Hansen prescribe for the
 *    diagonal (the paper scales its single c_cov, which covers both; the
 *    cmaes package scales only c_mu, evosax neither), and clipped so that
 *    c_1 <= 1 and c_1 + c_mu <= 1, which keeps C positive.
 * Safety clamps: sigma in [1e-20, 1e6] and C in [1e-20, 1e20]. They only
 * keep the state finite (no 0 / 0 in y, no float32 overflow in x) in a run
 * that has converged below float32 resolution or diverges; a healthy run
 * never meets them.
 *
 * Generation 0 is the caller's initial population, handed out unchanged by
 * the first ask. Its tell puts m on the BEST genome of generation 0 (the
 * first on ties), with sigma = params.sigma, C = I and zero paths: seeded
 * genomes from the crowd come first in the initial population, so the search
 * starts from the best seed (or the best random network), while a weighted
 * recombination of the best half would average unrelated networks into none
 * of them. Generation 0's spread therefore does not set sigma; params.sigma
 * is read only at that tell, and CSA adapts sigma from then on. Every later
 * ask returns exactly lambda sampled candidates.
 *
 * Rng draws per generation: the polar method's draws for lambda * dimension
 * gaussians (rng-determined), candidate by candidate in gene order; none for
 * generation 0. `tell` draws nothing.
 */
import { z } from 'zod';
import { exp, log, pow, sqrt } from '../math/detmath.js';
import { gaussianVector } from '../rng/gaussian.js';
import type { Rng } from '../rng/types.js';
import {
  assertStateOf,
  bestOf,
  decodeAll,
  decodeDoubles,
  encodeDoubles,
  encodeGenome,
  fitnessToJson,
  fittestAsDoubles,
  initPopulationState,
  rankDescending,
  receive,
  updateBest,
} from './encoding.js';
import type { PopulationState } from './encoding.js';
import type { Genome, OptimizerAlgorithm, OptimizerInit } from './types.js';

export const SEP_CMA_ES_ID = 'sep-cma-es';
/** mu = 1 of 2: the smallest population with a selection. */
const MIN_POPULATION = 2;
const MAX_SIGMA = 10;
const SIGMA_MIN = 1e-20;
const SIGMA_MAX = 1e6;
const VARIANCE_MIN = 1e-20;
const VARIANCE_MAX = 1e20;

export const sepCmaEsParamsSchema = z.strictObject({
  sigma: z
    .number({ error: 'sigma must be a number' })
    .gt(0, { error: `sigma must be in (0, ${MAX_SIGMA}]` })
    .lte(MAX_SIGMA, { error: `sigma must be in (0, ${MAX_SIGMA}]` })
    .default(0.1)
    .meta({
      title: 'Sigma (initial step size)',
      description: 'Initial standard deviation of the candidates around the mean; the step-size adaptation takes over after it.',
    }),
});

export type SepCmaEsParams = z.output<typeof sepCmaEsParamsSchema>;

/** The search distribution, vectors as base64 float64 (see encodeDoubles). */
export type SepCmaEsStrategy = {
  mean: string;
  sigma: number;
  /** Evolution path of the step-size adaptation, p_s. */
  pSigma: string;
  /** Evolution path of the rank-one update, p_c. */
  pc: string;
  /** The diagonal of C. */
  variances: string;
  /** Distribution updates done (generation 0's tell is not one). */
  updates: number;
};

/**
 * PopulationState plus the strategy, null until generation 0 is scored.
 * `population` and `fitness` hold the last scored generation.
 */
export type SepCmaEsState = PopulationState & { strategy: SepCmaEsStrategy | null };

export type SepCmaEsConstants = {
  mu: number;
  /** Recombination weights of the best mu, best first, summing to 1. */
  weights: number[];
  muEff: number;
  cSigma: number;
  dSigma: number;
  cc: number;
  c1: number;
  cMu: number;
  /** E|N(0, I)|. */
  chiN: number;
};

/** The strategy constants for dimension `n` and population `lambda` (see the header). */
export function sepCmaEsConstants(n: number, lambda: number): SepCmaEsConstants {
  const mu = Math.floor(lambda / 2);
  const raw = Array.from({ length: mu }, (_, i) => log((lambda + 1) / 2) - log(i + 1));
  const total = raw.reduce((s, w) => s + w, 0);
  const weights = raw.map((w) => w / total);
  const muEff = 1 / weights.reduce((s, w) => s + w * w, 0);
  const cSigma = (muEff + 2) / (n + muEff + 5);
  const dSigma = 1 + 2 * Math.max(0, sqrt((muEff - 1) / (n + 1)) - 1) + cSigma;
  const cc = (4 + muEff / n) / (n + 4 + (2 * muEff) / n);
  const separable = (n + 2) / 3;
  const c1 = Math.min(1, (separable * 2) / ((n + 1.3) * (n + 1.3) + muEff));
  const cMu = Math.min(1 - c1, (separable * 2 * (muEff - 2 + 1 / muEff)) / ((n + 2) * (n + 2) + muEff));
  const chiN = sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));
  return { mu, weights, muEff, cSigma, dSigma, cc, c1, cMu, chiN };
}

const clamp = (x: number, lo: number, hi: number): number => Math.min(hi, Math.max(lo, x));

function decodeStrategy(strategy: SepCmaEsStrategy, n: number) {
  return {
    mean: decodeDoubles(strategy.mean, n, 'sep-cma-es: mean'),
    pSigma: decodeDoubles(strategy.pSigma, n, 'sep-cma-es: pSigma'),
    pc: decodeDoubles(strategy.pc, n, 'sep-cma-es: pc'),
    variances: decodeDoubles(strategy.variances, n, 'sep-cma-es: variances'),
  };
}

/** lambda candidates from N(mean, sigma^2 diag(variances)); exactly lambda * n gaussians. */
export function sampleCandidates(mean: Float64Array, sigma: number, variances: Float64Array, lambda: number, rng: Rng): Genome[] {
  const scale = Float64Array.from(variances, (c) => sigma * sqrt(c));
  return Array.from({ length: lambda }, () => {
    const z = gaussianVector(rng, mean.length);
    const x = new Float32Array(mean.length);
    for (let j = 0; j < x.length; j++) x[j] = mean[j]! + scale[j]! * z[j]!;
    return x;
  });
}

/** One sep-CMA-ES update of the distribution from scored candidates. */
export function updateStrategy(strategy: SepCmaEsStrategy, candidates: readonly Genome[], fitness: readonly number[]): SepCmaEsStrategy {
  const n = candidates[0]!.length;
  const k = sepCmaEsConstants(n, candidates.length);
  const { mean, pSigma, pc, variances } = decodeStrategy(strategy, n);
  const sigma = strategy.sigma;
  const selected = rankDescending(fitness).slice(0, k.mu);
  // y_(i) = (x_(i) - m) / sigma for the selected, and their weighted sums.
  const yw = new Float64Array(n);
  const rankMu = new Float64Array(n);
  selected.forEach((index, i) => {
    const x = candidates[index]!;
    const w = k.weights[i]!;
    for (let j = 0; j < n; j++) {
      const y = (x[j]! - mean[j]!) / sigma;
      yw[j] = yw[j]! + w * y;
      rankMu[j] = rankMu[j]! + w * y * y;
    }
  });

  const psFactor = sqrt(k.cSigma * (2 - k.cSigma) * k.muEff);
  let psSquared = 0;
  for (let j = 0; j < n; j++) {
    mean[j] = mean[j]! + sigma * yw[j]!;
    // The old D: p_s must see C^(-1/2) y_w under the distribution that was sampled.
    pSigma[j] = (1 - k.cSigma) * pSigma[j]! + (psFactor * yw[j]!) / sqrt(variances[j]!);
    psSquared += pSigma[j]! * pSigma[j]!;
  }
  const psNorm = sqrt(psSquared);
  const nextSigma = clamp(sigma * exp((k.cSigma / k.dSigma) * (psNorm / k.chiN - 1)), SIGMA_MIN, SIGMA_MAX);

  const updates = strategy.updates + 1;
  const hSigma = psNorm / sqrt(1 - pow(1 - k.cSigma, 2 * updates)) < (1.4 + 2 / (n + 1)) * k.chiN ? 1 : 0;
  const pcFactor = hSigma * sqrt(k.cc * (2 - k.cc) * k.muEff);
  const decay = 1 + k.c1 * (1 - hSigma) * k.cc * (2 - k.cc) - k.c1 - k.cMu;
  for (let j = 0; j < n; j++) {
    pc[j] = (1 - k.cc) * pc[j]! + pcFactor * yw[j]!;
    const c = decay * variances[j]! + k.c1 * pc[j]! * pc[j]! + k.cMu * rankMu[j]!;
    variances[j] = clamp(c, VARIANCE_MIN, VARIANCE_MAX);
  }
  return {
    mean: encodeDoubles(mean),
    sigma: nextSigma,
    pSigma: encodeDoubles(pSigma),
    pc: encodeDoubles(pc),
    variances: encodeDoubles(variances),
    updates,
  };
}

function init(args: OptimizerInit<SepCmaEsParams>): SepCmaEsState {
  return { ...initPopulationState(SEP_CMA_ES_ID, args, MIN_POPULATION), strategy: null };
}

function ask(state: SepCmaEsState, _params: SepCmaEsParams, rng: Rng): { state: SepCmaEsState; candidates: Genome[] } {
  assertStateOf(SEP_CMA_ES_ID, state);
  if (state.pending !== null) return { state, candidates: decodeAll(state.pending, state.dimension) };
  if (state.strategy === null) {
    // Generation 0: the initial population is scored to choose the starting mean.
    return { state: { ...state, pending: state.population }, candidates: decodeAll(state.population, state.dimension) };
  }
  const { mean, variances } = decodeStrategy(state.strategy, state.dimension);
  const candidates = sampleCandidates(mean, state.strategy.sigma, variances, state.populationSize, rng);
  return { state: { ...state, pending: candidates.map(encodeGenome) }, candidates };
}

function tell(
  state: SepCmaEsState,
  params: SepCmaEsParams,
  candidates: readonly Genome[],
  fitness: readonly number[],
  _rng: Rng,
): SepCmaEsState {
  const scored = receive(SEP_CMA_ES_ID, state, candidates, fitness);
  let strategy: SepCmaEsStrategy;
  if (state.strategy === null) {
    const zeros = encodeDoubles(new Float64Array(state.dimension));
    strategy = {
      mean: encodeDoubles(fittestAsDoubles(scored.genomes, scored.fitness, state.dimension)),
      sigma: params.sigma,
      pSigma: zeros,
      pc: zeros,
      variances: encodeDoubles(new Float64Array(state.dimension).fill(1)),
      updates: 0,
    };
  } else {
    // The pending genomes, not the caller's arrays: receive has checked they are the same bits.
    strategy = updateStrategy(state.strategy, decodeAll(scored.genomes, state.dimension), scored.fitness);
  }
  return {
    ...state,
    generation: state.generation + 1,
    evaluations: state.evaluations + scored.fitness.length,
    population: scored.genomes,
    fitness: scored.fitness.map(fitnessToJson),
    pending: null,
    best: updateBest(state.best, scored.genomes, scored.fitness),
    strategy,
  };
}

export const sepCmaEs: OptimizerAlgorithm<SepCmaEsParams, SepCmaEsState> = {
  id: SEP_CMA_ES_ID,
  reference:
    'Separable CMA-ES: diagonal covariance, weighted recombination, CSA, rank-one and rank-mu updates scaled by (n + 2) / 3 (Ros & Hansen 2008; Hansen 2016)',
  paramsSchema: sepCmaEsParamsSchema,
  init,
  ask,
  tell,
  best: bestOf,
};
