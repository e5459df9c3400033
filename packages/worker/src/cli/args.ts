import { readFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { CONFIG_PRESETS, DEFAULT_NATURALNESS_WEIGHT, type ConfigPresetId } from '@crowdanim/core/schema';
import { parseRedisUrl } from '../queue/protocol.js';

/** Bad command-line input: the CLI prints the message and exits with 2. */
export class UsageError extends Error {
  override readonly name = 'UsageError';
}

export const HELP = `Usage: pnpm batch [options]

Evolves a controller headlessly on worker threads.

Experiment (override the --config file field by field):
  --config FILE          a whole ExperimentConfig as JSON
  --preset NAME          start from a named config instead: default (walks naturally
                         in a few thousand evaluations), fast (config version 2: walks,
                         with no posture priors) or paper (Kenwright's exact setting)
  --skeleton ID          walker | hopper | dinosaur, or a versioned id (walker-v1)
  --optimizer ID         sep-cma-es (the default) | openai-es | de | ga
  --population N         individuals per generation (4..4096)
  --generations N        generations to run
  --seed N               seed of the run's noise generator (0..4294967295)
  --noise KIND           seeded | chaos | builtin (builtin is not reproducible)
  --episode-seconds S    episode length in seconds (at most 60)
  --observation PRESET   gait (the default) | paper | extended
  --hidden LIST          hidden layer sizes, e.g. 30,30,30 (empty for none)
  --fitness PRESET       steady-walk (the default) | walk | stand | jump
  --critic URL|FILE      add the crowd's naturalness critic to the fitness: a server
                         (its newest critic), a critic's URL (.../api/critic/N), or a
                         JSON file with a critic report or model (fitness.critic)
  --naturalness-weight W weight of the naturalness term with --critic (default
                         ${DEFAULT_NATURALNESS_WEIGHT}: the critic's score is in 0..1 beside 10-16 m of walking,
                         so it takes metres of weight to change the gait)

Execution:
  --workers N            worker threads (default: one per core)
  --queue URL            evaluate on \`pnpm worker:serve\` processes through a BullMQ
                         queue on Redis (redis://HOST:PORT) instead of local threads
  --shard-size N         genomes per queue job with --queue (default 8)
  --out FILE             write the result (config, history, best genome and terms)
  --checkpoint FILE      save everything the run needs after every generation
  --resume FILE          continue from a checkpoint (needs no other flag)
  --seed-from URL        put the server's top-rated solutions of the same skeleton
                         and network into the initial population (with --top)
  --publish URL          post the best distinct solutions to the server (with --top)
  --top N                how many solutions --seed-from and --publish take (default 5)
  --help                 this text

Exit codes: 0 success, 2 bad arguments or config, 1 failure.`;

export interface BatchOptions {
  config?: string;
  preset?: ConfigPresetId;
  overrides: Record<string, unknown>;
  workers?: number;
  /** Evaluate through the BullMQ queue on this Redis (redis://HOST:PORT) instead of local threads. */
  queue?: string;
  /** Genomes per queue job (with --queue). */
  shardSize?: number;
  out?: string;
  checkpoint?: string;
  resume?: string;
  seedFrom?: string;
  publish?: string;
  top: number;
  /** A server URL, a critic's URL or a file (a file path is resolved like the others). */
  critic?: string;
  naturalnessWeight?: number;
  help: boolean;
}

const OPTIONS = {
  config: { type: 'string' },
  preset: { type: 'string' },
  skeleton: { type: 'string' },
  optimizer: { type: 'string' },
  population: { type: 'string' },
  generations: { type: 'string' },
  seed: { type: 'string' },
  noise: { type: 'string' },
  'episode-seconds': { type: 'string' },
  observation: { type: 'string' },
  hidden: { type: 'string' },
  fitness: { type: 'string' },
  workers: { type: 'string' },
  queue: { type: 'string' },
  'shard-size': { type: 'string' },
  out: { type: 'string' },
  checkpoint: { type: 'string' },
  resume: { type: 'string' },
  'seed-from': { type: 'string' },
  publish: { type: 'string' },
  top: { type: 'string' },
  critic: { type: 'string' },
  'naturalness-weight': { type: 'string' },
  help: { type: 'boolean' },
} as const;

function integer(flag: string, text: string, min: number): number {
  if (!/^-?\d+$/.test(text.trim())) throw new UsageError(`--${flag} must be an integer, got "${text}"`);
  const value = Number(text);
  if (value < min) throw new UsageError(`--${flag} must be at least ${min}, got ${value}`);
  return value;
}

/** A weight: a finite number above 0. */
export function positiveNumber(flag: string, text: string): number {
  const value = Number(text.trim());
  if (text.trim() === '' || !Number.isFinite(value) || value <= 0) throw new UsageError(`--${flag} must be a finite number above 0, got "${text}"`);
  return value;
}

function url(flag: string, text: string): string {
  try {
    const parsed = new URL(text);
    if (parsed.protocol !== 'http:' && parsed.protocol !== 'https:') throw new Error('not http');
    return text.replace(/\/+$/, '');
  } catch {
    throw new UsageError(`--${flag} must be an http(s) URL such as http://127.0.0.1:3000, got "${text}"`);
  }
}

export function parseBatchArgs(argv: string[]): BatchOptions {
  let values: ReturnType<typeof parseArgs<{ options: typeof OPTIONS; strict: true; allowPositionals: false }>>['values'];
  try {
    ({ values } = parseArgs({ args: argv, options: OPTIONS, strict: true, allowPositionals: false }));
  } catch (error) {
    throw new UsageError(`${(error as Error).message} (see --help)`);
  }
  const overrides: Record<string, unknown> = {};
  if (values.skeleton !== undefined) overrides.skeleton = values.skeleton;
  if (values.optimizer !== undefined) overrides.optimizer = values.optimizer;
  if (values.population !== undefined) overrides.population = integer('population', values.population, 1);
  if (values.generations !== undefined) overrides.generations = integer('generations', values.generations, 1);
  if (values.seed !== undefined) overrides.seed = integer('seed', values.seed, 0);
  if (values.noise !== undefined) overrides.noise = values.noise;
  if (values['episode-seconds'] !== undefined) {
    const seconds = Number(values['episode-seconds']);
    if (!Number.isFinite(seconds)) throw new UsageError(`--episode-seconds must be a number, got "${values['episode-seconds']}"`);
    overrides.episodeSeconds = seconds;
  }
  if (values.observation !== undefined) overrides.observation = values.observation;
  if (values.hidden !== undefined) {
    const text = values.hidden.trim();
    overrides.hidden = text === '' ? [] : text.split(',').map((part) => integer('hidden', part, 1));
  }
  if (values.fitness !== undefined) overrides.fitness = values.fitness;
  const options: BatchOptions = {
    overrides,
    top: values.top === undefined ? 5 : integer('top', values.top, 1),
    help: values.help ?? false,
  };
  if (values.config !== undefined) options.config = values.config;
  if (values.preset !== undefined) {
    if (!Object.hasOwn(CONFIG_PRESETS, values.preset)) {
      throw new UsageError(`--preset must be one of ${Object.keys(CONFIG_PRESETS).join(', ')}, got "${values.preset}"`);
    }
    if (options.config !== undefined) throw new UsageError('--preset and --config both give the starting config; use one');
    options.preset = values.preset as ConfigPresetId;
  }
  if (values.workers !== undefined) options.workers = integer('workers', values.workers, 1);
  if (values.queue !== undefined) {
    try {
      options.queue = parseRedisUrl(values.queue).href;
    } catch (error) {
      throw new UsageError(`--queue ${(error as Error).message}`);
    }
    if (values.workers !== undefined) throw new UsageError('--workers counts local threads; with --queue the threads are the worker:serve processes\' (--concurrency there)');
  }
  if (values['shard-size'] !== undefined) {
    if (values.queue === undefined) throw new UsageError('--shard-size sizes the queue\'s jobs: give --queue too');
    options.shardSize = integer('shard-size', values['shard-size'], 1);
  }
  if (values.out !== undefined) options.out = values.out;
  if (values.checkpoint !== undefined) options.checkpoint = values.checkpoint;
  if (values.resume !== undefined) options.resume = values.resume;
  if (values['seed-from'] !== undefined) options.seedFrom = url('seed-from', values['seed-from']);
  if (values.publish !== undefined) options.publish = url('publish', values.publish);
  if (values.critic !== undefined) {
    if (/^https?:\/\//i.test(values.critic)) url('critic', values.critic);
    else if (/^[a-z][a-z0-9+.-]*:\/\//i.test(values.critic)) throw new UsageError(`--critic must be an http(s) URL or a file, got "${values.critic}"`);
    options.critic = values.critic;
  }
  if (values['naturalness-weight'] !== undefined) {
    if (values.critic === undefined) throw new UsageError('--naturalness-weight weights the critic\'s term: give --critic too');
    options.naturalnessWeight = positiveNumber('naturalness-weight', values['naturalness-weight']);
  }
  if (options.resume !== undefined) {
    const conflicting = [
      ...Object.keys(overrides).map((key) => key.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`)),
      ...(options.config ? ['config'] : []),
      ...(options.preset ? ['preset'] : []),
      ...(options.seedFrom ? ['seed-from'] : []),
      ...(options.critic ? ['critic'] : []),
    ];
    if (conflicting.length > 0) {
      throw new UsageError(`--resume continues the checkpoint's own experiment; drop ${conflicting.map((f) => `--${f}`).join(', ')}`);
    }
  }
  return options;
}

/** The config file (if any) with the flags applied on top, not yet validated. */
export function composeConfig(options: BatchOptions): Record<string, unknown> {
  let base: Record<string, unknown> = options.preset ? { ...CONFIG_PRESETS[options.preset].config } : {};
  if (options.config !== undefined) {
    let text: string;
    try {
      text = readFileSync(options.config, 'utf8');
    } catch (error) {
      throw new UsageError(`--config ${options.config}: cannot read the file (${(error as NodeJS.ErrnoException).code ?? (error as Error).message})`);
    }
    try {
      base = JSON.parse(text) as Record<string, unknown>;
    } catch (error) {
      throw new UsageError(`--config ${options.config}: not valid JSON (${(error as Error).message})`);
    }
    if (typeof base !== 'object' || base === null || Array.isArray(base)) throw new UsageError(`--config ${options.config}: must hold a JSON object`);
  }
  const config: Record<string, unknown> = { ...base };
  const o = options.overrides;
  for (const key of ['skeleton', 'population', 'generations', 'seed', 'noise', 'episodeSeconds', 'observation'] as const) {
    if (o[key] !== undefined) config[key] = o[key];
  }
  const section = (key: string) => ({ ...((base[key] as Record<string, unknown> | undefined) ?? {}) });
  if (o.optimizer !== undefined) {
    const optimizer = section('optimizer');
    // A different optimiser does not take the other's parameters.
    config.optimizer = optimizer.id === o.optimizer ? { ...optimizer } : { id: o.optimizer };
  }
  if (o.hidden !== undefined) config.network = { ...section('network'), hidden: o.hidden };
  if (o.fitness !== undefined) config.fitness = { ...section('fitness'), preset: o.fitness };
  return config;
}
