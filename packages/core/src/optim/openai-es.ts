/**
 * OpenAI evolution strategy (OpenAI-ES).
 *
 * References:
 * - T. Salimans, J. Ho, X. Chen, S. Sidor and I. Sutskever, "Evolution
 *   Strategies as a Scalable Alternative to Reinforcement Learning",
 *   arXiv:1703.03864 (2017): the algorithm, mirrored sampling, centred-rank
 *   fitness shaping and the L2 coefficient (their evolution-strategies-starter
 *   code, also ported by estool and evosax's Open_ES).
 * - D. P. Kingma and J. Ba, "Adam: A Method for Stochastic Optimization",
 *   ICLR 2015: the step on the centre.
 *
 * The search distribution is N(c, sigma^2 I) around a centre c, kept in
 * doubles. One generation (maximising fitness), with lambda = populationSize:
 * 1. Mirrored (antithetic) sampling: lambda / 2 directions eps_k ~ N(0, I);
 *    candidate k is c + sigma eps_k and candidate k + lambda / 2 is
 *    c - sigma eps_k (first half plus, second half minus, as estool and
 *    evosax lay them out). Mirroring cancels the even terms of the fitness
 *    around c in the gradient estimate; it is why lambda must be even.
 * 2. Centred ranks: the worst candidate gets -0.5, the best +0.5, linearly in
 *    rank, so the update ignores the fitness scale and outliers, and
 *    -Infinity (a failed episode) is simply the worst. Equal fitness values
 *    share their average rank (like scipy's rankdata in evosax, unlike
 *    estool's argsort): otherwise ties, e.g. a generation where every
 *    candidate fails, would be ranked by index, and since every plus
 *    candidate precedes its mirror, that would push the centre along the sum
 *    of the directions for no reason. All equal gives a zero estimate.
 * 3. Gradient estimate g = sum_i shaped_i eps_i / (lambda sigma), with
 *    eps_i = (x_i - c) / sigma recomputed from the float32 candidates that
 *    were actually scored (so no noise is stored between ask and tell; the
 *    float32 rounding of x_i is ~1e-7 relative, far below sigma).
 * 4. L2 weight decay on the GRADIENT, coupled as in the paper's code
 *    (`optimizer.update(-g + l2coeff * theta)`, l2coeff = 0.005 there, our
 *    default): g -= weightDecay * c before Adam, so the pull towards zero
 *    weights goes through Adam's normalisation with the rest. (estool instead
 *    subtracts weightDecay * mean(x^2) from each candidate's shaped fitness;
 *    the decoupled AdamW form would be c *= 1 - decay.) Keeping the paper's
 *    form keeps its coefficient meaningful here.
 * 5. Adam ascent step on the centre, with bias correction:
 *    m = beta1 m + (1 - beta1) g, v = beta2 v + (1 - beta2) g^2,
 *    c += learningRate * (m / (1 - beta1^t)) / (sqrt(v / (1 - beta2^t)) + 1e-8).
 *    Adam rather than plain SGD (both in the paper's code): its per-weight
 *    normalisation makes learningRate roughly the distance a weight moves per
 *    generation, whatever the fitness and network size.
 * sigma is fixed (the paper's choice; estool's decay schedule is left out).
 *
 * Defaults: sigma 0.1 (estool's), beta1 0.9 and beta2 0.999 (Adam's),
 * weightDecay 0.005 (the paper's l2coeff). learningRate 0.04: a weight moves
 * at most ~learningRate per generation, so the rate bounds how far a run of
 * the default 100 generations can travel; 0.03 left the shared 20-d sphere
 * test (distance ~10 to cover) at a ratio of 0.105 for its seed, 0.04 passes
 * it for seeds 1-10 with margin. Much larger rates random-walk the centre
 * when lambda is small against the genome length (measured on a 2000-d
 * sphere with lambda = 64: 0.05 first drifts away, 0.03 and 0.01 do not).
 *
 * Generation 0 is the caller's initial population, handed out unchanged by
 * the first ask. Its tell puts the centre on the BEST genome of generation 0
 * (the first on ties), with Adam's moments at zero: seeded genomes from the
 * crowd come first in the initial population, so the search starts from the
 * best seed (or the best random network when there are no seeds) instead of
 * an average of unrelated networks, which is no network at all. Every later
 * ask returns exactly lambda sampled candidates; the centre itself is never
 * evaluated (`best` is the best candidate seen).
 *
 * Rng draws per generation: the polar method's draws for lambda / 2 *
 * dimension gaussians (rng-determined), direction by direction in gene
 * order; none for generation 0. `tell` draws nothing. Candidates are
 * computed in doubles and rounded to float32; the centre and the moments
 * stay doubles in the state (see encodeDoubles).
 */
import { z } from 'zod';
import { pow, sqrt } from '../math/detmath.js';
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

