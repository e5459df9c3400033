import type { RequestHandler } from 'express';
import helmet from 'helmet';

/**
 * Helmet's headers with a content security policy the client works under:
 * a Vite-built React SPA (scripts from 'self', inline styles allowed),
 * module Web Workers (including blob: workers), canvas, fetch to its own
 * origin, WebAssembly compilation allowed (tfjs's wasm backend), nothing
 * framed but the embeddable player, no plugins. No upgrade-insecure-requests: the server often runs on
 * plain http on a LAN address, where upgraded asset URLs would fail.
 */
export const CONTENT_SECURITY_POLICY = {
  'default-src': ["'self'"],
  'script-src': ["'self'", "'wasm-unsafe-eval'"],
  'script-src-attr': ["'none'"],
  'worker-src': ["'self'", 'blob:'],
  'style-src': ["'self'", "'unsafe-inline'"],
  'img-src': ["'self'", 'data:', 'blob:'],
  'font-src': ["'self'", 'data:'],
  'connect-src': ["'self'"],
  'media-src': ["'self'", 'blob:'],
  'object-src': ["'none'"],
  'base-uri': ["'self'"],
  'form-action': ["'self'"],
  'frame-ancestors': ["'none'"],
} as const;

/** The embeddable player's page, which any site may frame (and only it). */
export const EMBED_PAGE = /^\/embed\/[^/]+\/?$/;

export function securityHeaders(): RequestHandler {
  const directives = Object.fromEntries(Object.entries(CONTENT_SECURITY_POLICY).map(([k, v]) => [k, [...v]]));
  const everywhere = helmet({ contentSecurityPolicy: { useDefaults: false, directives } });
  // /embed/:id exists to be put in an <iframe> on other sites: frame-ancestors * and no X-Frame-Options there.
  const embed = helmet({ contentSecurityPolicy: { useDefaults: false, directives: { ...directives, 'frame-ancestors': ['*'] } }, frameguard: false });
  return (req, res, next) => (EMBED_PAGE.test(req.path) ? embed : everywhere)(req, res, next);
}

/**
 * CORS, off unless origins are configured: for a listed origin (or any with
 * "*") the API answers with Access-Control-Allow-Origin and handles
 * preflights. Tokens travel in the Authorization header, never cookies, so
 * credentials are not allowed.
 */
export function cors(origins: readonly string[]): RequestHandler {
  const any = origins.includes('*');
  const allowed = new Set(origins);
  return (req, res, next) => {
    const origin = req.headers.origin;
    if (origin === undefined || (!any && !allowed.has(origin))) {
      next();
      return;
    }
    res.setHeader('Access-Control-Allow-Origin', any ? '*' : origin);
    if (!any) res.vary('Origin');
    if (req.method === 'OPTIONS' && req.headers['access-control-request-method'] !== undefined) {
      res.setHeader('Access-Control-Allow-Methods', 'GET, HEAD, POST, OPTIONS');
      res.setHeader('Access-Control-Allow-Headers', 'Authorization, Content-Type');
      res.setHeader('Access-Control-Max-Age', '600');
      res.status(204).end();
      return;
    }
    next();
  };
}
