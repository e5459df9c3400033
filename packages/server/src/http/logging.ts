import type { IncomingMessage, ServerResponse } from 'node:http';
import type { RequestHandler } from 'express';
import { randomUUID } from 'node:crypto';
import { pino, type Logger } from 'pino';
import type { LogLevel } from '../config/env.js';

/**
 * The server's logger: JSON lines on stdout, written asynchronously in
 * batches of almost 16 KB (sonic-boom writes at most 16 KiB at once),
 * flushed every second, on errors and at exit, so a request costs no write
 * of its own (about one write per 35 rating round trips).
 */
export function createLogger(level: LogLevel, destination: number | string = 1): Logger {
  if (level === 'silent') return pino({ level: 'silent' });
  const stream = pino.destination({ dest: destination, sync: false, minLength: 16000 });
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
 * and one 'error' listener, both shared functions rather than closures made
 * per request, the line built once from primitives.
 */
export function requestLogger(logger: Logger): RequestHandler {
  return (req, res, next) => {
    const id = randomUUID();
    res.setHeader('X-Request-Id', id);
    (req as IncomingMessage & { id?: string }).id = id;
    (res as ServerResponse & { [PENDING]?: PendingLine })[PENDING] = new PendingLine(logger, id, req.method, req.url);
    res.on('close', onClose);
    res.on('error', onError);
    next();
  };
}

const PENDING = Symbol('crowdanim.requestLog');

/**
 * What the line needs, taken when the request arrives. The listeners are
 * shared functions (no closures per request): they find it on the response.
 */
class PendingLine {
  private readonly start = Date.now();
  private logged = false;

  constructor(
    private readonly logger: Logger,
    private readonly id: string,
    private readonly method: string | undefined,
    private readonly url = '',
  ) {}

  write(status: number, error: unknown): void {
    if (this.logged) return;
    this.logged = true;
    const { url } = this;
    const q = url.indexOf('?');
    const line = { req: { id: this.id, method: this.method, url: q === -1 ? url : url.slice(0, q) }, res: { status }, responseTime: Date.now() - this.start };
    if (error !== undefined || status >= 500) {
      this.logger.error({ ...line, err: error ?? new Error(`failed with status code ${status}`) }, 'request errored');
    } else if (status >= 400) this.logger.warn(line, 'request completed');
    else this.logger.info(line, 'request completed');
  }
}

function onClose(this: ServerResponse & { [PENDING]?: PendingLine }): void {
  this[PENDING]?.write(this.statusCode, undefined);
}

function onError(this: ServerResponse & { [PENDING]?: PendingLine }, error: unknown): void {
  this[PENDING]?.write(this.statusCode, error);
}
