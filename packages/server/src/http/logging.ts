import type { IncomingMessage } from 'node:http';
import type { RequestHandler } from 'express';
import { randomUUID } from 'node:crypto';
import { pino, type Logger } from 'pino';
import type { LogLevel } from '../config/env.js';

/**
 * The server's logger: JSON lines on stdout, written asynchronously in
 * batches of at least 4 KB (flushed every second, on errors and at exit),
 * so a request costs no write of its own.
 */
export function createLogger(level: LogLevel, destination: number | string = 1): Logger {
  if (level === 'silent') return pino({ level: 'silent' });
  const stream = pino.destination({ dest: destination, sync: false, minLength: 4096 });
  const logger = pino({ level, base: { service: 'crowdanim-server' } }, stream);
  setInterval(() => logger.flush(), 1000).unref();
  return logger;
}

/**
 * One log line per request (method, path, status, time), with a request id:
 * `{"req":{"id","method","url"},"res":{"status"},"responseTime","msg":"request completed"}`
 * at info, warn for 4xx, error ("request errored", with `err`) for 5xx or a
 * failed response. Headers are not logged, so tokens never reach the log;
 * the query string is dropped.
 *
 * A middleware of our own rather than pino-http: no child logger per
 * request (whose bindings pino serialises up front), one 'close' listener
 * (a response emits it after 'finish', or alone when the client went away)
 * and one 'error' listener, the line built once from primitives.
 */
export function requestLogger(logger: Logger): RequestHandler {
  return (req, res, next) => {
    const start = Date.now();
    const id = randomUUID();
    res.setHeader('X-Request-Id', id);
    (req as IncomingMessage & { id?: string }).id = id;
    const { method, url = '' } = req;
    let logged = false;
    const log = (error?: unknown) => {
      if (logged) return;
      logged = true;
      const status = res.statusCode;
      const q = url.indexOf('?');
      const line = { req: { id, method, url: q === -1 ? url : url.slice(0, q) }, res: { status }, responseTime: Date.now() - start };
      if (error !== undefined || status >= 500) {
        logger.error({ ...line, err: error ?? new Error(`failed with status code ${status}`) }, 'request errored');
      } else if (status >= 400) logger.warn(line, 'request completed');
      else logger.info(line, 'request completed');
    };
    res.on('close', () => log());
    res.on('error', log);
    next();
  };
}