export const OPENAI_ES_ID = 'openai-es';
/** One mirrored pair. */
const MIN_POPULATION = 2;
const MAX_SIGMA = 10;
const MAX_LEARNING_RATE = 1;
/** beta = 1 would make Adam's bias correction divide by zero. */
const MAX_BETA = 0.9999;
const MAX_WEIGHT_DECAY = 1;
/** Adam's epsilon (Kingma & Ba's default), guarding weights whose gradient is always 0. */
const ADAM_EPSILON = 1e-8;

export const openAiEsParamsSchema = z.strictObject({
  sigma: z
    .number({ error: 'sigma must be a number' })
    .gt(0, { error: `sigma must be in (0, ${MAX_SIGMA}]` })
    .lte(MAX_SIGMA, { error: `sigma must be in (0, ${MAX_SIGMA}]` })
    .default(0.1)
    .meta({
      title: 'Sigma (noise scale)',
      description: 'Standard deviation of the gaussian perturbations of the centre that make the candidates.',
    }),
  learningRate: z
    .number({ error: 'learningRate must be a number' })
    .gt(0, { error: `learningRate must be in (0, ${MAX_LEARNING_RATE}]` })
    .lte(MAX_LEARNING_RATE, { error: `learningRate must be in (0, ${MAX_LEARNING_RATE}]` })
    .default(0.04)
    .meta({
      title: 'Learning rate',
      description: "Adam's step size for the centre: roughly how far each weight moves per generation.",
    }),
  beta1: z
    .number({ error: 'beta1 must be a number' })
    .min(0, { error: `beta1 must be in [0, ${MAX_BETA}]` })
    .max(MAX_BETA, { error: `beta1 must be in [0, ${MAX_BETA}]` })
    .default(0.9)
    .meta({
      title: 'Adam beta1 (momentum)',
      description: 'Decay rate of the running mean of the gradient estimates.',
    }),
  beta2: z
    .number({ error: 'beta2 must be a number' })
    .min(0, { error: `beta2 must be in [0, ${MAX_BETA}]` })
    .max(MAX_BETA, { error: `beta2 must be in [0, ${MAX_BETA}]` })
    .default(0.999)
    .meta({
      title: 'Adam beta2',
      description: "Decay rate of the running mean of the squared gradient estimates, which scales each weight's step.",
    }),
  weightDecay: z
    .number({ error: 'weightDecay must be a number' })
    .min(0, { error: `weightDecay must be in [0, ${MAX_WEIGHT_DECAY}]` })
    .max(MAX_WEIGHT_DECAY, { error: `weightDecay must be in [0, ${MAX_WEIGHT_DECAY}]` })
    .default(0.005)
    .meta({
      title: 'Weight decay (L2)',
      description: 'Pulls the centre towards zero weights: this fraction of the centre is subtracted from each gradient estimate.',
    }),
});

export type OpenAiEsParams = z.output<typeof openAiEsParamsSchema>;

/** The search distribution and Adam's moments, as base64 float64 (see encodeDoubles). */
export type OpenAiEsStrategy = {
  centre: string;
  /** Adam's first moment. */
  m: string;
  /** Adam's second moment. */
  v: string;
  /** Adam steps taken (t in the bias correction). */
  steps: number;
};

/**
 * PopulationState plus the strategy, null until generation 0 is scored.
 * `population` and `fitness` hold the last scored generation.
 */
export type OpenAiEsState = PopulationState & { strategy: OpenAiEsStrategy | null };

/**
 * Centred ranks in [-0.5, 0.5]: the best gets 0.5, the worst -0.5, equal
 * fitness values their average. Needs at least two values.
 */
export function centredRanks(fitness: readonly number[]): number[] {
  const n = fitness.length;
  const order = rankDescending(fitness);
  const shaped = new Array<number>(n);
  for (let start = 0; start < n; ) {
    let end = start + 1;
    while (end < n && fitness[order[end]!] === fitness[order[start]!]) end++;
    // Positions start..end-1 tie; position p has ascending rank n - 1 - p.
    const rank = n - 1 - (start + end - 1) / 2;
    for (let p = start; p < end; p++) shaped[order[p]!] = rank / (n - 1) - 0.5;
    start = end;
  }
  return shaped;
}

/** The mirrored candidates around `centre`; exactly lambda / 2 * dimension gaussians. */
export function mirroredSample(centre: Float64Array, sigma: number, populationSize: number, rng: Rng): Genome[] {
  const half = populationSize / 2;
  const plus: Genome[] = [];
  const minus: Genome[] = [];
  for (let k = 0; k < half; k++) {
    const eps = gaussianVector(rng, centre.length);
    const a = new Float32Array(centre.length);
    const b = new Float32Array(centre.length);
    for (let j = 0; j < centre.length; j++) {
      a[j] = centre[j]! + sigma * eps[j]!;
      b[j] = centre[j]! - sigma * eps[j]!;
    }
    plus.push(a);
    minus.push(b);
  }
  return [...plus, ...minus];
}

