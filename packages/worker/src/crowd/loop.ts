/**
 * The crowd loop (`pnpm crowd:loop`, packages/worker/README.md): the paper's
 * cycle against a real crowd server, as a resumable job. Each round
 *   1. optimises (core's ExperimentRun on an evaluation pool), with the
 *      naturalness term when the server has a critic, seeded from the
 *      crowd's best of the same setup (core's seeds.ts rule) and the previous
 *      round's best;
 *   2. publishes the N best distinct solutions the server does not hold yet;
 *   3. waits until each has K votes (single votes and pair comparisons both
 *      count), or the timeout;
 *   4. asks for a retraining (with an admin token), then takes the newest
 *      critic for the next round (none: the next round goes on without
 *      naturalness).
 * The state is written (temp file + rename) after every generation and
 * every step, with the publications it intends before it posts any, so a
 * run killed at any point resumes without losing a round or publishing a
 * genome twice.
 */
import { existsSync, readFileSync } from 'node:fs';
import {
  ExperimentRun,
  describeCrowdSeeds,
  parseExperimentConfig,
  runEpisode,
  decodeGenome,
  seededPopulation,
  skeletonIdOf,
  type CriticModel,
  type ExperimentConfig,
  type GenerationStats,
} from '@crowdanim/core/sim';
import { z } from 'zod';
import { createNodePool } from '../node/node-pool.js';
import { driveRun, type RunEvaluator } from '../run-driver.js';
import { CriticInputError, missingCriticText, parseCriticModel, withCritic } from '../cli/critic-source.js';
import { writeJsonAtomic } from '../cli/files.js';
import {
  createPublisher,
  fetchCriticStatus,
  fetchCrowdSeeds,
  fetchSolutionAggregate,
  findPublished,
  isSimulationServer,
  newestCritic,
  isServerAnswer,
  retrainCritic,
  type Publisher,
} from '../cli/server-api.js';
import type { CriticStatus } from '@crowdanim/core/api';
import { formatZodIssues } from '@crowdanim/core/schema';

export const CROWD_LOOP_FORMAT = 'crowdanim-crowd-loop-checkpoint';

/** The loop's settings: fixed when it starts, kept in its checkpoint. */
export const crowdLoopSettingsSchema = z
  .object({
    /** The crowd server's base URL. */
    server: z.string().url(),
    rounds: z.int().min(1).max(1000),
    /** Generations of each round's optimisation. */
    generations: z.int().min(1).max(100_000),
    /** Best distinct new solutions published per round. */
    publishTop: z.int().min(1).max(100),
    /** Votes each published solution should get before the next round. */
    votes: z.int().min(1).max(1000),
    /** How long a round waits for those votes. */
    waitMinutes: z.number().positive().max(60 * 24 * 30),
    /** Round r runs with seed + 1000003 r (mod 2^32). */
    seed: z.int().min(0).max(0xffff_ffff),
    /** Weight of the naturalness term whenever the round has a critic. */
    naturalnessWeight: z.number().positive().finite(),
    /** Compatible top-rated genomes from the server put first in each round's population. */
    crowdSeeds: z.int().min(0),
    /** The previous round's best distinct genomes carried into the next population. */
    carry: z.int().min(0),
    /** `server`: the crowd's best of the whole server; `loop`: of this loop's own publications only. */
    crowdScope: z.enum(['server', 'loop']),
    /** Between two looks at the votes. */
    pollSeconds: z.number().positive().max(3600),
    /** A critic whose 5-fold AUC is below this (or unknown, when this is above 0) is not used; 0 takes the newest whatever its AUC. */
    minCriticAuc: z.number().min(0).max(1),
    /**
     * Rounds before this one optimise on fitness alone, whatever critic the
     * server has (0: every round takes one). From random genomes a strongly
     * weighted naturalness term pays for standing still steadily before a
     * gait is found, and the rounds after build on that (docs/crowd-loop.md).
     * Absent from checkpoints written before it existed: 0.
     */
    criticFromRound: z.int().min(0).max(1000).default(0),
    /**
     * The order the crowd's best are taken in: `rating` (the Wilson bound of
     * single votes) or `comparison` (the Bradley–Terry score of pair votes,
     * for a crowd that answers pairs only). Absent from older checkpoints: rating.
     */
    seedSort: z.enum(['rating', 'comparison']).default('rating'),
    /** The critic's score counts in full from this many metres on, in proportion below (fitness.naturalnessFullAt); absent: whatever the distance. */
    naturalnessFullAt: z.number().positive().finite().optional(),
  })
  .strict();
