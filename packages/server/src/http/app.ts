import { DEFAULT_PAIR_SHARE } from '../config/env.js';
import express, { type Express } from 'express';
import type { Logger } from 'pino';
import { DEFAULT_CLIENT_DIR } from '../config/paths.js';
import type { Db } from '../db/open.js';
import { migrate } from '../db/migrate.js';
import { SqliteStore } from '../repositories/sqlite-store.js';
import type { Store } from '../repositories/store.js';
import { ThreadCriticComputer, type CriticComputer } from '../critic/thread-trainer.js';
import { ResimFailedError } from '../resim/errors.js';
import { DEFAULT_MIN_INTERVAL_S, type CriticRetrainSettings } from '../services/critic-retrainer.js';
import { apiRouter, type ApiLimiters } from '../routes/api.js';
import type { AssignmentPolicyId } from '../services/rating-loop/index.js';
import { createServices, type Services } from '../services/index.js';
import type { Resimulator } from '../services/solutions.js';
import { clientRouter } from './client.js';
import { solutionPageMeta } from './page-meta.js';
import { errorHandler } from './errors.js';
import { createLogger, requestLogger } from './logging.js';
import { PgRateLimiter } from './pg-rate-limit.js';
import { clientIpResolver, RateLimiter, type Limiter } from './rate-limit.js';
import { PgStore } from '../repositories/pg/store.js';
import { cors, securityHeaders } from './security.js';

export interface RateLimitSettings {
  windowMs: number;
  perIp: number;
  perRater: number;
  raterCreation: number;
  upload: number;
}

export interface AppOptions {
  /** An open SQLite database; createApp applies the migrations it lacks. Either this or `store`. */
  db?: Db;
  /** A migrated store of either engine (startServer opens PostgreSQL's: its migrations are async). */
  store?: Store;
  /** Re-simulates uploads (main.ts passes its worker pool). Without one, uploads answer 503. */
  resim?: Resimulator;
  targetVotes?: number;
  leaseSeconds?: number;
  assignment?: AssignmentPolicyId;
  rateLimits?: Partial<RateLimitSettings>;
  bodyLimitBytes?: number;
  corsOrigins?: readonly string[];
  trustProxy?: boolean | number | string;
  /** The built client's folder (default packages/client/dist). */
  clientDir?: string;
  /** Default: silent when NODE_ENV is test, else info on stdout. */
  logger?: Logger;
  /** A simulated-crowd server: POST /api/raters creates only simulated raters (default false). */
  simulation?: boolean;
  /** The clock (ms since the epoch); tests move it to expire leases. */
  now?: () => number;
  /** Share of tasks that are gold checks, 0..1 (default 0.1). */
  goldRate?: number;
  /** Share of new tasks that are pairs for clients that can show them (`pairs=1`), 0..1 (default DEFAULT_PAIR_SHARE). */
  pairShare?: number;
  /** Glitch flags that take a solution out of the gallery's default views (default 3). */
  glitchThreshold?: number;
  /** Gold accuracy or reliability below which a rater's votes are down-weighted (default 0.6). */
  reliabilityThreshold?: number;
  /** Background refit period of the weighted estimates in seconds; 0 (the default here) refits only on demand. */
  refitSeconds?: number;
  /** Enables the /api/admin routes. */
  adminToken?: string;
  /** When the critic retrains by itself (defaults DEFAULT_CRITIC_RETRAIN). */
  criticRetrain?: Partial<CriticRetrainSettings>;
  /** Trains critics (default: a worker thread per training). */
  criticComputer?: CriticComputer;
  /** Shared rate-limit buckets other than the database's (Redis, CROWDANIM_REDIS_URL): a limiter per name. */
  rateLimitStore?: (name: string, limit: number, windowMs: number, now: () => number) => Limiter;
}

/** CROWDANIM_CRITIC_RETRAIN_RATINGS, _MIN_SOLUTIONS and _MIN_VOTES defaults, and a look at the database every 30 s for ratings stored by another process. */
export const DEFAULT_CRITIC_RETRAIN: CriticRetrainSettings = { everyRatings: 200, minSolutions: 30, minVotes: 3, checkSeconds: 30, minIntervalSeconds: DEFAULT_MIN_INTERVAL_S };

