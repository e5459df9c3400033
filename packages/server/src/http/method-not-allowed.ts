import type { RequestHandler, Router } from 'express';
import { ApiError } from '../errors.js';

interface RouteLayer {
  route?: { methods: Record<string, boolean> };
  match(path: string): boolean;
}

/**
 * 405 with an `Allow` header for a path a route of `router` serves under
 * other methods (GET answers HEAD too), instead of a 404 that would say
 * the path does not exist. Mounted after the routes, before the 404.
 */
export function methodNotAllowed(router: Router): RequestHandler {
  return (req, res, next) => {
    const allowed = new Set<string>();
    for (const layer of (router as unknown as { stack: RouteLayer[] }).stack) {
      if (layer.route && layer.match(req.path)) for (const method of Object.keys(layer.route.methods)) allowed.add(method.toUpperCase());
    }
    if (allowed.size === 0) {
      next();
      return;
    }
    if (allowed.has('GET')) allowed.add('HEAD');
    const allow = [...allowed].sort().join(', ');
    res.setHeader('Allow', allow);
    next(new ApiError(405, 'method_not_allowed', `${req.method} is not served at ${req.originalUrl.split('?')[0]}; it answers ${allow}`));
  };
}