export type CrowdLoopSettings = z.infer<typeof crowdLoopSettingsSchema>;

const bestSchema = z.object({ genome: z.string(), fitness: z.number(), terms: z.record(z.string(), z.number()), generation: z.int() });
const criticRefSchema = z.object({ criticId: z.int(), auc: z.number().nullable(), model: z.unknown() });
export type CriticRef = { criticId: number; auc: number | null; model: CriticModel };

const publicationSchema = z.object({
  genome: z.string(),
  fitness: z.number(),
  generation: z.int(),
  distance: z.number(),
  /** intended: not posted yet; posting: maybe posted (the loop died waiting for the answer); accepted; rejected. */
  status: z.enum(['intended', 'posting', 'accepted', 'rejected']),
  id: z.int().nullable(),
  error: z.string().nullable(),
});
export type Publication = z.infer<typeof publicationSchema>;

const votesSchema = z.object({
  /** votes x accepted publications. */
  wanted: z.int(),
  /** Votes on them when the wait ended. */
  received: z.int(),
  /** Publications with at least K votes. */
  reached: z.int(),
  timedOut: z.boolean(),
});
const trainingSchema = z.object({ outcome: z.string(), criticId: z.int().nullable(), auc: z.number().nullable(), reason: z.string().nullable() });
const seededSchema = z.object({
  /** Solution ids of the crowd's genomes, best rated first. */
  crowdIds: z.array(z.int()),
  /** What the gathering said (describeCrowdSeeds). */
  crowd: z.string(),
  /** The previous round's genomes put in after them. */
  carried: z.array(z.string()),
});

const roundSchema = z.object({
  round: z.int().min(0),
  /** The round's whole config (critic, weights, seed, initial population). */
  config: z.unknown(),
  critic: criticRefSchema.nullable(),
  seeded: seededSchema,
  best: bestSchema,
  distance: z.number(),
  /** The best's naturalness score: by the round's critic, or by the critic after the round when the round had none; null without either. */
  naturalness: z.number().nullable(),
  naturalnessBy: z.int().nullable(),
  evaluations: z.int(),
  hallOfFame: z.array(bestSchema),
  published: z.array(publicationSchema),
  votes: votesSchema,
  training: trainingSchema.nullable(),
  criticAfter: criticRefSchema.nullable(),
  finishedAt: z.string(),
});
export type CompletedRound = Omit<z.infer<typeof roundSchema>, 'config' | 'critic' | 'criticAfter'> & {
  config: ExperimentConfig;
  critic: CriticRef | null;
  criticAfter: CriticRef | null;
};

const currentSchema = z.object({
  round: z.int().min(0),
  config: z.unknown(),
  critic: criticRefSchema.nullable(),
  seeded: seededSchema,
  phase: z.enum(['optimising', 'publishing', 'voting', 'critic']),
  /** The run at its last completed generation (core's RunCheckpoint). */
  run: z.unknown(),
  published: z.array(publicationSchema),
  /** When publishing began (ISO): where to look on the server for a POST whose answer was lost. */
  publishingSince: z.string().nullable(),
  votes: votesSchema.nullable(),
  training: trainingSchema.nullable(),
});
type CurrentRound = Omit<z.infer<typeof currentSchema>, 'config' | 'critic'> & { config: ExperimentConfig; critic: CriticRef | null };

const checkpointSchema = z
  .object({
    format: z.literal(CROWD_LOOP_FORMAT),
    version: z.literal(1),
    settings: crowdLoopSettingsSchema,
    /** The base config each round starts from. */
    config: z.unknown(),
    rounds: z.array(roundSchema),
    current: currentSchema.nullable(),
  })
  .strict();

export interface CrowdLoopState {
  format: typeof CROWD_LOOP_FORMAT;
  version: 1;
  settings: CrowdLoopSettings;
  config: ExperimentConfig;
  rounds: CompletedRound[];
  current: CurrentRound | null;
}

