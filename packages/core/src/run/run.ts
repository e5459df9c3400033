import type { ScenarioResult } from '../episode/episode.js';
import { z } from 'zod';
import { parseExperimentConfig, resolveExperiment, type ExperimentConfig, type ResolvedExperiment } from '../config/experiment.js';
import { decodeGenome, encodeGenome, randomGenome, type Genome } from '../controller/genome.js';
import type { FitnessTerms } from '../fitness/terms.js';
import { bodyPlan } from '../gait/body-plan.js';
import { genomeMirror, mirrorMaps, symmetrize, type GenomeMirror } from '../gait/mirror.js';
import { sqrt } from '../math/detmath.js';
import { getOptimizer, type AnyOptimizer } from '../optim/registry.js';
import type { JsonValue } from '../optim/types.js';
import { createRng, restoreRng } from '../rng/factory.js';
import { rngStateSchema } from '../rng/schema.js';
import type { Rng } from '../rng/types.js';
import { formatZodIssues } from '../validation/format-issues.js';
import { bestSolutionSchema, generationStatsSchema } from './records.js';

/** One generation's figures. */
export interface GenerationStats {
  generation: number;
  best: number;
  mean: number;
  std: number;
  /** RMS distance of the generation's genomes from their centroid: how spread the search still is. */
  diversity: number;
  /** Episodes evaluated so far in the run. */
  evaluations: number;
}

export interface BestSolution {
  genome: string;
  fitness: number;
  terms: FitnessTerms;
  generation: number;
  /** Per scenario, in config order, when the config lists scenarios. */
  scenarios?: ScenarioResult[];
}

/** What an evaluator returns per candidate. */
export interface Evaluation {
  fitness: number;
  terms: FitnessTerms;
  /** Per scenario, when the config lists scenarios (episode.ts). */
  scenarios?: ScenarioResult[] | undefined;
}

export const CHECKPOINT_VERSION = 1;

/** How many of the best distinct genomes a run keeps (publishing takes its top N from them). */
export const HALL_OF_FAME_SIZE = 16;

/** Everything a run needs to continue bit-identically (JSON). */
export interface RunCheckpoint {
  version: typeof CHECKPOINT_VERSION;
  config: ExperimentConfig;
  /** Generations completed. */
  generation: number;
  optimizerState: JsonValue;
  rngState: z.infer<typeof rngStateSchema>;
  history: GenerationStats[];
  /** The best distinct genomes evaluated so far, best first (at most HALL_OF_FAME_SIZE). */
  hallOfFame: BestSolution[];
}

const jsonValue: z.ZodType<JsonValue> = z.lazy(() =>
  z.union([z.null(), z.boolean(), z.number(), z.string(), z.array(jsonValue), z.record(z.string(), jsonValue)]),
);

export const runCheckpointSchema = z
  .object({
    version: z.literal(CHECKPOINT_VERSION),
    config: z.unknown(),
    generation: z.int().min(0),
    optimizerState: jsonValue,
    rngState: rngStateSchema,
    history: z.array(generationStatsSchema),
    hallOfFame: z.array(bestSolutionSchema).max(HALL_OF_FAME_SIZE),
  })
  .strict();

/**
 * The generation loop ask -> evaluate -> tell, with the evaluation left to
 * the caller (core's EpisodeRunner, a worker pool, ...). Checkpoints are
 * taken between generations.
 */
export class ExperimentRun {
  readonly experiment: ResolvedExperiment;
  private readonly optimizer: AnyOptimizer;
  private readonly params: unknown;
  private readonly rng: Rng;
  /** The optimiser's state, or with several starts (config.optimizer.starts) a MultiStartState. */
  private state: JsonValue;
  /** The genomes of the current generation, as evaluated. */
  private pending: Genome[] | undefined;
  /** The optimiser's own candidates of the current generation: with a symmetric network, the genomes before they were made symmetric. */
  private pendingCandidates: Genome[] | undefined;
  /** With a symmetric network: the network's mirror image, whose symmetric part of each candidate is what is evaluated (gait/mirror.ts). */
  private readonly mirror: GenomeMirror | undefined;
  private generationCount: number;
  private readonly historyList: GenerationStats[];
  private readonly fame: BestSolution[];

  private constructor(args: {
    config: ExperimentConfig;
    rng: Rng;
    state?: JsonValue;
    generation: number;
    history: GenerationStats[];
    hallOfFame: BestSolution[];
  }) {
    this.experiment = resolveExperiment(args.config);
    this.optimizer = getOptimizer(args.config.optimizer.id);
    this.params = this.optimizer.paramsSchema.parse(args.config.optimizer.params);
    this.rng = args.rng;
    this.generationCount = args.generation;
    this.historyList = args.history;
    this.fame = args.hallOfFame;
    this.mirror = mirrorOfSymmetricNetwork(this.experiment);
    this.state = args.state ?? this.initialState();
  }

