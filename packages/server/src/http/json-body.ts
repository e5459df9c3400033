import express, { type NextFunction, type Request, type RequestHandler } from 'express';

/** Content-Type values the fast path reads itself (compared lower-cased); anything else goes to express.json. */
const PLAIN_JSON = new Set(['application/json', 'application/json; charset=utf-8', 'application/json;charset=utf-8']);
const DIGITS = /^[0-9]{1,9}$/;
const FIRST_NON_WHITESPACE = /^[\x20\x09\x0a\x0d]*([^\x20\x09\x0a\x0d]?)/;

/** An error shaped like body-parser's (errors.ts answers by `type`). */
function bodyError(status: number, message: string, type: string, extra: Record<string, unknown> = {}): Error {
  return Object.assign(status === 400 && type === 'entity.parse.failed' ? new SyntaxError(message) : new Error(message), {
    status,
    statusCode: status,
    expose: true,
    type,
    ...extra,
  });
}

/**
 * express.json({ limit, strict: true }) with a fast path for the small,
 * plain JSON bodies of the rating loop (a vote is `{"value":1}`): an
 * uncompressed UTF-8 application/json body with a Content-Length of at most
 * `fastMaxBytes` is read and parsed here, with body-parser's semantics (a
 * UTF-8 BOM is dropped, strict: the body must be an object or an array,
 * 400 `entity.parse.failed` otherwise, 400 `request.aborted` when the
 * client goes away). Everything else (no or another content type or
 * charset, a content encoding, chunked or larger bodies, an empty body) is
 * express.json's, unchanged.
 */
export function jsonBody(limitBytes: number, fastMaxBytes = 4096): RequestHandler {
  const slow = express.json({ limit: limitBytes, strict: true });
  const fastMax = Math.min(fastMaxBytes, limitBytes);
  return (req, res, next) => {
    const headers = req.headers;
    const type = headers['content-type'];
    const lengthHeader = headers['content-length'];
    if (
      type === undefined ||
      lengthHeader === undefined ||
      headers['content-encoding'] !== undefined ||
      headers['transfer-encoding'] !== undefined ||
      req.complete ||
      !DIGITS.test(lengthHeader) ||
      !(type === 'application/json' || PLAIN_JSON.has(type.toLowerCase()))
    ) {
      slow(req, res, next);
      return;
    }
    const length = Number(lengthHeader);
    if (length === 0 || length > fastMax) {
      slow(req, res, next);
      return;
    }
    if (!Object.hasOwn(req, 'body')) req.body = undefined;
    (req as Reading['req'])[READING] = new Reading(req, next, length);
    req.on('data', onData);
    req.on('end', onEnd);
    req.on('aborted', onAborted);
    req.on('close', onAborted);
    req.on('error', onError);
  };
}

const READING = Symbol('crowdanim.jsonBody');
type Readable = Request & { [READING]?: Reading };

/** One body being read. The listeners are shared functions (no closures per request): they find it on the request. */
class Reading {
  private first: Buffer | undefined;
  private more: Buffer[] | undefined;
  private received = 0;
  private settled = false;

  constructor(
    readonly req: Readable,
    private readonly next: NextFunction,
    private readonly length: number,
  ) {}

  data(chunk: Buffer): void {
    this.received += chunk.length;
    if (this.first === undefined) this.first = chunk;
    else (this.more ??= [this.first]).push(chunk);
  }

  private settle(): boolean {
    if (this.settled) return false;
    this.settled = true;
    const { req } = this;
    req.off('data', onData);
    req.off('end', onEnd);
    req.off('aborted', onAborted);
    req.off('close', onAborted);
    req.off('error', onError);
    req[READING] = undefined;
    return true;
  }

  fail(error: Error): void {
    if (!this.settle()) return;
    this.req.resume();
    this.next(error);
  }

  end(): void {
    if (!this.settle()) return;
    const { length, received } = this;
    if (received !== length) {
      this.next(bodyError(400, 'request size did not match content length', 'request.size.invalid', { expected: length, length, received }));
      return;
    }
    let text = this.more ? Buffer.concat(this.more).toString('utf8') : (this.first?.toString('utf8') ?? '');
    if (text.charCodeAt(0) === 0xfeff) text = text.slice(1);
    let parsed: unknown;
    try {
      if (text.length === 0) parsed = {};
      else {
        const start = text[0] === '{' || text[0] === '[' ? text[0] : FIRST_NON_WHITESPACE.exec(text)![1];
        if (start !== '{' && start !== '[') throw new SyntaxError(start ? `Unexpected token '${start}', the body is not a JSON object or array` : 'Unexpected end of JSON input');
        parsed = JSON.parse(text);
      }
    } catch (error) {
      this.next(bodyError(400, (error as Error).message, 'entity.parse.failed', { body: text }));
      return;
    }
    this.req.body = parsed;
    this.next();
  }

  aborted(): void {
    const { length, received } = this;
    this.fail(bodyError(400, 'request aborted', 'request.aborted', { code: 'ECONNABORTED', expected: length, length, received }));
  }
}

function onData(this: Readable, chunk: Buffer): void {
  this[READING]?.data(chunk);
}
function onEnd(this: Readable): void {
  this[READING]?.end();
}
function onAborted(this: Readable): void {
  this[READING]?.aborted();
}
function onError(this: Readable, error: Error): void {
  this[READING]?.fail(bodyError(400, error.message, 'request.aborted'));
}
