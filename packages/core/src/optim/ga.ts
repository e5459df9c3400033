/**
 * Generational genetic algorithm over real-valued genomes.
 *
 * References:
 * - J. H. Holland, "Adaptation in Natural and Artificial Systems" (1975), and
 *   D. E. Goldberg, "Genetic Algorithms in Search, Optimization, and Machine
 *   Learning" (1989): the generational GA, tournament selection, elitism.
 * - D. J. Montana and L. Davis, "Training feedforward neural networks using
 *   genetic algorithms", IJCAI 1989: real-valued weight genomes with additive
 *   random mutation, the setting this optimiser is used in.
 * - G. Syswerda, "Uniform crossover in genetic algorithms", ICGA 1989.
 *
 * One generation (maximising fitness):
 * 1. Elitism: the `elitism` best genomes are copied unchanged, in rank order,
 *    to the front of the next generation. They are re-evaluated with the
 *    others, so `ask` always returns `populationSize` candidates and a lucky
 *    noisy score cannot survive forever.
 * 2. Every other child: two parents by tournament selection (`tournamentSize`
 *    indices drawn uniformly WITH replacement; the fittest wins, the earlier
 *    draw on ties); with probability `crossoverRate`, uniform crossover (each
 *    gene from either parent with probability 1/2), else a copy of the first
 *    parent; then gaussian mutation: each gene, with probability
 *    `mutationRate`, gets N(0, mutationSigma^2) added.
 * Uniform crossover rather than blend/arithmetic: it never shrinks the
 * population towards its mean, leaving the step size to mutation alone.
 *
 * Rng draws per child: 2 * tournamentSize + 1, plus `dimension` when crossover
 * happens, plus `dimension` mutation coin flips, plus the polar method's
 * draws for each mutated gene (an even number >= 2, rng-determined). `tell`
 * draws nothing. Children are computed in doubles and rounded to float32.
 */
import { z } from 'zod';
import { gaussian } from '../rng/gaussian.js';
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
  rankDescending,
  receive,
  updateBest,
} from './encoding.js';
import type { PopulationState } from './encoding.js';
import type { Genome, OptimizerAlgorithm, OptimizerInit } from './types.js';

export const GA_ID = 'ga';
const MIN_POPULATION = 2;
const MIN_TOURNAMENT = 2;
const MAX_TOURNAMENT = 64;
const MAX_SIGMA = 10;
const UNIFORM_CROSSOVER_P = 0.5;

export const gaParamsSchema = z.strictObject({
  tournamentSize: z
    .number({ error: 'tournamentSize must be a number' })
    .int({ error: 'tournamentSize must be an integer' })
    .min(MIN_TOURNAMENT, { error: `tournamentSize must be at least ${MIN_TOURNAMENT}` })
    .max(MAX_TOURNAMENT, { error: `tournamentSize must be at most ${MAX_TOURNAMENT}` })
    .default(3)
    .meta({ title: 'Tournament size', description: 'How many genomes, drawn at random, compete to become each parent: more favours the fittest.' }),
  elitism: z
    .number({ error: 'elitism must be a number' })
    .int({ error: 'elitism must be an integer' })
    .min(0, { error: 'elitism must be >= 0' })
    .default(2)
    .meta({ title: 'Elitism', description: 'How many of the best genomes pass unchanged into the next generation.' }),
  crossoverRate: z
    .number({ error: 'crossoverRate must be a number' })
    .min(0, { error: 'crossoverRate must be in [0, 1]' })
    .max(1, { error: 'crossoverRate must be in [0, 1]' })
    .default(0.9)
    .meta({ title: 'Crossover rate', description: 'The chance that a child mixes the genes of two parents instead of copying one.' }),
  mutationRate: z
    .number({ error: 'mutationRate must be a number' })
    .min(0, { error: 'mutationRate must be in [0, 1]' })
    .max(1, { error: 'mutationRate must be in [0, 1]' })
    .default(0.05)
    .meta({ title: 'Mutation rate', description: 'The chance that each gene of a child gets random noise added.' }),
  mutationSigma: z
    .number({ error: 'mutationSigma must be a number' })
    .gt(0, { error: `mutationSigma must be in (0, ${MAX_SIGMA}]` })
    .lte(MAX_SIGMA, { error: `mutationSigma must be in (0, ${MAX_SIGMA}]` })
    .default(0.1)
    .meta({ title: 'Mutation sigma', description: 'The standard deviation of the noise added to a mutated gene.' }),
});

