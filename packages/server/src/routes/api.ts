import { apiRoutes, type OperationId, type RouteAuth, type RouteLimit, type RouteSpec } from '@crowdanim/core/api';
import express, { type RequestHandler, type Router } from 'express';
import { exportPairVotes, exportSolutions, exportVotes } from '../handlers/export.js';
import { getHealth } from '../handlers/health.js';
import { getOpenApi } from '../handlers/openapi.js';
import { adminLog, banRater, markGold, refitComparisons, refitReliability, setHidden } from '../handlers/admin.js';
import { createRater, getLeaderboards, getOwnProfile, updateOwnProfile } from '../handlers/raters.js';
import { getAnimation, getClip, getCycle, getPoster, getGenome, getSolution, listSolutions, uploadSolution } from '../handlers/solutions.js';
import { getStats } from '../handlers/stats.js';
import { getCritic, getCriticById, getCriticModelJson, getCriticStatus, getCriticWeights, retrainCritic } from '../handlers/critic.js';
import { rateTask, releaseTask, requestTask } from '../handlers/tasks.js';
import { requireAdmin } from '../http/admin-auth.js';
import { methodNotAllowed } from '../http/method-not-allowed.js';
import { optionalRater, raterOf, requireRater } from '../http/auth.js';
import { apiNotFound } from '../http/errors.js';
import { deferredRateLimit, limitsSettled, rateLimit, RateLimiter, type ClientIp, type Limiter } from '../http/rate-limit.js';
import { validate, type Input } from '../http/validate.js';
import { jsonBody } from '../http/json-body.js';
import type { Services } from '../services/index.js';

export interface ApiLimiters {
  perIp: Limiter;
  perRater: Limiter;
  raterCreation: Limiter;
  upload: Limiter;
}

export interface ApiRouterOptions {
  services: Services;
  limiters: ApiLimiters;
  bodyLimitBytes: number;
  clientIp: ClientIp;
  /** CROWDANIM_ADMIN_TOKEN; without it the admin routes answer 403 admin_disabled. */
  adminToken?: string | undefined;
}

type Route<O extends OperationId> = (typeof apiRoutes)[O];
type SchemaOf<R, K extends 'params' | 'query' | 'body'> = R extends { [key in K]: infer S } ? S : undefined;
/** A handler of an operation, given its input as the route's schemas parse it. */
export type OperationHandler<O extends OperationId> = (
  input: Input<{ params: SchemaOf<Route<O>, 'params'>; query: SchemaOf<Route<O>, 'query'>; body: SchemaOf<Route<O>, 'body'> }>,
  req: express.Request,
  res: express.Response,
  next: express.NextFunction,
) => unknown;

/**
 * Every /api route, from core's route table (packages/core/src/api/routes.ts):
 * its method, path, who may call it, its own rate limit and its schemas come
 * from there, so that the OpenAPI document cannot disagree with what the
 * server does. Each route runs: per-IP limit -> authentication (and the
 * per-rater limit; with shared buckets both takes go out together and are
 * awaited here) -> its own limit -> JSON body -> validation -> handler.
 */
export function apiRouter({ services, limiters, bodyLimitBytes, clientIp, adminToken }: ApiRouterOptions): Router {
  const api = express.Router();
  const json = jsonBody(bodyLimitBytes);
  const perRater = deferredRateLimit(limiters.perRater, 'per rater', (_req, res) => raterOf(res));
  // The per-IP and per-rater takes of a request go to a shared store together (deferredRateLimit); these wait for them.
  // In-process buckets answer at once: no layers to wait in.
  const shared = !(limiters.perIp instanceof RateLimiter && limiters.perRater instanceof RateLimiter);
  const settled = shared ? limitsSettled() : [];
  const auth: Record<RouteAuth, RequestHandler[]> = {
    none: [],
    optionalRater: [optionalRater(services.raters)],
    // Their own page needs only a rater; rating and publishing one who is not banned.
    rater: [requireRater(services.raters), perRater],
    activeRater: [requireRater(services.raters, { active: true }), perRater],
    admin: [requireAdmin(adminToken, services.raters)],
  };
  const ownLimit: Record<RouteLimit, RequestHandler> = {
    raterCreation: rateLimit(limiters.raterCreation, 'rater creation per IP address', (req) => clientIp(req)),
    upload: rateLimit(limiters.upload, 'uploads per rater', (_req, res) => raterOf(res)),
  };
  const handlers: { [O in OperationId]: OperationHandler<O> } = {
    requestTask: requestTask(services),
    rateTask: rateTask(services),
    releaseTask: releaseTask(services),
    getHealth: getHealth(services.store),
    getOpenApi: getOpenApi(),
    getStats: getStats(services),
    getCritic: getCritic(services),
    getCriticModelJson: getCriticModelJson(services),
    getCriticWeights: getCriticWeights(services),
    getCriticStatus: getCriticStatus(services),
    getCriticById: getCriticById(services),
    createRater: createRater(services),
    getOwnProfile: getOwnProfile(services),
    updateOwnProfile: updateOwnProfile(services),
    getLeaderboards: getLeaderboards(services),
    uploadSolution: uploadSolution(services),
    listSolutions: listSolutions(services),
    getSolution: getSolution(services),
    getClip: getClip(services),
    getGenome: getGenome(services),
    getPoster: getPoster(services),
    getAnimation: getAnimation(services),
    getCycle: getCycle(services),
    exportSolutions: exportSolutions(services),
    exportVotes: exportVotes(services),
    exportPairVotes: exportPairVotes(services),
    markGold: markGold(services),
    setHidden: setHidden(services),
    banRater: banRater(services),
    refitReliability: refitReliability(services),
    refitComparisons: refitComparisons(services),
    retrainCritic: retrainCritic(services),
    adminLog: adminLog(services),
  };

  api.use(deferredRateLimit(limiters.perIp, 'per IP address', (req) => clientIp(req)));
  // In the table's order: the rating loop's two routes first (most of the traffic), literal paths before parameters.
  for (const [operation, route] of Object.entries(apiRoutes) as [OperationId, RouteSpec][]) {
    const schemas = { params: route.params, query: route.query, body: route.body };
    const handler = handlers[operation] as (input: Input<typeof schemas>, req: express.Request, res: express.Response, next: express.NextFunction) => unknown;
    api[route.method](
      route.path.replace(/^\/api/, ''),
      ...auth[route.auth],
      ...settled,
      ...(route.limit ? [ownLimit[route.limit]] : []),
      ...(route.body ? [json] : []),
      validate(schemas, handler),
    );
  }

  if (settled.length > 0) api.use(...settled);
  api.use(methodNotAllowed(api));
  api.use(apiNotFound);
  return api;
}