export const DEFAULT_RATE_LIMITS: RateLimitSettings = { windowMs: 60_000, perIp: 1200, perRater: 600, raterCreation: 30, upload: 60 };
export const DEFAULT_BODY_LIMIT_BYTES = 3072 * 1024;

export interface CrowdApp extends Express {
  locals: Express['locals'] & { services: Services; repos: Store; logger: Logger };
}

const noResim: Resimulator = {
  run: () => Promise.reject(new ResimFailedError('this server was started without re-simulation workers')),
};

function sqliteStore(db: Db | undefined): SqliteStore {
  if (!db) throw new Error('createApp needs a database (db) or a store');
  migrate(db);
  return new SqliteStore(db);
}

/**
 * The crowd server as an Express app, without listening: security headers,
 * request logs, the /api routes, the built client, one error middleware.
 */
export function createApp(options: AppOptions): CrowdApp {
  const now = options.now ?? Date.now;
  const logger = options.logger ?? createLogger(process.env.NODE_ENV === 'test' ? 'silent' : 'info');
  const repos = options.store ?? sqliteStore(options.db);
  const services = createServices(
    repos,
    options.resim ?? noResim,
    options.criticComputer ?? new ThreadCriticComputer(),
    {
      targetVotes: options.targetVotes ?? 10,
      leaseSeconds: options.leaseSeconds ?? 600,
      assignment: options.assignment ?? 'fewest',
      simulation: options.simulation ?? false,
      goldRate: options.goldRate ?? 0.1,
      pairShare: options.pairShare ?? DEFAULT_PAIR_SHARE,
      glitchThreshold: options.glitchThreshold ?? 3,
      reliabilityThreshold: options.reliabilityThreshold ?? 0.6,
      refitSeconds: options.refitSeconds ?? 0,
      criticRetrain: { ...DEFAULT_CRITIC_RETRAIN, ...options.criticRetrain },
    },
    now,
    logger,
  );
  // A failed first read is logged here; whoever awaits services.ready() (startServer, the tests) sees it too.
  services.start().catch((error: unknown) => logger.error({ err: error }, 'the services could not start'));
  const rates = { ...DEFAULT_RATE_LIMITS, ...options.rateLimits };
  // Every instance on one PostgreSQL database draws from the same buckets (in it, or in Redis); an SQLite server has them in memory.
  const limiter = (name: keyof ApiLimiters, limit: number): Limiter =>
    options.rateLimitStore?.(name, limit, rates.windowMs, now) ??
    (repos instanceof PgStore ? new PgRateLimiter(repos.pool, name, limit, rates.windowMs, now) : new RateLimiter(limit, rates.windowMs, now));
  const limiters: ApiLimiters = {
    perIp: limiter('perIp', rates.perIp),
    perRater: limiter('perRater', rates.perRater),
    raterCreation: limiter('raterCreation', rates.raterCreation),
    upload: limiter('upload', rates.upload),
  };

  const app = express() as CrowdApp;
  app.disable('x-powered-by');
  app.set('trust proxy', options.trustProxy ?? false);
  app.set('etag', false);
  app.locals.services = services;
  app.locals.repos = repos;
  app.locals.logger = logger;

  app.use(requestLogger(logger));
  app.use(securityHeaders());
  if (options.corsOrigins && options.corsOrigins.length > 0) app.use('/api', cors(options.corsOrigins));
  app.use(
    '/api',
    apiRouter({
      services,
      limiters,
      bodyLimitBytes: options.bodyLimitBytes ?? DEFAULT_BODY_LIMIT_BYTES,
      clientIp: clientIpResolver(options.trustProxy ?? false),
      adminToken: options.adminToken,
    }),
  );
  app.use(clientRouter(options.clientDir ?? DEFAULT_CLIENT_DIR, { headFor: (path, origin) => solutionPageMeta(services.solutions, path, origin) }));
  app.use(errorHandler(logger));
  return app;
}