  /** A new run; `configInput` is validated (ConfigError names the bad field). */
  static create(configInput: unknown): ExperimentRun {
    const config = parseExperimentConfig(configInput);
    return new ExperimentRun({ config, rng: createRng(config.noise, config.seed), generation: 0, history: [], hallOfFame: [] });
  }

  static restore(checkpointInput: unknown): ExperimentRun {
    const parsed = runCheckpointSchema.safeParse(checkpointInput);
    if (!parsed.success) {
      throw new Error(`invalid checkpoint: ${formatZodIssues(parsed.error)}`);
    }
    const checkpoint = parsed.data;
    return new ExperimentRun({
      config: parseExperimentConfig(checkpoint.config),
      rng: restoreRng(checkpoint.rngState),
      state: checkpoint.optimizerState,
      generation: checkpoint.generation,
      history: checkpoint.history,
      hallOfFame: checkpoint.hallOfFame,
    });
  }

  get config(): ExperimentConfig {
    return this.experiment.config;
  }
  get generation(): number {
    return this.generationCount;
  }
  get done(): boolean {
    return this.generationCount >= this.experiment.config.generations;
  }
  get history(): readonly GenerationStats[] {
    return this.historyList;
  }
  /** The best genome evaluated so far. */
  get best(): BestSolution | null {
    return this.fame[0] ?? null;
  }
  /** The best distinct genomes evaluated so far, best first. */
  get hallOfFame(): readonly BestSolution[] {
    return this.fame;
  }

  /**
   * Generation 0: the config's initialPopulation first, then random genomes
   * from the run's Rng; with several starts, one such population per start,
   * drawn one after the other.
   */
  private initialState(): JsonValue {
    const starts = this.experiment.config.optimizer.starts;
    if (!starts || starts.count === 1) return this.initialOptimizerState();
    const state: MultiStartState = { starts: [], bests: [], chosen: null };
    for (let i = 0; i < starts.count; i++) {
      state.starts.push(this.initialOptimizerState());
      state.bests.push(null);
    }
    return state;
  }

  private initialOptimizerState(): JsonValue {
    const { config, layout } = this.experiment;
    const population: Genome[] = config.initialPopulation.map(decodeGenome);
    while (population.length < config.population) population.push(randomGenome(layout, this.rng));
    return this.optimizer.init({
      params: this.params,
      dimension: layout.genomeLength,
      populationSize: config.population,
      initialPopulation: population,
      rng: this.rng,
    });
  }

  /**
   * With several starts: which start this generation belongs to. Each start
   * has `trial` generations in turn; then the start with the best fitness
   * (the first on ties) has every generation left.
   */
  private activeStart(state: MultiStartState): number {
    const { count, trial } = this.experiment.config.optimizer.starts!;
    const generation = this.generationCount;
    if (generation < count * trial) return Math.floor(generation / trial);
    if (state.chosen === null) {
      let chosen = 0;
      for (let i = 1; i < count; i++) if (fitnessOf(state.bests[i]!) > fitnessOf(state.bests[chosen]!)) chosen = i;
      state.chosen = chosen;
    }
    return state.chosen;
  }

  /** The state the optimiser works on this generation, and how to put its next one back. */
  private optimizerSlot(): { state: JsonValue; put: (next: JsonValue, best?: number) => void } {
    const starts = this.experiment.config.optimizer.starts;
    if (!starts || starts.count === 1) return { state: this.state, put: (next) => (this.state = next) };
    const multi = this.state as MultiStartState;
    const start = this.activeStart(multi);
    return {
      state: multi.starts[start]!,
      put: (next, best) => {
        multi.starts[start] = next;
        if (best !== undefined && best > fitnessOf(multi.bests[start]!)) multi.bests[start] = best;
      },
    };
  }

  /**
   * The genomes of the current generation to evaluate (the same array until
   * `tell`): the optimiser's candidates, or with a symmetric network their
   * symmetric parts. The optimiser searches the whole genome and learns of
   * its own candidates; their mirror-antisymmetric parts change nothing it
   * is scored on.
   */
  ask(): Genome[] {
    if (this.done) throw new Error('the run has finished all its generations');
    if (!this.pending) {
      const slot = this.optimizerSlot();
      const { state, candidates } = this.optimizer.ask(slot.state, this.params, this.rng);
      slot.put(state);
      this.pendingCandidates = candidates;
      const mirror = this.mirror;
      this.pending = mirror ? candidates.map((genome) => symmetrize(genome, mirror)) : candidates;
    }
    return this.pending;
  }

