/**
 * JSON encodings and the population-state plumbing shared by the optimisers.
 *
 * Genomes are stored as base64 of their Float32 bytes in little-endian order,
 * the same encoding as controller/genome.ts (reused, so a genome in an
 * optimiser state can be pasted into a config's initialPopulation). That is
 * exact, and ~4x smaller than decimal numbers: a 32 x 2000 population is
 * ~340 kB instead of ~1.3 MB per checkpoint.
 *
 * Fitness: JSON has no infinities, so -Infinity (the worst fitness, e.g. a
 * failed episode) is stored as null. NaN and +Infinity are rejected: NaN
 * cannot be ranked, and +Infinity is never a legitimate score (it would also
 * not survive JSON).
 *
 * Strategy vectors that are not genomes (an ES centre, Adam moments, CMA
 * paths and variances) are kept as doubles and stored as base64 of their
 * Float64 bytes, little-endian: exact like the genomes (a decimal JSON number
 * would also round-trip a double, but not -0, and takes ~2x the space).
 */
import { base64ToBytes, bytesToBase64, decodeGenome as decodeGenomeBytes, encodeGenome } from '../controller/genome.js';
import type { Rng } from '../rng/types.js';
import type { Genome, OptimizerInit } from './types.js';

/** Fitness as stored in state: a finite number, or null for -Infinity. */
export type JsonFitness = number | null;

export { encodeGenome };

/** Decodes a genome; when `dimension` is given, a different length is an error. */
export function decodeGenome(text: string, dimension?: number): Genome {
  const genome = decodeGenomeBytes(text);
  if (dimension !== undefined && genome.length !== dimension) {
    throw new Error(`genome: expected ${dimension} values, got ${genome.length}`);
  }
  return genome;
}

/** Base64 of little-endian float64 bytes, whatever the platform's byte order. */
export function encodeDoubles(values: Float64Array): string {
  const bytes = new Uint8Array(values.length * 8);
  const view = new DataView(bytes.buffer);
  for (let i = 0; i < values.length; i++) view.setFloat64(i * 8, values[i]!, true);
  return bytesToBase64(bytes);
}

