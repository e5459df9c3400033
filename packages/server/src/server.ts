import type { AddressInfo } from 'node:net';
import { createServer, type Server } from 'node:http';
import type { Logger } from 'pino';
import type { Settings } from './config/env.js';
import { loadDemoSet, type DemoLoadResult } from './demo/load.js';
import { Checkpointer } from './db/checkpointer.js';
import { isPostgresUrl, redactUrl } from './db/engine.js';
import { migrate } from './db/migrate.js';
import { openDatabase, type Db } from './db/open.js';
import { openPgPool } from './db/pg/open.js';
import { PgStore } from './repositories/pg/store.js';
import type { Store } from './repositories/store.js';
import { createApp, type AppOptions, type CrowdApp } from './http/app.js';
import { ResimPool } from './resim/pool.js';
import { RedisRateLimiter } from './http/redis-rate-limit.js';
import { Redis } from 'ioredis';

export interface RunningServer {
  app: CrowdApp;
  server: Server;
  /** The SQLite database (undefined on PostgreSQL). */
  db: Db | undefined;
  store: Store;
  pool: ResimPool;
  url: string;
  demo: DemoLoadResult;
  /** Stops accepting connections, lets in-flight requests finish (up to the timeout), then closes the pool and the database. */
  close(): Promise<void>;
}

/** The database: an SQLite file with its checkpoint thread, or a PostgreSQL pool; migrated either way. */
async function openStore(settings: Settings, logger: Logger): Promise<{ db: Db | undefined; store: Store | undefined; checkpointer: Checkpointer | undefined }> {
  if (isPostgresUrl(settings.dbFile)) {
    const { pool, applied } = await openPgPool(settings.dbFile, (error) => logger.warn({ err: error }, 'a PostgreSQL connection broke; the next query opens another'));
    if (applied.length > 0) logger.info({ migrations: applied, db: redactUrl(settings.dbFile) }, 'migrations applied');
    return { db: undefined, store: new PgStore(pool), checkpointer: undefined };
  }
  const db = openDatabase(settings.dbFile);
  const applied = migrate(db);
  if (applied.length > 0) logger.info({ migrations: applied, db: settings.dbFile }, 'migrations applied');
  const checkpointer =
    settings.dbFile === ':memory:'
      ? undefined
      : await Checkpointer.start(db, settings.dbFile, 500, (error) => logger.error({ err: error }, 'checkpoint thread failed'));
  return { db, store: undefined, checkpointer };
}

/** A Redis client for the shared rate limits, once it answers (a bad URL or an unreachable server fails the start). */
async function connectRedis(url: string): Promise<Redis> {
  // A request fails at once while Redis is away (no queue of commands waiting for it), and is answered 500.
  const client = new Redis(url, { lazyConnect: true, enableOfflineQueue: false, maxRetriesPerRequest: 1 });
  try {
    await client.connect();
    await client.ping();
    return client;
  } catch (error) {
    client.disconnect();
    throw new Error(`CROWDANIM_REDIS_URL: cannot reach ${redactUrl(url)}: ${(error as Error).message}`);
  }
}

/** Opens the database, applies migrations, starts the re-simulation pool, loads the demo set into a fresh database, listens. */
export async function startServer(settings: Settings, logger: Logger, extra: Partial<AppOptions> = {}): Promise<RunningServer> {
  const { db, store: pgStore, checkpointer } = await openStore(settings, logger);
  const redis = settings.redisUrl === undefined ? undefined : await connectRedis(settings.redisUrl);
  const closeDatabase = async () => {
    if (pgStore) await pgStore.close();
    else db?.close();
    await redis?.quit();
  };
  const pool = new ResimPool({
    size: settings.resim.workers,
    timeoutMs: settings.resim.timeoutMs,
    maxQueue: settings.resim.maxQueue,
    warmup: 8,
    onWorkerError: (error) => logger.error({ err: error }, 're-simulation worker error'),
  });
  let server: Server | undefined;
  let createdApp: CrowdApp | undefined;
  try {
    const app = createApp({
      ...(pgStore ? { store: pgStore } : { db }),
      resim: pool,
      targetVotes: settings.targetVotes,
      leaseSeconds: settings.leaseSeconds,
      assignment: settings.assignment,
      rateLimits: settings.rateLimits,
      bodyLimitBytes: settings.bodyLimitBytes,
      corsOrigins: settings.corsOrigins,
      trustProxy: settings.trustProxy,
      clientDir: settings.clientDir,
      simulation: settings.simulation,
      goldRate: settings.goldRate,
      pairShare: settings.pairShare,
      glitchThreshold: settings.glitchThreshold,
      reliabilityThreshold: settings.reliabilityThreshold,
      refitSeconds: settings.refitSeconds,
      ...(settings.adminToken !== undefined ? { adminToken: settings.adminToken } : {}),
      criticRetrain: settings.criticRetrain,
      logger,
      ...(redis ? { rateLimitStore: (name: string, limit: number, windowMs: number) => new RedisRateLimiter(redis, name, limit, windowMs) } : {}),
      ...extra,
    });
    createdApp = app;
    await app.locals.services.ready();
    await pool.ready();
    const demo = settings.loadDemo
      ? await loadDemoSet(app.locals.repos, app.locals.services.solutions, logger)
      : { ran: false, loaded: 0, skipped: [] };

    const listening = createServer(app);
    server = listening;
    listening.keepAliveTimeout = 5_000;
    listening.headersTimeout = 10_000;
    listening.requestTimeout = 60_000;
    await new Promise<void>((resolve, reject) => {
      listening.once('error', reject);
      listening.listen(settings.port, settings.host, () => {
        listening.off('error', reject);
        resolve();
      });
    });
    const address = listening.address() as AddressInfo;
    const host = address.family === 'IPv6' ? `[${address.address}]` : address.address;
    const url = `http://${host}:${address.port}`;

    let closing: Promise<void> | undefined;
    const close = () =>
      (closing ??= (async () => {
        await new Promise<void>((resolve) => {
          const timer = setTimeout(() => {
            logger.warn('shutdown timeout: closing the remaining connections');
            listening.closeAllConnections();
          }, settings.shutdownTimeoutMs);
          timer.unref();
          listening.close(() => {
            clearTimeout(timer);
            resolve();
          });
          listening.closeIdleConnections();
        });
        app.locals.services.reliability.stop();
        app.locals.services.comparisons.stop();
        app.locals.services.raters.stop();
        await app.locals.services.criticRetrainer.stop();
        await app.locals.services.writes.idle();
        const { transactions, units } = app.locals.services.writes.stats;
        logger.info({ groupCommit: { transactions, units } }, 'rating writes committed');
        await pool.close();
        await checkpointer?.stop();
        await closeDatabase();
      })());
    return { app, server: listening, db, store: app.locals.repos, pool, url, demo, close };
  } catch (error) {
    server?.close();
    await createdApp?.locals.services.criticRetrainer.stop();
    await pool.close();
    await checkpointer?.stop();
    await closeDatabase();
    throw error;
  }
}
