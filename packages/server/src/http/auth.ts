import type { RequestHandler, Response } from 'express';
import { unauthorized } from '../errors.js';
import type { RaterService } from '../services/raters.js';

const BEARER = /^Bearer[ ]+(\S+)\s*$/i;

/** Requires `Authorization: Bearer <token>` of a known rater; 401 `unauthorized` otherwise. */
export function requireRater(raters: RaterService): RequestHandler {
  return (req, res, next) => {
    const header = req.headers.authorization;
    if (header === undefined) throw unauthorized();
    const match = BEARER.exec(header);
    if (!match) throw unauthorized('the Authorization header must be "Bearer <token>"');
    const raterId = raters.authenticate(match[1]!);
    if (raterId === undefined) throw unauthorized('unknown or invalid token');
    res.locals.raterId = raterId;
    next();
  };
}

/** The rater requireRater authenticated. */
export function raterOf(res: Response): string {
  const id: unknown = res.locals.raterId;
  if (typeof id !== 'string') throw new Error('raterOf() without requireRater() before it');
  return id;
}
