/**
 * `pnpm crowd:loop --server URL [options]`: the crowd loop (loop.ts) as a
 * command, resumable from its checkpoint (see --help and
 * packages/worker/README.md). Exit codes: 0 done, 2 bad arguments, config
 * or checkpoint, 1 failure (the checkpoint continues it), 130 interrupted
 * by SIGINT or SIGTERM (likewise).
 */
import { parseRedisUrl } from '../queue/protocol.js';
import { QueuePool } from '../queue/queue-pool.js';
import { existsSync, readFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { ConfigError, DEFAULT_NATURALNESS_WEIGHT } from '@crowdanim/core/sim';
import { positiveNumber, UsageError } from '../cli/args.js';
import { CriticInputError } from '../cli/critic-source.js';
import { ApiError, describeServerError } from '../cli/server-api.js';
import { CrowdLoopFileError, loadCrowdLoop, newCrowdLoop, runCrowdLoop, type CompletedRound, type CrowdLoopState, type RoundStart } from './loop.js';

export const LOOP_HELP = `Usage: pnpm crowd:loop --server URL [options]
       pnpm crowd:loop --resume FILE [--workers N] [--admin-token TOKEN]

The crowd loop against a crowd server, round after round: optimise (with the
naturalness term once the server has a critic, seeded from the crowd's best
of the same setup and the previous round's best) -> publish the best distinct
new solutions -> wait for the crowd's votes -> ask for a retraining (with an
admin token) -> take the newest critic -> next round. The checkpoint is
written after every generation and step; --resume continues it without
losing a round or publishing a genome twice.

  --server URL           the crowd server (base URL)
  --config FILE          the ExperimentConfig every round starts from (default: the
                         default config, which walks)
  --population N, --episode-seconds S   override those fields of it
  --rounds N             rounds (default 3)
  --generations N        generations per round (default 40)
  --seed N               round r runs with seed + 1000003 r (default 1)
  --publish-top N        best distinct new solutions published per round (default 8)
  --votes K              votes each should get before the next round (default 3)
  --wait-minutes M       at most this long per round for them (default 30)
  --poll-seconds S       between two looks at the votes (default 2)
  --naturalness-weight W weight of the naturalness term (default ${DEFAULT_NATURALNESS_WEIGHT})
  --crowd-seeds N        compatible top-rated genomes from the server per round
                         (default a quarter of the population)
  --carry N              the previous round's best genomes carried on (default a quarter)
  --min-critic-auc A     a critic whose 5-fold AUC is below A (or unknown, with A > 0)
                         is not used (default 0: the newest, whatever its AUC)
  --critic-from-round R  rounds before R run on fitness alone, whatever critic the
                         server has (default 0: every round takes the newest)
  --seed-sort S          rating (the crowd's best by single votes, the default) or
                         comparison (by the Bradley-Terry score of pair votes)
  --naturalness-full-at M  the critic's score counts in full from M metres on, in
                         proportion below (default: whatever the distance)
  --crowd-scope S        server (the crowd's best of the whole server, the default) or
                         loop (only of this loop's own publications)
  --admin-token TOKEN    POST /api/admin/critic/retrain after each round's votes
                         (default: the CROWDANIM_ADMIN_TOKEN environment variable;
                         without one the server's own retraining is awaited)
  --checkpoint FILE      where the state goes (default crowd-loop.checkpoint.json;
                         refused if it exists: continue it with --resume)
  --resume FILE          continue a checkpoint (its settings; --workers, --queue and
                         --admin-token may be given)
  --workers N            worker threads (default: one per core)
  --queue URL            evaluate on pnpm worker:serve processes through the BullMQ
                         queue on Redis (redis://HOST:PORT) instead of local threads
                         (the same results; may be given with --resume)
  --help                 this text

On a simulated-crowd server (CROWDANIM_SIMULATION=1) a crowd must rate
beside it, e.g. pnpm crowd:simulate --server URL --follow.
Exit codes: 0 done, 2 bad arguments, 1 failure, 130 interrupted (both continue with --resume).`;

const OPTIONS = {
  server: { type: 'string' },
  config: { type: 'string' },
  population: { type: 'string' },
  'episode-seconds': { type: 'string' },
  rounds: { type: 'string' },
  generations: { type: 'string' },
  seed: { type: 'string' },
  'publish-top': { type: 'string' },
  votes: { type: 'string' },
  'wait-minutes': { type: 'string' },
  'poll-seconds': { type: 'string' },
  'naturalness-weight': { type: 'string' },
  'crowd-seeds': { type: 'string' },
  carry: { type: 'string' },
  'crowd-scope': { type: 'string' },
  'seed-sort': { type: 'string' },
  'naturalness-full-at': { type: 'string' },
  'min-critic-auc': { type: 'string' },
  'critic-from-round': { type: 'string' },
  'admin-token': { type: 'string' },
  checkpoint: { type: 'string' },
  resume: { type: 'string' },
  workers: { type: 'string' },
  queue: { type: 'string' },
  help: { type: 'boolean' },
} as const;

function integer(flag: string, text: string, min: number, max = Number.MAX_SAFE_INTEGER): number {
  if (!/^\d+$/.test(text.trim())) throw new UsageError(`--${flag} must be a whole number, got "${text}"`);
  const value = Number(text);
  if (value < min || value > max) throw new UsageError(`--${flag} must be from ${min} to ${max}, got ${value}`);
  return value;
}

function fraction(flag: string, text: string): number {
  const value = Number(text.trim());
  if (text.trim() === '' || !(value >= 0 && value <= 1)) throw new UsageError(`--${flag} must be a number from 0 to 1, got "${text}"`);
  return value;
}

export interface LoopCommand {
  help: boolean;
  state?: CrowdLoopState;
  checkpoint: string;
  workers: number;
  /** Evaluate through the BullMQ queue on this Redis instead of local threads. */
  queue?: string;
  adminToken?: string;
}

/** Parses the command line into a loop to run (new or resumed); UsageError, ConfigError or CrowdLoopFileError on bad input. */
export function parseLoopArgs(argv: string[], env: NodeJS.ProcessEnv = process.env, cwd = env.INIT_CWD ?? process.cwd()): LoopCommand {
  let values: ReturnType<typeof parseArgs<{ options: typeof OPTIONS; strict: true; allowPositionals: false }>>['values'];
  try {
    ({ values } = parseArgs({ args: argv, options: OPTIONS, strict: true, allowPositionals: false }));
  } catch (error) {
    throw new UsageError(`${(error as Error).message} (see --help)`);
  }
  const workers = values.workers === undefined ? availableParallelism() : integer('workers', values.workers, 1, 64);
  let queue: string | undefined;
  if (values.queue !== undefined) {
    try {
      queue = parseRedisUrl(values.queue).href;
    } catch (error) {
      throw new UsageError(`--queue ${(error as Error).message}`);
    }
    if (values.workers !== undefined) throw new UsageError("--workers counts local threads; with --queue the threads are the worker:serve processes' (--concurrency there)");
  }
  const adminToken = values['admin-token'] ?? (env.CROWDANIM_ADMIN_TOKEN?.trim() || undefined);
  if (adminToken !== undefined && !/^\S{16,}$/.test(adminToken)) throw new UsageError('--admin-token (or CROWDANIM_ADMIN_TOKEN) must be at least 16 characters without spaces');
  const command = (state: CrowdLoopState | undefined, checkpoint: string): LoopCommand => ({
    help: false,
    checkpoint,
    workers,
    ...(queue !== undefined ? { queue } : {}),
    ...(state ? { state } : {}),
    ...(adminToken !== undefined ? { adminToken } : {}),
  });
  if (values.help) return { help: true, checkpoint: '', workers };

  if (values.resume !== undefined) {
    const others = Object.keys(values).filter((key) => !['resume', 'workers', 'queue', 'admin-token'].includes(key));
    if (others.length > 0) throw new UsageError(`--resume continues the checkpoint's own loop; drop ${others.map((k) => `--${k}`).join(', ')}`);
    const file = resolve(cwd, values.resume);
    return command(loadCrowdLoop(file), file);
  }

  if (values.server === undefined) throw new UsageError('--server URL is needed (or --resume FILE)');
  let server: string;
  try {
    const url = new URL(values.server);
    if (url.protocol !== 'http:' && url.protocol !== 'https:') throw new Error('not http');
    server = values.server.replace(/\/+$/, '');
  } catch {
    throw new UsageError(`--server must be an http(s) URL such as http://127.0.0.1:3000, got "${values.server}"`);
  }
  let config: Record<string, unknown> = {};
  if (values.config !== undefined) {
    const path = resolve(cwd, values.config);
    let text: string;
    try {
      text = readFileSync(path, 'utf8');
    } catch (error) {
      throw new UsageError(`--config ${values.config}: cannot read the file (${(error as NodeJS.ErrnoException).code ?? (error as Error).message})`);
    }
    try {
      config = JSON.parse(text) as Record<string, unknown>;
    } catch (error) {
      throw new UsageError(`--config ${values.config}: not valid JSON (${(error as Error).message})`);
    }
    if (typeof config !== 'object' || config === null || Array.isArray(config)) throw new UsageError(`--config ${values.config}: must hold a JSON object`);
  }
  if (values.population !== undefined) config = { ...config, population: integer('population', values.population, 1) };
  if (values['episode-seconds'] !== undefined) config = { ...config, episodeSeconds: positiveNumber('episode-seconds', values['episode-seconds']) };
  const scope = values['crowd-scope'] ?? 'server';
  if (scope !== 'server' && scope !== 'loop') throw new UsageError(`--crowd-scope must be server or loop, got "${scope}"`);
  const seedSort = values['seed-sort'] ?? 'rating';
  if (seedSort !== 'rating' && seedSort !== 'comparison') throw new UsageError(`--seed-sort must be rating or comparison, got "${seedSort}"`);
  // The population decides the seeds' defaults; the config's check (newCrowdLoop) names a bad one.
  const population = typeof config.population === 'number' ? config.population : config.version === 1 ? 64 : 32;
  const quarter = Math.max(1, Math.floor(population / 4));
  const checkpoint = resolve(cwd, values.checkpoint ?? 'crowd-loop.checkpoint.json');
  if (existsSync(checkpoint)) throw new UsageError(`--checkpoint ${checkpoint} exists: continue it with --resume ${checkpoint}, or choose another file`);
  const state = newCrowdLoop(
    {
      server,
      rounds: integer('rounds', values.rounds ?? '3', 1, 1000),
      generations: integer('generations', values.generations ?? '40', 1, 100_000),
      seed: integer('seed', values.seed ?? '1', 0, 0xffff_ffff),
      publishTop: integer('publish-top', values['publish-top'] ?? '8', 1, 100),
      votes: integer('votes', values.votes ?? '3', 1, 1000),
      waitMinutes: positiveNumber('wait-minutes', values['wait-minutes'] ?? '30'),
      pollSeconds: positiveNumber('poll-seconds', values['poll-seconds'] ?? '2'),
      naturalnessWeight: positiveNumber('naturalness-weight', values['naturalness-weight'] ?? String(DEFAULT_NATURALNESS_WEIGHT)),
      crowdSeeds: values['crowd-seeds'] === undefined ? quarter : integer('crowd-seeds', values['crowd-seeds'], 0),
      carry: values.carry === undefined ? quarter : integer('carry', values.carry, 0),
      crowdScope: scope,
      minCriticAuc: fraction('min-critic-auc', values['min-critic-auc'] ?? '0'),
      criticFromRound: integer('critic-from-round', values['critic-from-round'] ?? '0', 0, 1000),
      seedSort,
      ...(values['naturalness-full-at'] !== undefined ? { naturalnessFullAt: positiveNumber('naturalness-full-at', values['naturalness-full-at']) } : {}),
    },
    config,
  );
  return command(state, checkpoint);
}

const fixed = (x: number | null | undefined, digits = 3) => (x === null || x === undefined || !Number.isFinite(x) ? 'n/a' : x.toFixed(digits));

export function roundStartLine(start: RoundStart, weight: number): string {
  const critic = start.critic ? `critic-${start.critic.criticId} (AUC ${fixed(start.critic.auc)}), naturalness weight ${weight}` : 'no critic: fitness only';
  const carried = start.carried > 0 ? `, ${start.carried} carried from round ${start.round - 1}` : '';
  return `round ${start.round}${start.resumed ? ' (resumed)' : ''}: ${critic}; seeds: ${start.crowd.text} from the crowd${carried}`;
}

/** A round's crowd figures in one line. */
export function roundEndLine(round: CompletedRound, votes: number): string {
  const accepted = round.published.filter((p) => p.status === 'accepted');
  const ids = accepted.length > 0 ? ` (solutions ${accepted.map((p) => p.id).join(', ')})` : '';
  const v = round.votes;
  const critic = round.criticAfter ? `critic critic-${round.criticAfter.criticId} AUC ${fixed(round.criticAfter.auc)}` : 'no critic';
  const training = round.training ? ` (retraining ${round.training.outcome}${round.training.reason ? `: ${round.training.reason}` : ''})` : '';
  const naturalness = round.naturalness === null ? 'n/a' : `${fixed(round.naturalness)} (critic-${round.naturalnessBy})`;
  return (
    `round ${round.round} done: published ${accepted.length} of ${round.published.length}${ids}, votes ${v.received} (${v.reached} of ${accepted.length} with ${votes}${v.timedOut ? ', timed out' : ''}), ` +
    `${critic}${training}, best distance ${fixed(round.distance, 2)} m, best naturalness ${naturalness}`
  );
}

export async function main(argv: string[]): Promise<number> {
  let command: LoopCommand;
  try {
    command = parseLoopArgs(argv);
  } catch (error) {
    if (error instanceof UsageError || error instanceof ConfigError || error instanceof CrowdLoopFileError) {
      console.error(`crowd:loop: ${error.message}`);
      return 2;
    }
    throw error;
  }
  if (command.help || command.state === undefined) {
    console.log(LOOP_HELP);
    return 0;
  }
  const state = command.state;
  if (state.rounds.length >= state.settings.rounds && state.current === null) {
    console.error(`crowd:loop: all ${state.settings.rounds} rounds of ${command.checkpoint} are done; nothing to do`);
    return 0;
  }
  const controller = new AbortController();
  const onSignal = () => controller.abort();
  process.once('SIGINT', onSignal);
  process.once('SIGTERM', onSignal);
  const s = state.settings;
  console.error(
    `crowd:loop: ${s.server}, rounds ${state.rounds.length}..${s.rounds} of ${s.generations} generations, publish ${s.publishTop}, ${s.votes} votes each, ` +
      `${command.queue ? `queue ${command.queue}` : `${command.workers} workers`}, ${command.adminToken ? 'retraining with the admin token' : 'no admin token (the server retrains by itself)'}; checkpoint ${command.checkpoint}`,
  );
  let queuePool: QueuePool | undefined;
  try {
    if (command.queue !== undefined) queuePool = await QueuePool.connect({ url: command.queue });
    const outcome = await runCrowdLoop(
      state,
      {
        checkpoint: command.checkpoint,
        workers: command.workers,
        ...(queuePool ? { pool: queuePool } : {}),
        ...(command.adminToken ? { adminToken: command.adminToken } : {}),
      },
      {
        signal: controller.signal,
        log: (line) => console.error(line),
        onRoundStart: (start) => console.log(roundStartLine(start, s.naturalnessWeight)),
        onGeneration: (round, stats, rate) =>
          console.log(`round ${round} generation ${stats.generation} best ${stats.best} mean ${stats.mean} std ${stats.std} evals_per_s ${rate.toFixed(1)}`),
        onRoundEnd: (round) => console.log(roundEndLine(round, s.votes)),
      },
    );
    if (outcome.interrupted) {
      const where = outcome.state.current ? `in round ${outcome.state.current.round} (${outcome.state.current.phase})` : `after round ${outcome.state.rounds.length - 1}`;
      console.error(`crowd:loop: interrupted ${where}; checkpoint ${command.checkpoint}; continue with --resume ${command.checkpoint}`);
      return 130;
    }
    const last = outcome.state.rounds.at(-1)!;
    console.error(`crowd:loop: ${outcome.state.rounds.length} rounds done; last best distance ${fixed(last.distance, 2)} m; checkpoint ${command.checkpoint}`);
    return 0;
  } catch (error) {
    const message = error instanceof ApiError ? describeServerError(error) : (error as Error).message;
    if (!(error instanceof ApiError || error instanceof CriticInputError || error instanceof ConfigError)) console.error((error as Error).stack);
    console.error(`crowd:loop: ${message}; continue with --resume ${command.checkpoint}`);
    return 1;
  } finally {
    process.off('SIGINT', onSignal);
    process.off('SIGTERM', onSignal);
    await queuePool?.close();
  }
}

if (import.meta.url === `file://${process.argv[1]}`) {
  main(process.argv.slice(2)).then(
    (code) => process.exit(code),
    (error: unknown) => {
      console.error(`crowd:loop: ${(error as Error).stack ?? String(error)}`);
      process.exit(1);
    },
  );
}
