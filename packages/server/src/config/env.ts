import { isPostgresUrl } from '../db/engine.js';
import { isAbsolute, resolve } from 'node:path';
import { z } from 'zod';
import { DEFAULT_CLIENT_DIR, DEFAULT_DB_FILE } from './paths.js';

/**
 * The server's settings, from the environment and the command line. Every
 * variable is documented in packages/server/README.md; bad values are
 * reported together, naming each variable, and main.ts exits with code 2.
 */
export class SettingsError extends Error {
  override readonly name = 'SettingsError';
}

/**
 * Half of a pair-capable client's tasks are pairs: pairs carry information
 * when every clip is bad (or every one good), single votes give the
 * absolute scale (natural or not) that comparisons lack, and the critic
 * learns from both in one model.
 */
export const DEFAULT_PAIR_SHARE = 0.5;

const int = (min: number, max: number) =>
  z
    .string()
    .trim()
    .regex(/^-?\d+$/, 'must be a whole number')
    .transform(Number)
    .pipe(z.int().min(min, `must be at least ${min}`).max(max, `must be at most ${max}`));

const flag = z
  .string()
  .trim()
  .toLowerCase()
  .pipe(z.enum(['1', '0', 'true', 'false', 'yes', 'no', 'on', 'off'], 'must be 1 or 0 (or true/false)'))
  .transform((v) => ['1', 'true', 'yes', 'on'].includes(v));

const fraction = z
  .string()
  .trim()
  .regex(/^(0(\.\d+)?|1(\.0+)?|\.\d+)$/, 'must be a number from 0 to 1, e.g. 0.1')
  .transform(Number);

const LOG_LEVELS = ['fatal', 'error', 'warn', 'info', 'debug', 'trace', 'silent'] as const;

const envSchema = z.object({
  PORT: int(0, 65535).default(3000),
  HOST: z.string().trim().min(1, 'must not be empty').default('127.0.0.1'),
  CROWDANIM_DB: z.string().trim().min(1, 'must not be empty').optional(),
  CROWDANIM_REDIS_URL: z
    .string()
    .trim()
    .regex(/^rediss?:\/\/\S+$/, 'must be a redis:// (or rediss://) URL')
    .optional(),
  CROWDANIM_TARGET_VOTES: int(1, 1000).default(10),
  CROWDANIM_LEASE_S: int(1, 86_400).default(600),
  CROWDANIM_ASSIGNMENT: z.enum(['fewest', 'active'], 'must be "fewest" or "active"').default('fewest'),
  CROWDANIM_RATE_WINDOW_S: int(1, 86_400).default(60),
  CROWDANIM_RATE_IP: int(0, 10_000_000).default(1200),
  CROWDANIM_RATE_RATER: int(0, 10_000_000).default(600),
  CROWDANIM_RATE_RATER_CREATION: int(0, 10_000_000).default(30),
  CROWDANIM_RATE_UPLOAD: int(0, 10_000_000).default(60),
  CROWDANIM_BODY_LIMIT_KB: int(1, 1_048_576).default(3072),
  CROWDANIM_RESIM_WORKERS: int(1, 16).default(1),
  CROWDANIM_RESIM_TIMEOUT_MS: int(100, 600_000).default(10_000),
  CROWDANIM_RESIM_QUEUE: int(1, 10_000).default(32),
  CROWDANIM_CORS_ORIGINS: z.string().trim().default(''),
  CROWDANIM_TRUST_PROXY: z.string().trim().default(''),
  CROWDANIM_CLIENT_DIR: z.string().trim().min(1, 'must not be empty').optional(),
  CROWDANIM_DEMO: flag.default(true),
  CROWDANIM_SIMULATION: flag.default(false),
  CROWDANIM_LOG_LEVEL: z.enum(LOG_LEVELS, `must be one of ${LOG_LEVELS.join(', ')}`).optional(),
  CROWDANIM_SHUTDOWN_TIMEOUT_MS: int(0, 600_000).default(10_000),
  CROWDANIM_GOLD_RATE: fraction.default(0.1),
  CROWDANIM_PAIR_SHARE: fraction.default(DEFAULT_PAIR_SHARE),
  CROWDANIM_GLITCH_FLAGS: int(1, 1000).default(3),
  CROWDANIM_RELIABILITY_THRESHOLD: fraction.default(0.6),
  CROWDANIM_REFIT_S: int(0, 86_400).default(30),
  CROWDANIM_CRITIC_RETRAIN_RATINGS: int(0, 10_000_000).default(200),
  CROWDANIM_CRITIC_RETRAIN_MIN_S: int(0, 86_400).default(60),
  // core's trainCritic needs 8 samples for its 5-fold held-out metrics.
  CROWDANIM_CRITIC_MIN_SOLUTIONS: int(8, 10_000_000).default(30),
  CROWDANIM_CRITIC_MIN_VOTES: int(1, 1000).default(3),
  CROWDANIM_ADMIN_TOKEN: z.string().trim().min(16, 'must have at least 16 characters (use a long random string)').regex(/^\S+$/, 'must not contain spaces').optional(),
});

