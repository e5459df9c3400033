import type { NextFunction, Request, RequestHandler, Response } from 'express';
import { z } from 'zod';
import { badRequest, notFound } from '../errors.js';
import { formatZodIssues } from '@crowdanim/core/schema';

export interface Schemas {
  body?: z.ZodType;
  query?: z.ZodType;
  params?: z.ZodType;
}

type Out<S> = S extends z.ZodType ? z.output<S> : undefined;
export interface Input<S extends Schemas> {
  body: Out<S['body']>;
  query: Out<S['query']>;
  params: Out<S['params']>;
}

const describe = (error: z.ZodError, where: string): string => formatZodIssues(error, { root: where, max: 5 });

/**
 * Validates the request with zod and hands the parsed input to the handler:
 * a bad body or query is 400 `invalid_request` naming the field; a path
 * parameter that cannot name anything (e.g. a solution id that is not a
 * positive integer) is 404. A handler that returns a promise may reject;
 * Express 5 forwards it to the error middleware.
 */
export function validate<S extends Schemas>(
  schemas: S,
  handler: (input: Input<S>, req: Request, res: Response, next: NextFunction) => unknown,
): RequestHandler {
  return (req, res, next) => {
    const input = { body: undefined, query: undefined, params: undefined } as Record<keyof Schemas, unknown>;
    if (schemas.params) {
      const parsed = schemas.params.safeParse(req.params);
      if (!parsed.success) throw notFound(`no such resource: ${req.originalUrl.split('?')[0]}`);
      input.params = parsed.data;
    }
    if (schemas.query) {
      const parsed = schemas.query.safeParse(req.query);
      if (!parsed.success) throw badRequest(describe(parsed.error, 'query'));
      input.query = parsed.data;
    }
    if (schemas.body) {
      const parsed = schemas.body.safeParse(req.body);
      if (!parsed.success) throw badRequest(describe(parsed.error, 'body'));
      input.body = parsed.data;
    }
    return handler(input as Input<S>, req, res, next);
  };
}
