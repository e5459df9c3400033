/**
 * Differential evolution, DE/rand/1/bin.
 *
 * Reference: R. Storn and K. Price, "Differential Evolution - A Simple and
 * Efficient Heuristic for Global Optimization over Continuous Spaces",
 * Journal of Global Optimization 11, 341-359 (1997).
 *
 * For every target x_i (maximising fitness):
 * - mutant v = x_r1 + F (x_r2 - x_r3), with r1, r2, r3 distinct and != i;
 * - binomial crossover: trial gene j is v_j when a uniform draw < CR or
 *   j = j_rand (so at least one gene comes from the mutant), else x_i,j;
 * - greedy one-to-one replacement: the trial replaces its target when
 *   f(trial) >= f(target). `>=` lets the population drift across plateaus,
 *   as in the paper; -Infinity counts as the worst fitness.
 * The first ask returns the initial population to be scored; every later ask
 * returns the `populationSize` trial vectors, trial i for target i.
 * No bound handling: the search space is unbounded, like network weights.
 *
 * Rng draws per generation: exactly populationSize * (4 + dimension):
 * per target one draw each for r1, r2, r3 (drawn among the allowed indices,
 * no rejection loop), one for j_rand, and one per gene for the crossover
 * test (drawn for j_rand too, to keep the count fixed). `tell` draws nothing.
 * Trials are computed in doubles and rounded to float32.
 */
import { z } from 'zod';
import type { Rng } from '../rng/types.js';
import {
  assertStateOf,
  bestOf,
  decodeAll,
  encodeGenome,
  fitnessFromJson,
  fitnessToJson,
  initPopulationState,
  randomIndex,
  randomIndexExcluding,
  receive,
  updateBest,
} from './encoding.js';
import type { PopulationState } from './encoding.js';
import type { Genome, OptimizerAlgorithm, OptimizerInit } from './types.js';

export const DE_ID = 'de';
/** Target plus three distinct donors. */
const MIN_POPULATION = 4;
const MAX_F = 2;

export const deParamsSchema = z.strictObject({
  F: z
    .number({ error: 'F must be a number' })
    .gt(0, { error: `F must be in (0, ${MAX_F}]` })
    .lte(MAX_F, { error: `F must be in (0, ${MAX_F}]` })
    .default(0.5)
    .meta({ title: 'F', description: 'Differential weight: the scale of the difference vector added to the base genome.' }),
  CR: z
    .number({ error: 'CR must be a number' })
    .min(0, { error: 'CR must be in [0, 1]' })
    .max(1, { error: 'CR must be in [0, 1]' })
    .default(0.9)
    .meta({ title: 'CR', description: 'Crossover probability: the chance that each gene of a trial comes from the mutant.' }),
});

export type DeParams = z.output<typeof deParamsSchema>;
export type DeState = PopulationState;

/** The three donor indices for target `i`: distinct, none equal to `i`; exactly 3 draws. */
export function pickDonors(i: number, n: number, rng: Rng): [number, number, number] {
  const r1 = randomIndexExcluding(rng, n, [i]);
  const r2 = randomIndexExcluding(rng, n, [i, r1]);
  const r3 = randomIndexExcluding(rng, n, [i, r1, r2]);
  return [r1, r2, r3];
}

/** The DE/rand/1/bin trial vector for target `i`; exactly 4 + dimension draws. */
export function trialVector(population: readonly Genome[], i: number, params: DeParams, rng: Rng): Genome {
  const target = population[i]!;
  const [r1, r2, r3] = pickDonors(i, population.length, rng);
  const a = population[r1]!;
  const b = population[r2]!;
  const c = population[r3]!;
  const jRand = randomIndex(rng, target.length);
  const trial = new Float32Array(target);
  for (let j = 0; j < trial.length; j++) {
    const fromMutant = rng.next() < params.CR || j === jRand;
    if (fromMutant) trial[j] = a[j]! + params.F * (b[j]! - c[j]!);
  }
  return trial;
}

function init(args: OptimizerInit<DeParams>): DeState {
  return initPopulationState(DE_ID, args, MIN_POPULATION);
}

function ask(state: DeState, params: DeParams, rng: Rng): { state: DeState; candidates: Genome[] } {
  assertStateOf(DE_ID, state);
  if (state.pending !== null) return { state, candidates: decodeAll(state.pending, state.dimension) };
  if (state.fitness === null) {
    // Generation 0: the initial population has to be scored before any trial can be judged.
    return { state: { ...state, pending: state.population }, candidates: decodeAll(state.population, state.dimension) };
  }
  const population = decodeAll(state.population, state.dimension);
  const trials = population.map((_, i) => trialVector(population, i, params, rng));
  return { state: { ...state, pending: trials.map(encodeGenome) }, candidates: trials };
}

/** Greedy one-to-one selection: trial i replaces target i when it is at least as fit. */
function select(
  targets: readonly string[],
  targetFitness: readonly number[],
  trials: readonly string[],
  trialFitness: readonly number[],
): { population: string[]; fitness: number[] } {
  const keepTrial = trialFitness.map((f, i) => f >= targetFitness[i]!);
  return {
    population: targets.map((t, i) => (keepTrial[i] ? trials[i]! : t)),
    fitness: targetFitness.map((f, i) => (keepTrial[i] ? trialFitness[i]! : f)),
  };
}

function tell(state: DeState, _params: DeParams, candidates: readonly Genome[], fitness: readonly number[], _rng: Rng): DeState {
  const scored = receive(DE_ID, state, candidates, fitness);
  const next =
    state.fitness === null
      ? { population: scored.genomes, fitness: scored.fitness }
      : select(state.population, state.fitness.map(fitnessFromJson), scored.genomes, scored.fitness);
  return {
    ...state,
    generation: state.generation + 1,
    evaluations: state.evaluations + scored.fitness.length,
    population: next.population,
    fitness: next.fitness.map(fitnessToJson),
    pending: null,
    best: updateBest(state.best, scored.genomes, scored.fitness),
  };
}

export const de: OptimizerAlgorithm<DeParams, DeState> = {
  id: DE_ID,
  reference: 'Differential evolution DE/rand/1/bin with greedy one-to-one replacement (Storn & Price 1997)',
  paramsSchema: deParamsSchema,
  init,
  ask,
  tell,
  best: bestOf,
};