export type LogLevel = (typeof LOG_LEVELS)[number];

export interface RateLimits {
  windowMs: number;
  /** Requests to /api per client IP per window (0: no limit). */
  perIp: number;
  /** Authenticated requests per rater per window. */
  perRater: number;
  /** POST /api/raters per client IP per window. */
  raterCreation: number;
  /** POST /api/solutions per rater per window. */
  upload: number;
}

/** A PostgreSQL URL as given; a file path from where the command was started; the default file without either. */
function databaseSetting(value: string | undefined, env: NodeJS.ProcessEnv): string {
  if (value === undefined) return DEFAULT_DB_FILE;
  return isPostgresUrl(value) ? value : userPath(value, env);
}

export interface Settings {
  port: number;
  host: string;
  /** Absolute path of the SQLite file, ":memory:", or a postgres:// (postgresql://) URL: PostgreSQL. */
  dbFile: string;
  /** Where every instance's rate limits live (CROWDANIM_REDIS_URL); undefined: in the database (PostgreSQL) or in this process (SQLite). */
  redisUrl: string | undefined;
  targetVotes: number;
  leaseSeconds: number;
  assignment: 'fewest' | 'active';
  rateLimits: RateLimits;
  bodyLimitBytes: number;
  resim: { workers: number; timeoutMs: number; maxQueue: number };
  /** Allowed CORS origins; empty means CORS off. "*" allows any origin. */
  corsOrigins: string[];
  /** Express's "trust proxy" setting; false unless configured. */
  trustProxy: boolean | number | string;
  clientDir: string;
  loadDemo: boolean;
  /** A simulated-crowd server (CROWDANIM_SIMULATION): only simulated raters, for tests and experiments. */
  simulation: boolean;
  logLevel: LogLevel;
  shutdownTimeoutMs: number;
  /** Share of tasks that are gold checks. */
  goldRate: number;
  /** Share of new tasks that are pairs, for clients that can show them (CROWDANIM_PAIR_SHARE). */
  pairShare: number;
  /** Glitch flags that take a solution out of the gallery's default views. */
  glitchThreshold: number;
  /** Gold accuracy or reliability below which a rater's votes are down-weighted. */
  reliabilityThreshold: number;
  /** Background refit period of the reliability-weighted estimates (0: only on demand). */
  refitSeconds: number;
  /** Enables the admin routes; undefined keeps them off. */
  adminToken: string | undefined;
  /** When the critic retrains by itself: after `everyRatings` new ratings (0: never by itself), once `minSolutions` solutions have `minVotes` votes. */
  criticRetrain: { everyRatings: number; minSolutions: number; minVotes: number; minIntervalSeconds: number };
}

export const USAGE = `usage: pnpm --filter @crowdanim/server start [--db FILE|URL]
  --db FILE   the SQLite database (overrides CROWDANIM_DB; ":memory:" keeps nothing),
              or a postgres://USER:PASSWORD@HOST:PORT/DB URL (PostgreSQL: several instances may share it)
  --help      this text
Environment variables: see packages/server/README.md.`;

export interface Arguments {
  db?: string;
  help: boolean;
}

export function parseArguments(argv: readonly string[]): Arguments {
  const args: Arguments = { help: false };
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i]!;
    if (arg === '--') continue;
    if (arg === '--help' || arg === '-h') args.help = true;
    else if (arg === '--db') {
      const value = argv[++i];
      if (value === undefined || value.startsWith('--')) throw new SettingsError('--db needs a file name');
      args.db = value;
    } else if (arg.startsWith('--db=')) args.db = arg.slice('--db='.length);
    else throw new SettingsError(`unknown argument "${arg}"\n${USAGE}`);
  }
  if (args.db !== undefined && args.db.trim() === '') throw new SettingsError('--db needs a file name');
  return args;
}

