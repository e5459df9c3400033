import type { IncomingMessage, ServerResponse } from 'node:http';
import { randomUUID } from 'node:crypto';
import { pino, type Logger } from 'pino';
import { pinoHttp } from 'pino-http';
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
 * One log line per request (method, path, status, time), with a request id.
 * Headers are not logged, so tokens never reach the log.
 */
export function requestLogger(logger: Logger) {
  return pinoHttp({
    logger,
    genReqId: (req: IncomingMessage, res: ServerResponse) => {
      const id = randomUUID();
      res.setHeader('X-Request-Id', id);
      return id;
    },
    // Plain serializers of our own (no header maps are built): the request
    // line without its query, and the status.
    wrapSerializers: false,
    serializers: {
      req: (req: IncomingMessage & { id?: unknown }) => ({ id: req.id, method: req.method, url: (req.url ?? '').split('?')[0] }),
      res: (res: ServerResponse) => ({ status: res.statusCode }),
      err: pino.stdSerializers.err,
    },
    customLogLevel: (_req, res, error) => (error || res.statusCode >= 500 ? 'error' : res.statusCode >= 400 ? 'warn' : 'info'),
    // One child logger per request (the request id rides in `req`).
    quietReqLogger: false,
  });
}