  /** Reports the evaluations of `ask()`'s candidates, in order. */
  tell(evaluations: readonly Evaluation[]): GenerationStats {
    const candidates = this.pending;
    if (!candidates) throw new Error('tell() without a pending ask()');
    if (evaluations.length !== candidates.length) {
      throw new Error(`tell() got ${evaluations.length} evaluations for ${candidates.length} candidates`);
    }
    const fitness = evaluations.map((e) => e.fitness);
    const slot = this.optimizerSlot();
    const next = this.optimizer.tell(slot.state, this.params, this.pendingCandidates!, fitness, this.rng);
    this.pending = undefined;
    this.pendingCandidates = undefined;

    let best = -Infinity;
    for (let i = 0; i < fitness.length; i++) {
      const f = fitness[i]!;
      if (f > best) best = f;
      this.considerForHallOfFame(candidates[i]!, evaluations[i]!);
    }
    slot.put(next, best);
    const previous = this.historyList[this.historyList.length - 1];
    const stats: GenerationStats = {
      generation: this.generationCount,
      best,
      ...meanAndStd(fitness),
      diversity: diversity(candidates),
      evaluations: (previous?.evaluations ?? 0) + candidates.length,
    };
    this.historyList.push(stats);
    this.generationCount++;
    return stats;
  }

  /**
   * Keeps the HALL_OF_FAME_SIZE best distinct genomes. Ties keep the earlier
   * one first, so the order never depends on anything but the run itself.
   */
  private considerForHallOfFame(genome: Genome, evaluation: Evaluation): void {
    const fame = this.fame;
    const worst = fame[fame.length - 1];
    if (fame.length >= HALL_OF_FAME_SIZE && worst !== undefined && !(evaluation.fitness > worst.fitness)) return;
    const encoded = encodeGenome(genome);
    if (fame.some((entry) => entry.genome === encoded)) return;
    let at = fame.findIndex((entry) => evaluation.fitness > entry.fitness);
    if (at < 0) at = fame.length;
    const scenarios = evaluation.scenarios?.map((s) => ({ fitness: s.fitness, terms: { ...s.terms }, steps: s.steps, terminated: s.terminated }));
    fame.splice(at, 0, { genome: encoded, fitness: evaluation.fitness, terms: { ...evaluation.terms }, generation: this.generationCount, ...(scenarios ? { scenarios } : {}) });
    if (fame.length > HALL_OF_FAME_SIZE) fame.pop();
  }

  /** A JSON snapshot between generations. */
  checkpoint(): RunCheckpoint {
    if (this.pending) throw new Error('checkpoint() between ask() and tell(): finish the generation first');
    return structuredCloneJson({
      version: CHECKPOINT_VERSION,
      config: this.experiment.config,
      generation: this.generationCount,
      optimizerState: this.state,
      rngState: this.rng.getState(),
      history: this.historyList,
      hallOfFame: this.fame,
    });
  }
}

/**
 * The run's state with several starts: each start's optimiser state, the
 * best fitness each has seen (null: none yet, or -Infinity), and the start
 * chosen to go on once every start has had its trial (null before).
 */
interface MultiStartState {
  starts: JsonValue[];
  bests: (number | null)[];
  chosen: number | null;
  [key: string]: JsonValue;
}

const fitnessOf = (stored: number | null): number => (stored === null ? -Infinity : stored);

/** The network's mirror image for a config with a symmetric network on a skeleton with mirrored bodies, else undefined. */
function mirrorOfSymmetricNetwork(experiment: ResolvedExperiment): GenomeMirror | undefined {
  const { config, skeleton, layout } = experiment;
  if (config.network.symmetric !== true) return undefined;
  const plan = bodyPlan(skeleton);
  if (plan.bodyPairs.length === 0) return undefined;
  return genomeMirror(layout, mirrorMaps(skeleton, config.observation, plan));
}

function structuredCloneJson<T>(value: T): T {
  return JSON.parse(JSON.stringify(value)) as T;
}

function meanAndStd(values: readonly number[]): { mean: number; std: number } {
  let sum = 0;
  for (const v of values) sum += v;
  const mean = sum / values.length;
  let squares = 0;
  for (const v of values) squares += (v - mean) * (v - mean);
  return { mean, std: sqrt(squares / values.length) };
}

function diversity(genomes: readonly Genome[]): number {
  const n = genomes.length;
  const dimension = genomes[0]?.length ?? 0;
  if (n === 0 || dimension === 0) return 0;
  let total = 0;
  for (let d = 0; d < dimension; d++) {
    let sum = 0;
    for (let i = 0; i < n; i++) sum += genomes[i]![d]!;
    const centre = sum / n;
    for (let i = 0; i < n; i++) {
      const delta = genomes[i]![d]! - centre;
      total += delta * delta;
    }
  }
  return sqrt(total / n);
}