/**
 * A relative path given by the user (variable or flag) is taken from the
 * folder the command was started in: pnpm's INIT_CWD when run through pnpm
 * (which changes into the package), else the process's working directory.
 */
function userPath(path: string, env: NodeJS.ProcessEnv): string {
  if (path === ':memory:' || isAbsolute(path)) return path;
  return resolve(env.INIT_CWD ?? process.cwd(), path);
}

function parseTrustProxy(value: string): boolean | number | string {
  if (value === '' || value === 'false') return false;
  if (value === 'true') return true;
  if (/^\d+$/.test(value)) return Number(value);
  return value;
}

export function loadSettings(env: NodeJS.ProcessEnv, argv: readonly string[] = []): Settings {
  const args = parseArguments(argv);
  // Empty variables count as unset, as in most shells' "VAR= cmd".
  const present = Object.fromEntries(Object.entries(env).filter(([, v]) => v !== undefined && v !== ''));
  const parsed = envSchema.safeParse(present);
  if (!parsed.success) {
    const lines = parsed.error.issues.map((issue) => {
      const name = String(issue.path[0] ?? '(environment)');
      return `  ${name}=${JSON.stringify(present[name] ?? '')}: ${issue.message}`;
    });
    throw new SettingsError(`invalid environment:\n${lines.join('\n')}`);
  }
  const e = parsed.data;
  const corsOrigins = e.CROWDANIM_CORS_ORIGINS.split(',')
    .map((o) => o.trim())
    .filter(Boolean);
  for (const origin of corsOrigins) {
    if (origin !== '*' && !/^https?:\/\/[^/\s]+$/.test(origin)) {
      throw new SettingsError(`invalid environment:\n  CROWDANIM_CORS_ORIGINS: "${origin}" is not an origin like https://example.org (or *)`);
    }
  }
  return {
    port: e.PORT,
    host: e.HOST,
    dbFile: databaseSetting(args.db ?? e.CROWDANIM_DB, env),
    redisUrl: e.CROWDANIM_REDIS_URL,
    targetVotes: e.CROWDANIM_TARGET_VOTES,
    leaseSeconds: e.CROWDANIM_LEASE_S,
    assignment: e.CROWDANIM_ASSIGNMENT,
    rateLimits: {
      windowMs: e.CROWDANIM_RATE_WINDOW_S * 1000,
      perIp: e.CROWDANIM_RATE_IP,
      perRater: e.CROWDANIM_RATE_RATER,
      raterCreation: e.CROWDANIM_RATE_RATER_CREATION,
      upload: e.CROWDANIM_RATE_UPLOAD,
    },
    bodyLimitBytes: e.CROWDANIM_BODY_LIMIT_KB * 1024,
    resim: { workers: e.CROWDANIM_RESIM_WORKERS, timeoutMs: e.CROWDANIM_RESIM_TIMEOUT_MS, maxQueue: e.CROWDANIM_RESIM_QUEUE },
    corsOrigins,
    trustProxy: parseTrustProxy(e.CROWDANIM_TRUST_PROXY),
    clientDir: e.CROWDANIM_CLIENT_DIR !== undefined ? userPath(e.CROWDANIM_CLIENT_DIR, env) : DEFAULT_CLIENT_DIR,
    loadDemo: e.CROWDANIM_DEMO,
    simulation: e.CROWDANIM_SIMULATION,
    logLevel: e.CROWDANIM_LOG_LEVEL ?? (env.NODE_ENV === 'test' ? 'silent' : 'info'),
    shutdownTimeoutMs: e.CROWDANIM_SHUTDOWN_TIMEOUT_MS,
    goldRate: e.CROWDANIM_GOLD_RATE,
    pairShare: e.CROWDANIM_PAIR_SHARE,
    glitchThreshold: e.CROWDANIM_GLITCH_FLAGS,
    reliabilityThreshold: e.CROWDANIM_RELIABILITY_THRESHOLD,
    refitSeconds: e.CROWDANIM_REFIT_S,
    adminToken: e.CROWDANIM_ADMIN_TOKEN,
    criticRetrain: {
      everyRatings: e.CROWDANIM_CRITIC_RETRAIN_RATINGS,
      minSolutions: e.CROWDANIM_CRITIC_MIN_SOLUTIONS,
      minVotes: e.CROWDANIM_CRITIC_MIN_VOTES,
      minIntervalSeconds: e.CROWDANIM_CRITIC_RETRAIN_MIN_S,
    },
  };
}
