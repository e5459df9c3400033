import { createHash, timingSafeEqual } from 'node:crypto';
import type { RequestHandler } from 'express';
import { ApiError, forbidden, unauthorized } from '../errors.js';
import type { RaterService } from '../services/raters.js';

const BEARER = /^Bearer[ ]+(\S+)\s*$/i;
const digest = (text: string) => createHash('sha256').update(text).digest();

/**
 * Requires `Authorization: Bearer <CROWDANIM_ADMIN_TOKEN>`: no header or an
 * unknown token is 401; a rater's token is 403 `forbidden`; without a
 * configured admin token every admin route is 403 `admin_disabled`. The
 * comparison is constant-time (of SHA-256 digests, so of equal lengths).
 */
export function requireAdmin(adminToken: string | undefined, raters: RaterService): RequestHandler {
  const expected = adminToken === undefined ? undefined : digest(adminToken);
  return async (req, _res, next) => {
    const header = req.headers.authorization;
    if (header === undefined) throw unauthorized('admin routes need "Authorization: Bearer <admin token>"');
    const match = BEARER.exec(header);
    if (!match) throw unauthorized('the Authorization header must be "Bearer <token>"');
    const token = match[1]!;
    if (expected === undefined) {
      throw new ApiError(403, 'admin_disabled', 'admin actions are off on this server: start it with CROWDANIM_ADMIN_TOKEN set');
    }
    if (timingSafeEqual(digest(token), expected)) {
      next();
      return;
    }
    if ((await raters.authenticate(token)) !== undefined) throw forbidden('this needs the admin token (CROWDANIM_ADMIN_TOKEN); a rater token is not enough');
    throw unauthorized('unknown or invalid token');
  };
}
