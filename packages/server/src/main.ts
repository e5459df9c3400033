/**
 * The crowd server's command: `node --import tsx src/main.ts [--db FILE]`
 * (`pnpm start` at the repository root). Settings come from the environment
 * (packages/server/README.md); bad settings exit with code 2.
 */
import { loadSettings, SettingsError, USAGE } from './config/env.js';
import { redactUrl } from './db/engine.js';
import { createLogger } from './http/logging.js';
import { startServer } from './server.js';

let settings;
try {
  settings = loadSettings(process.env, process.argv.slice(2));
} catch (error) {
  if (error instanceof SettingsError) {
    process.stderr.write(`crowdanim server: ${error.message}\n`);
    process.exit(2);
  }
  throw error;
}
if (process.argv.includes('--help') || process.argv.includes('-h')) {
  process.stdout.write(`${USAGE}\n`);
  process.exit(0);
}

const logger = createLogger(settings.logLevel);
let running: Awaited<ReturnType<typeof startServer>>;
try {
  running = await startServer(settings, logger);
} catch (error) {
  logger.fatal({ err: error }, 'the server could not start');
  logger.flush();
  process.stderr.write(`crowdanim server: could not start: ${error instanceof Error ? error.message : String(error)}\n`);
  process.exit(1);
}

logger.info({ url: running.url, db: redactUrl(settings.dbFile), demoLoaded: running.demo.loaded, assignment: settings.assignment }, 'listening');
process.stdout.write(`crowdanim server listening on ${running.url} (database ${redactUrl(settings.dbFile)})\n`);

let stopping = false;
for (const signal of ['SIGTERM', 'SIGINT'] as const) {
  process.on(signal, () => {
    if (stopping) {
      process.stderr.write(`crowdanim server: second ${signal}, exiting now\n`);
      process.exit(1);
    }
    stopping = true;
    logger.info({ signal }, 'shutting down: finishing in-flight requests');
    running.close().then(
      () => {
        logger.info('stopped');
        logger.flush();
        process.stdout.write('crowdanim server stopped\n');
        process.exitCode = 0;
        // Everything is closed; should a stray handle remain, do not hang.
        setTimeout(() => process.exit(0), 2000).unref();
      },
      (error: unknown) => {
        logger.error({ err: error }, 'shutdown failed');
        logger.flush();
        process.exit(1);
      },
    );
  });
}