/** A checkpoint file that cannot be continued. */
export class CrowdLoopFileError extends Error {
  override readonly name = 'CrowdLoopFileError';
}

/** The base config: every round's, less what the loop sets per round (critic, naturalness weight). */
function baseConfig(input: unknown): ExperimentConfig {
  const config = parseExperimentConfig(input);
  const { naturalness: _dropped, ...weights } = config.fitness.weights;
  const { critic: _critic, ...fitness } = config.fitness;
  return parseExperimentConfig({ ...config, fitness: { ...fitness, weights } });
}

/** A new loop (validates the config: ConfigError names the field). */
export function newCrowdLoop(settings: CrowdLoopSettings, config: unknown): CrowdLoopState {
  const parsedSettings = crowdLoopSettingsSchema.parse(settings);
  const base = baseConfig(config);
  // Check what the rounds will run: the generations and a seed per round.
  parseExperimentConfig({ ...base, generations: parsedSettings.generations });
  return { format: CROWD_LOOP_FORMAT, version: 1, settings: parsedSettings, config: base, rounds: [], current: null };
}

const criticRef = (ref: z.infer<typeof criticRefSchema> | null, where: string): CriticRef | null =>
  ref === null ? null : { criticId: ref.criticId, auc: ref.auc, model: parseCriticModel(ref.model, where) };

/** Reads a checkpoint written by runCrowdLoop. */
export function loadCrowdLoop(file: string): CrowdLoopState {
  if (!existsSync(file)) throw new CrowdLoopFileError(`${file}: no such file`);
  let parsed: z.infer<typeof checkpointSchema>;
  try {
    parsed = checkpointSchema.parse(JSON.parse(readFileSync(file, 'utf8')));
  } catch (error) {
    const detail = error instanceof z.ZodError ? formatZodIssues(error) : (error as Error).message;
    throw new CrowdLoopFileError(`${file}: not a crowd-loop checkpoint (${detail})`);
  }
  try {
    return {
      format: CROWD_LOOP_FORMAT,
      version: 1,
      settings: parsed.settings,
      config: parseExperimentConfig(parsed.config),
      rounds: parsed.rounds.map((r) => ({
        ...r,
        config: parseExperimentConfig(r.config),
        critic: criticRef(r.critic, `${file}: round ${r.round}'s critic`),
        criticAfter: criticRef(r.criticAfter, `${file}: round ${r.round}'s critic after`),
      })),
      current: parsed.current && {
        ...parsed.current,
        config: parseExperimentConfig(parsed.current.config),
        critic: criticRef(parsed.current.critic, `${file}: the current round's critic`),
      },
    };
  } catch (error) {
    throw new CrowdLoopFileError(`${file}: ${(error as Error).message}`);
  }
}

export interface RoundStart {
  round: number;
  critic: CriticRef | null;
  crowd: { ids: number[]; text: string };
  carried: number;
  resumed: boolean;
}

export interface CrowdLoopHooks {
  /** Ends the loop cleanly at the next step (a checkpoint of the last completed generation or step is on disk). */
  signal?: AbortSignal;
  /** Progress and notes, one line each (the CLI prints them on stderr). */
  log?: (line: string) => void;
  onRoundStart?: (start: RoundStart) => void;
  onGeneration?: (round: number, stats: GenerationStats, evaluationsPerSecond: number) => void;
  /**
   * After a round's publications and before the wait for their votes (also
   * when a resumed loop takes up that wait again): a driver's simulated
   * crowd can rate them here.
   */
  afterPublish?: (round: number, ids: readonly number[]) => void | Promise<void>;
  onRoundEnd?: (round: CompletedRound) => void;
}

export interface CrowdLoopRun {
  /** Where the state is written after every step. */
  checkpoint: string;
  /** For POST /api/admin/critic/retrain after each round's votes; never written to the checkpoint. */
  adminToken?: string;
  /** A pool to evaluate on, local or the queue's (left open); otherwise one of `workers` threads is made and closed. */
  pool?: RunEvaluator;
  workers?: number;
}

export interface CrowdLoopOutcome {
  state: CrowdLoopState;
  /** The signal ended it before the last round. */
  interrupted: boolean;
}