/** Decodes encodeDoubles' output; a length other than `length` is an error naming `label`. */
export function decodeDoubles(text: string, length: number, label: string): Float64Array {
  const bytes = base64ToBytes(text);
  if (bytes.length !== length * 8) throw new Error(`${label}: expected ${length} float64 values, got ${bytes.length / 8}`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const values = new Float64Array(length);
  for (let i = 0; i < length; i++) values[i] = view.getFloat64(i * 8, true);
  return values;
}

/** Throws unless `value` is a usable fitness (finite or -Infinity). `index` names the candidate. */
export function assertFitness(value: number, index: number): void {
  if (typeof value !== 'number' || Number.isNaN(value)) {
    throw new Error(`fitness[${index}] is NaN; fitness must be a number (use -Infinity for a failed candidate)`);
  }
  if (value === Infinity) throw new Error(`fitness[${index}] is +Infinity; fitness must be finite or -Infinity`);
}

export function fitnessToJson(value: number): JsonFitness {
  return value === -Infinity ? null : value;
}

export function fitnessFromJson(value: JsonFitness): number {
  return value === null ? -Infinity : value;
}

/** Validates a whole fitness vector against the candidates it scores. */
export function checkFitnessVector(fitness: readonly number[], expected: number): void {
  if (fitness.length !== expected) throw new Error(`expected ${expected} fitness values, got ${fitness.length}`);
  fitness.forEach(assertFitness);
}

/** Bitwise equality of two genomes (distinguishes -0 from 0, like the stored bytes). */
export function sameGenome(a: Genome, b: Genome): boolean {
  if (a.length !== b.length) return false;
  const ua = new Uint32Array(a.buffer, a.byteOffset, a.length);
  const ub = new Uint32Array(b.buffer, b.byteOffset, b.length);
  for (let i = 0; i < ua.length; i++) if (ua[i] !== ub[i]) return false;
  return true;
}

/** A Float32Array copy of a genome, with dimension checked. */
export function copyGenome(genome: Genome, dimension: number, label: string): Genome {
  if (!(genome instanceof Float32Array)) throw new Error(`${label} must be a Float32Array`);
  if (genome.length !== dimension) throw new Error(`${label} has length ${genome.length}, expected dimension ${dimension}`);
  return new Float32Array(genome);
}

/** A uniform index in [0, n) from one draw (the clamp guards against an Rng returning 1 by rounding). */
export function randomIndex(rng: Rng, n: number): number {
  return Math.min(n - 1, Math.floor(rng.next() * n));
}

/**
 * A uniform index in [0, n) outside `excluded` from ONE draw: draw among the
 * n - excluded.length allowed values, then step over the excluded ones in
 * ascending order. Keeps the draw count fixed (no rejection loop).
 */
export function randomIndexExcluding(rng: Rng, n: number, excluded: readonly number[]): number {
  let r = randomIndex(rng, n - excluded.length);
  for (const e of [...excluded].sort((a, b) => a - b)) if (r >= e) r += 1;
  return r;
}

/** Indices of `fitness` from best to worst; ties keep index order. */
export function rankDescending(fitness: readonly number[]): number[] {
  return fitness.map((_, i) => i).sort((i, j) => fitness[j]! - fitness[i]! || i - j);
}

/**
 * The fittest of `genomes` (the first on ties) as doubles: where the
 * distribution-based optimisers (openai-es, sep-cma-es) put their mean after
 * scoring generation 0.
 */
export function fittestAsDoubles(genomes: readonly string[], fitness: readonly number[], dimension: number): Float64Array {
  return Float64Array.from(decodeGenome(genomes[rankDescending(fitness)[0]!]!, dimension));
}

/**
 * The JSON state common to the population-based optimisers. Genomes are
 * base64 (see encodeGenome). A type alias, not an interface, so it is
 * assignable to JsonValue.
 */
export type PopulationState = {
  /** Which optimiser wrote the state; checked on every call. */
  algorithm: string;
  format: 1;
  dimension: number;
  populationSize: number;
  /** Completed tells; 0 until the initial population has been scored. */
  generation: number;
  /** Fitness values received so far. */
  evaluations: number;
  /** The current generation (the initial one until its first tell). */
  population: string[];
  /** Fitness of `population`, or null while it has not been scored yet. */
  fitness: JsonFitness[] | null;
  /** Candidates handed out by ask and awaiting tell; ask returns them again if repeated. */
  pending: string[] | null;
  best: { genome: string; fitness: JsonFitness } | null;
};

export const STATE_FORMAT = 1;

/** Validates the init arguments shared by all population optimisers and builds the generation-0 state. */
export function initPopulationState(
  algorithm: string,
  args: OptimizerInit<unknown>,
  minPopulation: number,
): PopulationState {
  const { dimension, populationSize, initialPopulation } = args;
  if (!Number.isInteger(dimension) || dimension < 1) {
    throw new Error(`${algorithm}: dimension must be a positive integer, got ${dimension}`);
  }
  if (!Number.isInteger(populationSize) || populationSize < minPopulation) {
    throw new Error(`${algorithm}: populationSize must be an integer >= ${minPopulation}, got ${populationSize}`);
  }
  if (initialPopulation.length !== populationSize) {
    throw new Error(`${algorithm}: initialPopulation has ${initialPopulation.length} genomes, populationSize is ${populationSize}`);
  }
  const population = initialPopulation.map((g, i) => encodeGenome(copyGenome(g, dimension, `initialPopulation[${i}]`)));
  return {
    algorithm,
    format: STATE_FORMAT,
    dimension,
    populationSize,
    generation: 0,
    evaluations: 0,
    population,
    fitness: null,
    pending: null,
    best: null,
  };
}

export function assertStateOf(algorithm: string, state: PopulationState): void {
  if (state.algorithm !== algorithm || state.format !== STATE_FORMAT) {
    throw new Error(`${algorithm}: state was written by ${JSON.stringify(state.algorithm)} format ${String(state.format)}`);
  }
}

export function decodeAll(texts: readonly string[], dimension: number): Genome[] {
  return texts.map((t) => decodeGenome(t, dimension));
}

/**
 * The common part of tell: checks that `candidates` are the pending ones and
 * that `fitness` is valid, and returns the pending genomes with their fitness.
 */
export function receive(
  algorithm: string,
  state: PopulationState,
  candidates: readonly Genome[],
  fitness: readonly number[],
): { genomes: string[]; fitness: number[] } {
  assertStateOf(algorithm, state);
  const pending = state.pending;
  if (pending === null) throw new Error(`${algorithm}: tell called without a pending ask`);
  if (candidates.length !== pending.length) {
    throw new Error(`${algorithm}: tell got ${candidates.length} candidates, ask handed out ${pending.length}`);
  }
  checkFitnessVector(fitness, pending.length);
  pending.forEach((text, i) => {
    if (!sameGenome(decodeGenome(text, state.dimension), candidates[i]!)) {
      throw new Error(`${algorithm}: candidates[${i}] differs from the one handed out by ask`);
    }
  });
  return { genomes: pending, fitness: [...fitness] };
}

/** `best` after seeing `genomes` with `fitness`: the first strictly better one wins. */
export function updateBest(
  best: PopulationState['best'],
  genomes: readonly string[],
  fitness: readonly number[],
): PopulationState['best'] {
  let current = best;
  let currentFitness = current === null ? -Infinity : fitnessFromJson(current.fitness);
  fitness.forEach((f, i) => {
    if (current === null || f > currentFitness) {
      current = { genome: genomes[i]!, fitness: fitnessToJson(f) };
      currentFitness = f;
    }
  });
  return current;
}

export function bestOf(state: PopulationState): { genome: Genome; fitness: number } | null {
  if (state.best === null) return null;
  return { genome: decodeGenome(state.best.genome, state.dimension), fitness: fitnessFromJson(state.best.fitness) };
}