/** The weight-decayed gradient estimate of the expected fitness at `centre` from scored candidates. */
export function gradientEstimate(
  centre: Float64Array,
  candidates: readonly Genome[],
  fitness: readonly number[],
  params: OpenAiEsParams,
): Float64Array {
  const shaped = centredRanks(fitness);
  const g = new Float64Array(centre.length);
  candidates.forEach((x, i) => {
    const s = shaped[i]!;
    if (s === 0) return;
    for (let j = 0; j < g.length; j++) g[j] = g[j]! + s * (x[j]! - centre[j]!);
  });
  // One division for eps_i = (x_i - c) / sigma and one for the estimate's 1 / (lambda sigma).
  const scale = 1 / (candidates.length * params.sigma * params.sigma);
  for (let j = 0; j < g.length; j++) g[j] = g[j]! * scale - params.weightDecay * centre[j]!;
  return g;
}

/** One Adam ascent step along `g`, in place on the centre and the moments; `steps` counts the earlier ones. */
export function adamStep(
  centre: Float64Array,
  m: Float64Array,
  v: Float64Array,
  steps: number,
  g: Float64Array,
  params: OpenAiEsParams,
): void {
  const correction1 = 1 - pow(params.beta1, steps + 1);
  const correction2 = 1 - pow(params.beta2, steps + 1);
  for (let j = 0; j < g.length; j++) {
    m[j] = params.beta1 * m[j]! + (1 - params.beta1) * g[j]!;
    v[j] = params.beta2 * v[j]! + (1 - params.beta2) * g[j]! * g[j]!;
    centre[j] = centre[j]! + (params.learningRate * (m[j]! / correction1)) / (sqrt(v[j]! / correction2) + ADAM_EPSILON);
  }
}

function populationProblem(populationSize: number): string | undefined {
  return populationSize % 2 === 0 ? undefined : `${OPENAI_ES_ID}: populationSize must be even (candidates come in mirrored pairs), got ${populationSize}`;
}

function assertEven(populationSize: number): void {
  const problem = populationProblem(populationSize);
  if (problem) throw new Error(problem);
}

function init(args: OptimizerInit<OpenAiEsParams>): OpenAiEsState {
  const state = initPopulationState(OPENAI_ES_ID, args, MIN_POPULATION);
  assertEven(args.populationSize);
  return { ...state, strategy: null };
}

function ask(state: OpenAiEsState, params: OpenAiEsParams, rng: Rng): { state: OpenAiEsState; candidates: Genome[] } {
  assertStateOf(OPENAI_ES_ID, state);
  if (state.pending !== null) return { state, candidates: decodeAll(state.pending, state.dimension) };
  if (state.strategy === null) {
    // Generation 0: the initial population is scored to choose the starting centre.
    return { state: { ...state, pending: state.population }, candidates: decodeAll(state.population, state.dimension) };
  }
  const centre = decodeDoubles(state.strategy.centre, state.dimension, 'openai-es: centre');
  const candidates = mirroredSample(centre, params.sigma, state.populationSize, rng);
  return { state: { ...state, pending: candidates.map(encodeGenome) }, candidates };
}

function tell(
  state: OpenAiEsState,
  params: OpenAiEsParams,
  candidates: readonly Genome[],
  fitness: readonly number[],
  _rng: Rng,
): OpenAiEsState {
  const scored = receive(OPENAI_ES_ID, state, candidates, fitness);
  let strategy: OpenAiEsStrategy;
  if (state.strategy === null) {
    const zeros = encodeDoubles(new Float64Array(state.dimension));
    strategy = { centre: encodeDoubles(fittestAsDoubles(scored.genomes, scored.fitness, state.dimension)), m: zeros, v: zeros, steps: 0 };
  } else {
    const n = state.dimension;
    const centre = decodeDoubles(state.strategy.centre, n, 'openai-es: centre');
    const m = decodeDoubles(state.strategy.m, n, 'openai-es: m');
    const v = decodeDoubles(state.strategy.v, n, 'openai-es: v');
    // The pending genomes, not the caller's arrays: receive has checked they are the same bits.
    const g = gradientEstimate(centre, decodeAll(scored.genomes, n), scored.fitness, params);
    adamStep(centre, m, v, state.strategy.steps, g, params);
    strategy = { centre: encodeDoubles(centre), m: encodeDoubles(m), v: encodeDoubles(v), steps: state.strategy.steps + 1 };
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

export const openAiEs: OptimizerAlgorithm<OpenAiEsParams, OpenAiEsState> = {
  id: OPENAI_ES_ID,
  reference:
    'OpenAI-ES: mirrored gaussian sampling, centred-rank shaping, Adam on the centre, L2 weight decay (Salimans et al. 2017; Kingma & Ba 2015)',
  paramsSchema: openAiEsParamsSchema,
  populationProblem,
  init,
  ask,
  tell,
  best: bestOf,
};