const MAX_SEED = 0x1_0000_0000;
const roundSeed = (settings: CrowdLoopSettings, round: number) => (settings.seed + 1_000_003 * round) % MAX_SEED;

/** A run's best distinct genomes (by fitness: equal fitness is almost surely the same motion). */
const distinct = <T extends { fitness: number }>(fame: readonly T[]): T[] => fame.filter((s, i, all) => all.findIndex((o) => o.fitness === s.fitness) === i);

function abortable(ms: number, signal: AbortSignal | undefined): Promise<void> {
  return new Promise((resolve, reject) => {
    if (signal?.aborted) return reject(signal.reason);
    const timer = setTimeout(() => {
      signal?.removeEventListener('abort', onAbort);
      resolve();
    }, ms);
    const onAbort = () => {
      clearTimeout(timer);
      reject(signal!.reason);
    };
    signal?.addEventListener('abort', onAbort, { once: true });
  });
}

/** The naturalness of a genome's motion by a critic (an episode with the critic in the config). */
function naturalnessOf(config: ExperimentConfig, genome: string, model: CriticModel, weight: number): number {
  const scored = parseExperimentConfig({ ...withCritic(config, model, weight), initialPopulation: [] });
  return runEpisode(scored, decodeGenome(genome)).terms.naturalness;
}

/** The server's newest critic as a reference the loop can use, or null (said why in the log). */
export async function takeCritic(server: string, minAuc: number, log: (line: string) => void): Promise<CriticRef | null> {
  const report = await newestCritic(server);
  if (report === null) {
    let missing = '';
    try {
      missing = ` (${missingCriticText(await fetchCriticStatus(server))})`;
    } catch {
      // An older server without /api/critic/status.
    }
    log(`crowd-loop: the server has no critic yet${missing}; the next round goes on without naturalness`);
    return null;
  }
  if (minAuc > 0 && (report.metrics.auc === null || report.metrics.auc < minAuc)) {
    const auc = report.metrics.auc === null ? 'unknown (one class only)' : report.metrics.auc.toFixed(3);
    log(`crowd-loop: critic-${report.id}'s 5-fold AUC is ${auc}, below ${minAuc}; the next round goes on without naturalness`);
    return null;
  }
  try {
    return { criticId: report.id, auc: report.metrics.auc, model: parseCriticModel(report.model, `critic ${report.id}`) };
  } catch (error) {
    if (!(error instanceof CriticInputError)) throw error;
    log(`crowd-loop: ${error.message}; the next round goes on without naturalness`);
    return null;
  }
}

/**
 * Runs the loop from its state to its last round (or until the signal),
 * writing the state to `run.checkpoint` after every generation and step.
 * Failures (the server down, a pool failure) reject; the checkpoint on
 * disk then continues the loop.
 */
