import type { z } from 'zod';
import type { Rng } from '../rng/types.js';

/** A flat vector of network weights; see controller/layout.ts for the order. */
export type Genome = Float32Array;

/** Plain JSON: optimiser states are stored in checkpoints as they are. */
export type JsonValue = null | boolean | number | string | JsonValue[] | { [key: string]: JsonValue };

export interface OptimizerInit<P> {
  params: P;
  /** Genome length. */
  dimension: number;
  populationSize: number;
  /**
   * Generation 0, exactly `populationSize` genomes of length `dimension`, made
   * by the caller (random network weights plus any seeded genomes).
   */
  initialPopulation: readonly Genome[];
  rng: Rng;
}

/**
 * An optimiser in the ask/tell style of evosax and pycma, written as pure
 * functions over an explicit JSON state so that a run can be checkpointed
 * and resumed bit-identically. Fitness is maximised.
 */
export interface OptimizerAlgorithm<P = unknown, S extends JsonValue = JsonValue> {
  readonly id: string;
  /** One line naming the method and the paper it follows. */
  readonly reference: string;
  /** Validates and defaults the user's parameters; errors name the field. */
  readonly paramsSchema: z.ZodType<P>;
  /**
   * Why this population size cannot work with these params (e.g. an odd
   * size for mirrored sampling), or undefined; configs are checked with it,
   * so the error names `population` before any run starts.
   */
  populationProblem?(populationSize: number, params: P): string | undefined;
  init(args: OptimizerInit<P>): S;
  /** The candidates of the next generation, in a fixed order. */
  ask(state: S, params: P, rng: Rng): { state: S; candidates: Genome[] };
  /** `fitness[i]` belongs to `candidates[i]` as returned by the matching `ask`. */
  tell(state: S, params: P, candidates: readonly Genome[], fitness: readonly number[], rng: Rng): S;
  /** The best genome seen so far and its fitness, or null before the first tell. */
  best(state: S): { genome: Genome; fitness: number } | null;
}
