/**
 * `pnpm batch`: evolves a controller headlessly on worker threads (see
 * --help and packages/worker/README.md). Exit codes: 0 success, 2 bad arguments or config,
 * 1 failure.
 */
import { existsSync, readFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { resolve } from 'node:path';
import {
  RESULT_FILE_FORMAT,
  RESULT_FILE_VERSION,
  ConfigError,
  decodeClip,
  decodeGenome,
  DEFAULT_NATURALNESS_WEIGHT,
  describeCrowdSeeds,
  describeGait,
  describeGaitInWords,
  ExperimentRun,
  naturalWalkProblems,
  parseExperimentConfig,
  WALKING_PRESETS,
  runEpisode,
  seededPopulation,
  skeletonIdOf,
  skeletonSpecOf,
  type GaitReport,
  type RunCheckpoint,
} from '@crowdanim/core/sim';
import { z } from 'zod';
import { createNodePool } from '../node/node-pool.js';
import type { EvaluationPool } from '../pool.js';
import { QueuePool } from '../queue/queue-pool.js';
import { driveRun } from '../run-driver.js';
import { composeConfig, HELP, parseBatchArgs, UsageError, type BatchOptions } from './args.js';
import { writeJsonAtomic } from './files.js';
import { Progress } from './progress.js';
import { CriticInputError, describeCritic, loadCritic, withCritic } from './critic-source.js';
import { ApiError, describeServerError, fetchCrowdSeeds, publishSolutions, ServerError } from './server-api.js';

export const BATCH_CHECKPOINT_FORMAT = 'crowdanim-batch-checkpoint';

/** A checkpoint file: the run's own checkpoint plus the batch's options, so --resume needs no other flag. */
const checkpointFileSchema = z.object({
  format: z.literal(BATCH_CHECKPOINT_FORMAT),
  version: z.literal(1),
  options: z.object({
    out: z.string().optional(),
    checkpoint: z.string(),
    publish: z.string().optional(),
    top: z.int().min(1),
  }),
  run: z.unknown(),
});

/** The gait report (core's describeGait) of the best's episode, re-simulated: its first scenario's clip. */
export function bestGait(run: ExperimentRun): GaitReport | null {
  const best = run.best;
  if (!best) return null;
  const episode = runEpisode(run.config, decodeGenome(best.genome));
  return describeGait(decodeClip(episode.clip), skeletonSpecOf(run.config), { terms: episode.terms });
}

/** The result file (core's resultFileSchema): only what the run determines, so an interrupted and resumed run writes the same bytes. */
export function resultOf(run: ExperimentRun, gait: GaitReport | null = bestGait(run)) {
  return {
    format: RESULT_FILE_FORMAT,
    version: RESULT_FILE_VERSION,
    config: run.config,
    history: run.history.map(({ generation, best, mean, std, diversity, evaluations }) => ({ generation, best, mean, std, diversity, evaluations })),
    best: run.best,
    top: run.hallOfFame,
    /** The best's gait report, figures with their units (packages/core/src/gait/report.ts). */
    gait,
  };
}

interface Job {
  run: ExperimentRun;
  options: { out?: string; checkpoint?: string; publish?: string; top: number };
}

/** A server's failure (down, or an error answer) as a ServerError naming the flag (exit 1). */
async function fromServer<T>(flag: string, work: Promise<T>): Promise<T> {
  try {
    return await work;
  } catch (error) {
    if (error instanceof ApiError) throw new ServerError(`${flag}: ${describeServerError(error)}`);
    throw error;
  }
}

async function prepare(options: BatchOptions): Promise<Job> {
  if (options.resume !== undefined) {
    if (!existsSync(options.resume)) throw new UsageError(`--resume ${options.resume}: no such file`);
    let file: z.infer<typeof checkpointFileSchema>;
    try {
      file = checkpointFileSchema.parse(JSON.parse(readFileSync(options.resume, 'utf8')));
    } catch (error) {
      throw new UsageError(`--resume ${options.resume}: not a batch checkpoint (${(error as Error).message.split('\n')[0]})`);
    }
    let run: ExperimentRun;
    try {
      run = ExperimentRun.restore(file.run);
    } catch (error) {
      throw new UsageError(`--resume ${options.resume}: ${(error as Error).message}`);
    }
    return {
      run,
      options: {
        ...file.options,
        ...(options.out !== undefined ? { out: options.out } : {}),
        ...(options.publish !== undefined ? { publish: options.publish } : {}),
      },
    };
  }
  let composed = composeConfig(options);
  if (options.critic !== undefined) {
    const base = process.env.INIT_CWD ?? process.cwd();
    const critic = await fromServer('--critic', loadCritic(options.critic, resolve(base, options.critic)));
    const weight = options.naturalnessWeight ?? DEFAULT_NATURALNESS_WEIGHT;
    composed = withCritic(composed, critic.model, weight);
    console.error(`batch: ${describeCritic(critic, weight)}`);
  }
  let config = parseExperimentConfig(composed);
  if (options.seedFrom !== undefined) {
    const seeds = await fromServer('--seed-from', fetchCrowdSeeds(options.seedFrom, config, Math.min(options.top, config.population)));
    console.error(
      `seed-from: ${describeCrowdSeeds(seeds)} (${skeletonIdOf(config)} at ${options.seedFrom}); ` +
        (seeds.ids.length > 0 ? `solutions ${seeds.ids.join(', ')} first in the initial population` : 'the run starts from random genomes'),
    );
    config = parseExperimentConfig({ ...config, initialPopulation: seededPopulation(config, seeds.genomes) });
  }
  const job: Job = { run: ExperimentRun.create(config), options: { top: options.top } };
  if (options.out !== undefined) job.options.out = options.out;
  if (options.checkpoint !== undefined) job.options.checkpoint = options.checkpoint;
  if (options.publish !== undefined) job.options.publish = options.publish;
  return job;
}

/**
 * Paths are relative to where the user typed the command: pnpm runs scripts
 * from the package's directory but keeps the caller's in INIT_CWD.
 */
function resolvePaths(options: BatchOptions): BatchOptions {
  const base = process.env.INIT_CWD ?? process.cwd();
  const at = (path: string | undefined) => (path === undefined ? undefined : resolve(base, path));
  const resolved: BatchOptions = { ...options };
  for (const key of ['config', 'out', 'checkpoint', 'resume'] as const) {
    const path = at(options[key]);
    if (path !== undefined) resolved[key] = path;
  }
  return resolved;
}

function saveCheckpoint(job: Job, checkpoint: RunCheckpoint, path: string): void {
  writeJsonAtomic(path, {
    format: BATCH_CHECKPOINT_FORMAT,
    version: 1,
    options: { ...job.options, checkpoint: path },
    run: checkpoint,
  });
}

export async function main(argv: string[]): Promise<number> {
  let options: BatchOptions;
  let job: Job;
  try {
    options = resolvePaths(parseBatchArgs(argv));
    if (options.help) {
      console.log(HELP);
      return 0;
    }
    job = await prepare(options);
  } catch (error) {
    if (error instanceof UsageError || error instanceof ConfigError || error instanceof CriticInputError) {
      console.error(`batch: ${error.message}`);
      return 2;
    }
    if (error instanceof ServerError) {
      console.error(`batch: ${error.message}`);
      return 1;
    }
    throw error;
  }

  const { run } = job;
  let pool: EvaluationPool | QueuePool;
  if (options.queue !== undefined) {
    try {
      pool = await QueuePool.connect({ url: options.queue, firstGeneration: run.generation, ...(options.shardSize === undefined ? {} : { shardSize: options.shardSize }) });
    } catch (error) {
      console.error(`batch: --queue: ${(error as Error).message}`);
      return 1;
    }
  } else {
    pool = createNodePool({ workers: options.workers ?? availableParallelism() });
  }
  const queuePool = pool instanceof QueuePool ? pool : undefined;
  const progress = new Progress(process.stdout, run.config.generations, run.generation);
  const controller = new AbortController();
  let interrupted = false;
  const onSignal = () => {
    interrupted = true;
    controller.abort();
  };
  process.once('SIGINT', onSignal);
  process.once('SIGTERM', onSignal);
  const interruptionCheckpoint = job.options.checkpoint ?? `${job.options.out ?? 'batch'}.checkpoint.json`;
  console.error(
    `batch: ${run.config.skeleton === undefined ? '' : typeof run.config.skeleton === 'string' ? run.config.skeleton : run.config.skeleton.id}, ` +
      `${run.config.optimizer.id}, population ${run.config.population}, generations ${run.generation}..${run.config.generations}, ` +
      (queuePool ? `queue ${queuePool.url} (run ${queuePool.runId}, ${queuePool.shardSize} genomes a job)` : `${(pool as EvaluationPool).size} workers`),
  );
  // The queue's progress line: how many worker:serve processes are connected, at the start and whenever it changes.
  let serving = -1;
  const reportServing = async () => {
    if (!queuePool) return;
    const now = await queuePool.workersServing().catch(() => serving);
    if (now === serving) return;
    console.error(
      now === 0
        ? `batch: queue: no worker serving ${queuePool.url}; start one with pnpm worker:serve --queue ${queuePool.url}`
        : `batch: queue: ${now} worker${now === 1 ? '' : 's'} serving${serving >= 0 ? ` (was ${serving})` : ''}`,
    );
    serving = now;
  };
  await reportServing();
  // The state at the last generation boundary: an interruption mid-generation resumes from there.
  let lastCheckpoint = run.checkpoint();
  try {
    await driveRun(run, pool, {
      signal: controller.signal,
      onGeneration: async (stats) => {
        lastCheckpoint = run.checkpoint();
        if (job.options.checkpoint !== undefined) saveCheckpoint(job, lastCheckpoint, job.options.checkpoint);
        progress.generation(stats, run.config.population);
        await reportServing();
      },
    });
  } catch (error) {
    progress.interrupt();
    if (interrupted) {
      saveCheckpoint(job, lastCheckpoint, interruptionCheckpoint);
      console.error(`batch: interrupted after ${lastCheckpoint.generation} generations; checkpoint written to ${interruptionCheckpoint}; continue with --resume ${interruptionCheckpoint}`);
      return 130;
    }
    console.error(`batch: ${(error as Error).message}`);
    return 1;
  } finally {
    process.off('SIGINT', onSignal);
    process.off('SIGTERM', onSignal);
    await pool.close();
  }

  const gait = bestGait(run);
  if (job.options.out !== undefined) {
    writeJsonAtomic(job.options.out, resultOf(run, gait));
    console.error(`batch: result written to ${job.options.out}`);
  }
  console.error(`batch: best fitness ${run.best?.fitness} (generation ${run.best?.generation})`);
  if (gait) {
    for (const line of describeGaitInWords(gait)) console.error(`batch: gait: ${line}`);
    if (WALKING_PRESETS.has(run.config.fitness.preset)) {
      const problems = naturalWalkProblems(gait, {}, run.best?.terms.fell === 1);
      console.error(`batch: gait: ${problems.length === 0 ? 'a natural walk' : `not yet a natural walk: ${problems.join('; ')}`}`);
    }
  }
  if (job.options.publish !== undefined) {
    const distinct = run.hallOfFame.filter((s, i, all) => all.findIndex((o) => o.fitness === s.fitness) === i).slice(0, job.options.top);
    try {
      const outcomes = await publishSolutions(job.options.publish, distinct.map((solution) => ({ config: run.config, solution })));
      for (const o of outcomes) {
        console.error(o.accepted ? `publish: accepted fitness ${o.fitness} as solution ${o.id}` : `publish: rejected fitness ${o.fitness}: ${o.error}`);
      }
      const accepted = outcomes.filter((o) => o.accepted).length;
      console.error(`publish: ${accepted} accepted, ${outcomes.length - accepted} rejected`);
      if (accepted < outcomes.length) return 1;
    } catch (error) {
      console.error(`batch: --publish: ${(error as Error).message}${job.options.out ? ` (the result file ${job.options.out} was written)` : ''}`);
      return 1;
    }
  }
  return 0;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  main(process.argv.slice(2)).then(
    (code) => process.exit(code),
    (error: unknown) => {
      console.error(`batch: ${(error as Error).stack ?? String(error)}`);
      process.exit(1);
    },
  );
}
