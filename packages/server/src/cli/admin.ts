import { parseArgs } from 'node:util';
import { z } from 'zod';
import { ApiError } from '../errors.js';
import type { Store } from '../repositories/store.js';
import { computeCritic } from '../critic/train.js';
import { AdminService } from '../services/admin.js';
import { CriticRetrainer } from '../services/critic-retrainer.js';
import { ReliabilityService } from '../services/reliability.js';
import { commandSettings, openCommandStore, UsageError } from './database.js';

export const ADMIN_USAGE = `usage: pnpm crowd:admin <command> [--db FILE|URL]
  gold <solutionId> good|poor|none   mark a gold check (known good or poor), or unmark it
  hide <solutionId> | unhide <solutionId>
  ban <raterId> | unban <raterId>
  refit                              refit the reliability-weighted estimates now
  retrain                            train the naturalness critic now (as the server's
                                     POST /api/admin/critic/retrain; kept only if its AUC
                                     is within 0.05 of the current critic's)
  log [--limit N]                    the newest admin actions
The database is --db (an SQLite file or a postgres:// URL), else CROWDANIM_DB,
else the server's default. Every
action is recorded in the admin log (via "cli"); a running server sees gold and
hidden at once and a ban within 5 seconds.`;

const solutionId = z
  .string()
  .regex(/^[1-9][0-9]{0,14}$/, 'a solution id is a positive integer')
  .transform(Number);
const raterId = z.uuid('a rater id is a UUID (see GET /api/raters/me or the admin log)');

function parse<T>(schema: z.ZodType<T>, value: string | undefined, what: string): T {
  if (value === undefined) throw new UsageError(`${what} is missing\n${ADMIN_USAGE}`);
  const parsed = schema.safeParse(value);
  if (!parsed.success) throw new UsageError(`${what} "${value}": ${parsed.error.issues[0]!.message}`);
  return parsed.data;
}

/**
 * `pnpm crowd:admin`: the admin actions of the HTTP API on the database
 * directly. Returns the exit code: 0, 2 bad arguments, 1 failure (e.g. an
 * unknown solution).
 */
export async function runAdmin(
  argv: readonly string[],
  out: (line: string) => void = console.log,
  err: (line: string) => void = console.error,
  env = process.env,
): Promise<number> {
  let repos: Store | undefined;
  try {
    const { values, positionals } = parseArgs({
      args: [...argv],
      options: { db: { type: 'string' }, limit: { type: 'string' }, help: { type: 'boolean', short: 'h' } },
      allowPositionals: true,
      strict: true,
    });
    if (values.help) {
      out(ADMIN_USAGE);
      return 0;
    }
    const [command, target, label, ...extra] = positionals;
    if (command === undefined) throw new UsageError(`a command is missing\n${ADMIN_USAGE}`);
    const arity: Record<string, number> = { gold: 3, hide: 2, unhide: 2, ban: 2, unban: 2, refit: 1, retrain: 1, log: 1 };
    const wanted = arity[command];
    if (wanted === undefined) throw new UsageError(`unknown command "${command}"\n${ADMIN_USAGE}`);
    if (positionals.length > wanted || extra.length > 0) throw new UsageError(`${command}: too many arguments\n${ADMIN_USAGE}`);
    const limit = values.limit === undefined ? 50 : parse(z.string().regex(/^[1-9][0-9]{0,3}$/, 'a whole number from 1').transform(Number), values.limit, '--limit');

    // Check every argument before touching the database.
    const action = (() => {
      switch (command) {
        case 'gold': {
          const id = parse(solutionId, target, 'the solution id');
          const goldLabel = parse(z.enum(['good', 'poor', 'none'], 'the class is good, poor or none'), label, 'the class');
          return (admin: AdminService) => admin.setGold(id, goldLabel === 'none' ? null : goldLabel, 'cli');
        }
        case 'hide':
        case 'unhide': {
          const id = parse(solutionId, target, 'the solution id');
          return (admin: AdminService) => admin.setHidden(id, command === 'hide', 'cli');
        }
        case 'ban':
        case 'unban': {
          const id = parse(raterId, target, 'the rater id');
          return (admin: AdminService) => admin.setBanned(id, command === 'ban', 'cli');
        }
        default:
          return undefined;
      }
    })();

    repos = await openCommandStore(values.db, env);
    // The same threshold as the server's (CROWDANIM_RELIABILITY_THRESHOLD).
    const reliability = new ReliabilityService(repos, { threshold: commandSettings(values.db, env).reliabilityThreshold, refitMs: 0 });
    const admin = new AdminService(repos, reliability, Date.now);
    if (action) {
      const entry = await action(admin);
      out(`${entry.action} ${entry.target}${Object.keys(entry.detail).length > 0 ? ` ${JSON.stringify(entry.detail)}` : ''} (admin log ${entry.id})`);
      await reliability.refit();
    } else if (command === 'retrain') {
      // This process is the command's own: the training runs in it, not on a server's thread.
      const settings = commandSettings(values.db, env).criticRetrain;
      const retrainer = new CriticRetrainer(repos, { compute: computeCritic, close: () => Promise.resolve() }, { ...settings, checkSeconds: 0 }, Date.now);
      const training = await retrainer.retrain('admin', 'cli');
      const metrics = training.auc === null ? '' : ` (AUC ${training.auc.toFixed(3)}, accuracy ${training.accuracy?.toFixed(3)}, ${training.solutions} solutions, ${training.ratings} ratings)`;
      if (training.outcome === 'accepted') out(`retrain: critic ${training.criticId} is the newest${metrics} (training ${training.id})`);
      else {
        err(`crowd:admin: retrain ${training.outcome}: ${training.reason}${metrics} (training ${training.id})`);
        return 1;
      }
    } else if (command === 'refit') {
      const summary = await reliability.refit();
      out(`refit: ${summary.votes} votes, ${summary.raters} raters, ${summary.solutions} solutions (${summary.goldSolutions} gold), ${summary.downWeighted} raters down-weighted, ${summary.iterations} EM iterations, ${summary.ms.toFixed(1)} ms`);
    } else {
      for (const entry of await admin.log(limit)) out(`${entry.at}  ${entry.via.padEnd(3)}  ${entry.action.padEnd(6)}  ${entry.target}  ${JSON.stringify(entry.detail)}`);
    }
    return 0;
  } catch (error) {
    if (error instanceof UsageError || (error instanceof TypeError && 'code' in error && String(error.code).startsWith('ERR_PARSE_ARGS'))) {
      err(`crowd:admin: ${error.message}`);
      return 2;
    }
    err(`crowd:admin: ${error instanceof ApiError ? error.message : (error as Error).message}`);
    return 1;
  } finally {
    await repos?.close();
  }
}