export async function runCrowdLoop(initial: CrowdLoopState, run: CrowdLoopRun, hooks: CrowdLoopHooks = {}): Promise<CrowdLoopOutcome> {
  const state = initial;
  const { settings } = state;
  const server = settings.server;
  const log = hooks.log ?? (() => {});
  const signal = hooks.signal;
  const save = () => writeJsonAtomic(run.checkpoint, state);
  const own = run.pool === undefined ? createNodePool(run.workers === undefined ? {} : { workers: run.workers }) : undefined;
  const pool: RunEvaluator = run.pool ?? own!;
  let simulated: boolean | undefined;
  let publisher: Publisher | undefined;
  const aborted = () => signal?.aborted === true;

  try {
    while (state.rounds.length < settings.rounds || state.current !== null) {
      if (aborted()) return { state, interrupted: true };
      const resumed = state.current !== null;
      const current = state.current ?? (state.current = await startRound(state, log));
      const round = current.round;
      if (current.phase === 'optimising') {
        hooks.onRoundStart?.({
          round,
          critic: current.critic,
          crowd: { ids: current.seeded.crowdIds, text: current.seeded.crowd },
          carried: current.seeded.carried.length,
          resumed,
        });
        save();
        const experiment = ExperimentRun.restore(current.run);
        const started = performance.now();
        let evaluated = 0;
        try {
          await driveRun(experiment, pool, {
            ...(signal ? { signal } : {}),
            onGeneration: (stats) => {
              current.run = experiment.checkpoint();
              save();
              evaluated += experiment.config.population;
              hooks.onGeneration?.(round, stats, evaluated / ((performance.now() - started) / 1000));
            },
          });
        } catch (error) {
          if (aborted()) return { state, interrupted: true };
          throw error;
        }
        // What the server does not hold yet: not the crowd's own genomes, not what earlier rounds published.
        const known = new Set([...state.rounds.flatMap((r) => r.published.map((p) => p.genome)), ...current.config.initialPopulation.filter((g) => !current.seeded.carried.includes(g))]);
        const fresh = distinct(experiment.hallOfFame).filter((s) => !known.has(s.genome));
        current.published = fresh.slice(0, settings.publishTop).map((s) => ({
          genome: s.genome,
          fitness: s.fitness,
          generation: s.generation,
          distance: s.terms.distance,
          status: 'intended',
          id: null,
          error: null,
        }));
        current.phase = 'publishing';
        current.publishingSince = new Date().toISOString();
        save();
      }

      if (current.phase === 'publishing') {
        const skeleton = skeletonIdOf(current.config);
        const unsure = current.published.filter((p) => p.status === 'posting');
        if (unsure.length > 0) {
          // Posted before the loop died, or not: the server says.
          const found = await findPublished(server, skeleton, unsure.map((p) => p.genome), new Date(current.publishingSince ?? 0));
          for (const p of unsure) {
            const id = found.get(p.genome);
            if (id !== undefined) {
              Object.assign(p, { status: 'accepted', id });
              log(`publish: solution ${id} was posted before the interruption`);
            } else p.status = 'intended';
          }
          save();
        }
        for (const p of current.published.filter((q) => q.status === 'intended')) {
          if (aborted()) return { state, interrupted: true };
          simulated ??= await isSimulationServer(server);
          publisher ??= await createPublisher(server, { simulated });
          p.status = 'posting';
          save();
          const outcome = await publisher.publish(current.config, p);
          if (outcome.accepted) Object.assign(p, { status: 'accepted', id: Number(outcome.id) });
          else Object.assign(p, { status: 'rejected', error: outcome.error ?? 'rejected' });
          save();
          log(outcome.accepted ? `publish: accepted fitness ${p.fitness} as solution ${p.id}` : `publish: rejected fitness ${p.fitness}: ${p.error}`);
        }
        current.phase = 'voting';
        save();
      }

      if (current.phase === 'voting') {
        const ids = current.published.filter((p) => p.status === 'accepted').map((p) => p.id!);
        await hooks.afterPublish?.(round, ids);
        current.votes = await waitForVotes(server, ids, settings, signal);
        if (current.votes === null) return { state, interrupted: true };
        current.phase = 'critic';
        save();
      }

      if (current.phase === 'critic') {
        if (run.adminToken !== undefined) {
          if (current.training === null) {
            try {
              const training = await retrainCritic(server, run.adminToken);
              current.training = { outcome: training.outcome, criticId: training.criticId, auc: training.auc, reason: training.reason };
            } catch (error) {
              if (!isServerAnswer(error)) throw error;
              current.training = { outcome: 'refused', criticId: null, auc: null, reason: `${error.status} ${error.code}: ${error.message}` };
              log(`crowd-loop: the server refused the retraining (${error.status} ${error.code}: ${error.message})`);
            }
            save();
          }
        } else {
          await settleRetraining(server, signal);
        }
        if (aborted()) return { state, interrupted: true };
        const criticAfter = await takeCritic(server, settings.minCriticAuc, log);
        const experiment = ExperimentRun.restore(current.run);
        const best = experiment.best!;
        const naturalnessBy = current.critic?.criticId ?? criticAfter?.criticId ?? null;
        const naturalness =
          current.critic !== null
            ? best.terms.naturalness
            : criticAfter !== null
              ? naturalnessOf(current.config, best.genome, criticAfter.model, settings.naturalnessWeight)
              : null;
        const done: CompletedRound = {
          round,
          config: current.config,
          critic: current.critic,
          seeded: current.seeded,
          best,
          distance: best.terms.distance,
          naturalness,
          naturalnessBy,
          evaluations: experiment.history.at(-1)?.evaluations ?? 0,
          hallOfFame: [...experiment.hallOfFame],
          published: current.published,
          votes: current.votes ?? { wanted: 0, received: 0, reached: 0, timedOut: false },
          training: current.training,
          criticAfter,
          finishedAt: new Date().toISOString(),
        };
        state.rounds.push(done);
        state.current = null;
        save();
        hooks.onRoundEnd?.(done);
      }
    }
    return { state, interrupted: false };
  } finally {
    await own?.close();
  }

  async function startRound(s: CrowdLoopState, say: (line: string) => void): Promise<CurrentRound> {
    const round = s.rounds.length;
    const previous = s.rounds.at(-1);
    const critic = round < settings.criticFromRound ? null : previous ? previous.criticAfter : await takeCritic(server, settings.minCriticAuc, say);
    const plain = { ...s.config, seed: roundSeed(settings, round), generations: settings.generations };
    const config = parseExperimentConfig(critic ? withCritic(plain, critic.model, settings.naturalnessWeight, settings.naturalnessFullAt) : plain);
    const carried = previous ? distinct(previous.hallOfFame).slice(0, settings.carry).map((b) => b.genome) : [];
    const own = new Set(s.rounds.flatMap((r) => r.published.filter((p) => p.id !== null).map((p) => p.id!)));
    const room = Math.max(0, Math.min(settings.crowdSeeds, config.population - carried.length));
    const crowd =
      settings.crowdScope === 'loop' && own.size === 0
        ? { genomes: [], ids: [], text: 'none yet from this loop' }
        : await fetchCrowdSeeds(server, config, room, { sort: settings.seedSort, ...(settings.crowdScope === 'loop' ? { only: (id: number) => own.has(id) } : {}) }).then((seeds) => ({
            genomes: seeds.genomes,
            ids: seeds.ids,
            text: describeCrowdSeeds(seeds),
          }));
    const seededConfig = parseExperimentConfig({ ...config, initialPopulation: seededPopulation(config, [...crowd.genomes, ...carried]) });
    return {
      round,
      config: seededConfig,
      critic,
      seeded: { crowdIds: crowd.ids, crowd: crowd.text, carried },
      phase: 'optimising',
      run: ExperimentRun.create(seededConfig).checkpoint(),
      published: [],
      publishingSince: null,
      votes: null,
      training: null,
    };
  }
}