export type GaParams = z.output<typeof gaParamsSchema>;
export type GaState = PopulationState;

function populationProblem(populationSize: number, params: GaParams): string | undefined {
  return params.elitism < populationSize ? undefined : `ga: elitism (${params.elitism}) must be less than populationSize (${populationSize})`;
}

function assertElitism(params: GaParams, populationSize: number): void {
  const problem = populationProblem(populationSize, params);
  if (problem) throw new Error(problem);
}

/** Index of the tournament winner; exactly `size` draws. */
export function tournament(fitness: readonly number[], size: number, rng: Rng): number {
  let winner = randomIndex(rng, fitness.length);
  for (let k = 1; k < size; k++) {
    const challenger = randomIndex(rng, fitness.length);
    if (fitness[challenger]! > fitness[winner]!) winner = challenger;
  }
  return winner;
}

/** Uniform crossover with probability `rate`, else a copy of `a`. */
export function crossover(a: Genome, b: Genome, rate: number, rng: Rng): Genome {
  const child = new Float32Array(a);
  if (rng.next() >= rate) return child;
  for (let j = 0; j < child.length; j++) {
    if (rng.next() >= UNIFORM_CROSSOVER_P) child[j] = b[j]!;
  }
  return child;
}

/** Gaussian mutation in place: each gene with probability `rate` gets sigma * N(0, 1) added. */
export function mutate(genome: Genome, rate: number, sigma: number, rng: Rng): void {
  for (let j = 0; j < genome.length; j++) {
    if (rng.next() < rate) genome[j] = genome[j]! + sigma * gaussian(rng);
  }
}

/** The next generation from a scored one: elites first, then bred children. */
export function breed(parents: readonly Genome[], fitness: readonly number[], params: GaParams, rng: Rng): Genome[] {
  const order = rankDescending(fitness);
  const children: Genome[] = order.slice(0, params.elitism).map((i) => new Float32Array(parents[i]!));
  while (children.length < parents.length) {
    const a = parents[tournament(fitness, params.tournamentSize, rng)]!;
    const b = parents[tournament(fitness, params.tournamentSize, rng)]!;
    const child = crossover(a, b, params.crossoverRate, rng);
    mutate(child, params.mutationRate, params.mutationSigma, rng);
    children.push(child);
  }
  return children;
}

function init(args: OptimizerInit<GaParams>): GaState {
  assertElitism(args.params, args.populationSize);
  return initPopulationState(GA_ID, args, MIN_POPULATION);
}

function ask(state: GaState, params: GaParams, rng: Rng): { state: GaState; candidates: Genome[] } {
  assertStateOf(GA_ID, state);
  assertElitism(params, state.populationSize);
  if (state.pending !== null) return { state, candidates: decodeAll(state.pending, state.dimension) };
  if (state.fitness === null) {
    // Generation 0: hand out the caller's initial population as it is.
    return { state: { ...state, pending: state.population }, candidates: decodeAll(state.population, state.dimension) };
  }
  const parents = decodeAll(state.population, state.dimension);
  const children = breed(parents, state.fitness.map(fitnessFromJson), params, rng);
  return { state: { ...state, pending: children.map(encodeGenome) }, candidates: children };
}

function tell(state: GaState, _params: GaParams, candidates: readonly Genome[], fitness: readonly number[], _rng: Rng): GaState {
  const scored = receive(GA_ID, state, candidates, fitness);
  return {
    ...state,
    generation: state.generation + 1,
    evaluations: state.evaluations + scored.fitness.length,
    population: scored.genomes,
    fitness: scored.fitness.map(fitnessToJson),
    pending: null,
    best: updateBest(state.best, scored.genomes, scored.fitness),
  };
}

export const ga: OptimizerAlgorithm<GaParams, GaState> = {
  id: GA_ID,
  reference:
    'Generational GA with tournament selection, elitism, uniform crossover and gaussian mutation (Holland 1975; Goldberg 1989; Montana & Davis 1989)',
  paramsSchema: gaParamsSchema,
  populationProblem,
  init,
  ask,
  tell,
  best: bestOf,
};
