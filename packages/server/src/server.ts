import type { AddressInfo } from 'node:net';
import { createServer, type Server } from 'node:http';
import type { Logger } from 'pino';
import type { Settings } from './config/env.js';
import { loadDemoSet, type DemoLoadResult } from './demo/load.js';
import { Checkpointer } from './db/checkpointer.js';
import { migrate } from './db/migrate.js';
import { openDatabase, type Db } from './db/open.js';
import { createApp, type CrowdApp } from './http/app.js';
import { ResimPool } from './resim/pool.js';

export interface RunningServer {
  app: CrowdApp;
  server: Server;
  db: Db;
  pool: ResimPool;
  url: string;
  demo: DemoLoadResult;
  /** Stops accepting connections, lets in-flight requests finish (up to the timeout), then closes the pool and the database. */
  close(): Promise<void>;
}

/** Opens the database, applies migrations, starts the re-simulation pool, loads the demo set into a fresh database, listens. */
export async function startServer(settings: Settings, logger: Logger): Promise<RunningServer> {
  const db = openDatabase(settings.dbFile);
  const applied = migrate(db);
  if (applied.length > 0) logger.info({ migrations: applied, db: settings.dbFile }, 'migrations applied');
  const checkpointer =
    settings.dbFile === ':memory:'
      ? undefined
      : await Checkpointer.start(db, settings.dbFile, 500, (error) => logger.error({ err: error }, 'checkpoint thread failed'));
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
      db,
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
      glitchThreshold: settings.glitchThreshold,
      reliabilityThreshold: settings.reliabilityThreshold,
      refitSeconds: settings.refitSeconds,
      ...(settings.adminToken !== undefined ? { adminToken: settings.adminToken } : {}),
      criticRetrain: settings.criticRetrain,
      logger,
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
        app.locals.services.raters.stop();
        await app.locals.services.criticRetrainer.stop();
        await app.locals.services.writes.idle();
        const { transactions, units } = app.locals.services.writes.stats;
        logger.info({ groupCommit: { transactions, units } }, 'rating writes committed');
        await pool.close();
        await checkpointer?.stop();
        db.close();
      })());
    return { app, server: listening, db, pool, url, demo, close };
  } catch (error) {
    server?.close();
    await createdApp?.locals.services.criticRetrainer.stop();
    await pool.close();
    await checkpointer?.stop();
    db.close();
    throw error;
  }
}