/** Polls the published solutions until each has K votes or the wait is over; null when the signal ended it. */
async function waitForVotes(server: string, ids: readonly number[], settings: CrowdLoopSettings, signal: AbortSignal | undefined): Promise<z.infer<typeof votesSchema> | null> {
  const deadline = Date.now() + settings.waitMinutes * 60_000;
  const votes = new Map<number, number>();
  for (;;) {
    for (const id of ids) {
      if ((votes.get(id) ?? 0) >= settings.votes) continue;
      const solution = await fetchSolutionAggregate(server, id);
      const comparison = solution.comparison;
      votes.set(id, solution.votes + (comparison ? comparison.wins + comparison.losses + comparison.ties : 0));
    }
    const reached = ids.filter((id) => (votes.get(id) ?? 0) >= settings.votes).length;
    const timedOut = reached < ids.length && Date.now() >= deadline;
    if (reached === ids.length || timedOut) {
      return { wanted: settings.votes * ids.length, received: [...votes.values()].reduce((a, b) => a + b, 0), reached, timedOut };
    }
    try {
      await abortable(Math.min(settings.pollSeconds * 1000, Math.max(0, deadline - Date.now())), signal);
    } catch {
      return null;
    }
  }
}

/** Without an admin token the server retrains by itself: let a training under way finish (at most 10 minutes). */
async function settleRetraining(server: string, signal: AbortSignal | undefined): Promise<void> {
  const deadline = Date.now() + 10 * 60_000;
  for (;;) {
    let status: CriticStatus;
    try {
      status = await fetchCriticStatus(server);
    } catch (error) {
      if (isServerAnswer(error)) return; // an older server without the status
      throw error;
    }
    if (!status.retrain.running || Date.now() >= deadline) return;
    try {
      await abortable(500, signal);
    } catch {
      return;
    }
  }
}
