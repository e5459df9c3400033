import type { ErrorRequestHandler, RequestHandler } from 'express';
import type { Logger } from 'pino';
import { isDatabaseUnavailable } from '../db/pg/pool.js';
import { ApiError } from '../errors.js';

/** Seconds a client waits before asking again while the database is out of reach (a restart takes a few). */
const DATABASE_RETRY_S = 2;

/** What body-parser's error types mean to a client. */
const BODY_ERRORS: Record<string, { status: number; code: string; message: string }> = {
  'entity.parse.failed': { status: 400, code: 'invalid_json', message: 'the request body is not valid JSON' },
  'entity.too.large': { status: 413, code: 'payload_too_large', message: 'the request body is larger than the server accepts' },
  'request.size.invalid': { status: 400, code: 'invalid_request', message: 'the request body is shorter or longer than its Content-Length' },
  'request.aborted': { status: 400, code: 'invalid_request', message: 'the request was aborted' },
  'encoding.unsupported': { status: 415, code: 'unsupported_media_type', message: 'unsupported content encoding' },
  'charset.unsupported': { status: 415, code: 'unsupported_media_type', message: 'unsupported charset (use UTF-8)' },
};

function send(res: Parameters<ErrorRequestHandler>[2], status: number, code: string, message: string): void {
  res.status(status).json({ error: { code, message } });
}

/**
 * The one error middleware: `{ error: { code, message } }` with the
 * contract's status. Unexpected errors are logged and answered with a plain
 * 500 `internal`: no stack trace, no SQL.
 */
export function errorHandler(logger: Logger): ErrorRequestHandler {
  return (error: unknown, req, res, next) => {
    if (res.headersSent) {
      logger.error({ err: error, url: req.originalUrl }, 'error after the response started');
      next(error);
      return;
    }
    if (error instanceof ApiError) {
      for (const [name, value] of Object.entries(error.headers)) res.setHeader(name, value);
      send(res, error.status, error.code, error.message);
      return;
    }
    if (isDatabaseUnavailable(error)) {
      logger.warn({ err: error, method: req.method, url: req.originalUrl }, 'database unavailable');
      res.setHeader('Retry-After', String(DATABASE_RETRY_S));
      send(res, 503, 'database_unavailable', `the database cannot be reached right now; retry in ${DATABASE_RETRY_S} s`);
      return;
    }
    const type = typeof error === 'object' && error !== null && 'type' in error ? String((error as { type: unknown }).type) : '';
    const known = BODY_ERRORS[type];
    if (known) {
      send(res, known.status, known.code, known.message);
      return;
    }
    logger.error({ err: error, method: req.method, url: req.originalUrl }, 'unexpected error');
    send(res, 500, 'internal', 'internal server error');
  };
}

/** Any /api path no route matched. */
export const apiNotFound: RequestHandler = (req, _res, next) => {
  next(new ApiError(404, 'not_found', `no such endpoint: ${req.method} ${req.originalUrl.split('?')[0]}`));
};
