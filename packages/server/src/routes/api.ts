import express, { type Router } from 'express';
import type { Db } from '../db/open.js';
import { exportSolutions, exportVotes } from '../handlers/export.js';
import { getHealth } from '../handlers/health.js';
import { getOpenApi } from '../handlers/openapi.js';
import { createRater } from '../handlers/raters.js';
import { getClip, getGenome, getSolution, listSolutions, uploadSolution } from '../handlers/solutions.js';
import { getStats } from '../handlers/stats.js';
import { getCritic } from '../handlers/critic.js';
import { rateTask, requestTask } from '../handlers/tasks.js';
import { raterOf, requireRater } from '../http/auth.js';
import { apiNotFound } from '../http/errors.js';
import { rateLimit, type ClientIp, type RateLimiter } from '../http/rate-limit.js';
import { exportQuerySchema, listQuerySchema, raterBodySchema, solutionIdParams, taskIdParams, uploadBodySchema, voteBodySchema } from '../http/schemas.js';
import { validate } from '../http/validate.js';
import type { Services } from '../services/index.js';

export interface ApiLimiters {
  perIp: RateLimiter;
  perRater: RateLimiter;
  raterCreation: RateLimiter;
  upload: RateLimiter;
}

export interface ApiRouterOptions {
  db: Db;
  services: Services;
  limiters: ApiLimiters;
  bodyLimitBytes: number;
  clientIp: ClientIp;
}

/** Every /api route: path -> rate limits, authentication -> validation -> handler. */
export function apiRouter({ db, services, limiters, bodyLimitBytes, clientIp }: ApiRouterOptions): Router {
  const api = express.Router();
  const json = express.json({ limit: bodyLimitBytes, strict: true });
  const rater = [
    requireRater(services.raters),
    rateLimit(limiters.perRater, 'per rater', (_req, res) => raterOf(res)),
  ];

  api.use(rateLimit(limiters.perIp, 'per IP address', (req) => clientIp(req)));

  // The rating loop's two routes first: they are most of the traffic.
  api.post('/tasks', ...rater, validate({}, requestTask(services)));
  api.post('/tasks/:taskId/rating', ...rater, json, validate({ params: taskIdParams, body: voteBodySchema }, rateTask(services)));

  api.get('/health', validate({}, getHealth(db)));
  api.get('/openapi.json', validate({}, getOpenApi()));
  api.get('/stats', validate({}, getStats(services)));
  api.get('/critic', validate({}, getCritic(services)));

  api.post('/raters', rateLimit(limiters.raterCreation, 'rater creation per IP address', (req) => clientIp(req)), json, validate({ body: raterBodySchema }, createRater(services)));

  api.post(
    '/solutions',
    ...rater,
    rateLimit(limiters.upload, 'uploads per rater', (_req, res) => raterOf(res)),
    json,
    validate({ body: uploadBodySchema }, uploadSolution(services)),
  );
  api.get('/solutions', validate({ query: listQuerySchema }, listSolutions(services)));
  api.get('/solutions/:id', validate({ params: solutionIdParams }, getSolution(services)));
  api.get('/solutions/:id/clip', validate({ params: solutionIdParams }, getClip(services)));
  api.get('/solutions/:id/genome', validate({ params: solutionIdParams }, getGenome(services)));


  api.get('/export/solutions', validate({ query: exportQuerySchema }, exportSolutions(services)));
  api.get('/export/votes', validate({ query: exportQuerySchema }, exportVotes(services)));

  api.use(apiNotFound);
  return api;
}
