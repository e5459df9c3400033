import type { RequestHandler, Response } from 'express';
import { unauthorized } from '../errors.js';
import type { RaterService } from '../services/raters.js';

const BEARER = /^Bearer[ ]+(\S+)\s*$/i;

/**
 * Requires `Authorization: Bearer <token>` of a known rater; 401
 * `unauthorized` otherwise. With `active`, a banned rater is 403 `banned`.
 */
export function requireRater(raters: RaterService, options: { active?: boolean } = {}): RequestHandler {
  const active = options.active ?? false;
  const admit = (raterId: string | undefined, res: Response, next: () => void) => {
    if (raterId === undefined) throw unauthorized('unknown or invalid token');
    if (active) raters.assertActive(raterId);
    res.locals.raterId = raterId;
    next();
  };
  return (req, res, next) => {
    const header = req.headers.authorization;
    if (header === undefined) throw unauthorized();
    const match = BEARER.exec(header);
    if (!match) throw unauthorized('the Authorization header must be "Bearer <token>"');
    const token = match[1]!;
    // A known token needs no query: the rating loop's requests stay synchronous up to the handler.
    const cached = raters.cached(token);
    if (cached !== undefined) {
      admit(cached, res, next);
      return;
    }
    return raters.authenticate(token).then((raterId) => admit(raterId, res, next));
  };
}

/** The rater of a valid bearer token when there is one (for pages that mark "you"); never rejects. */
export function optionalRater(raters: RaterService): RequestHandler {
  return async (req, res, next) => {
    const match = BEARER.exec(req.headers.authorization ?? '');
    const raterId = match ? await raters.authenticate(match[1]!) : undefined;
    if (raterId !== undefined) res.locals.raterId = raterId;
    next();
  };
}

/** The rater optionalRater found, if any. */
export function viewerOf(res: Response): string | undefined {
  const id: unknown = res.locals.raterId;
  return typeof id === 'string' ? id : undefined;
}

/** The rater requireRater authenticated. */
export function raterOf(res: Response): string {
  const id: unknown = res.locals.raterId;
  if (typeof id !== 'string') throw new Error('raterOf() without requireRater() before it');
  return id;
}
