import express, { type Router } from 'express';
import { exportSolutions, exportVotes } from '../handlers/export.js';
import { getHealth } from '../handlers/health.js';
import { getOpenApi } from '../handlers/openapi.js';
import { adminLog, banRater, markGold, refitReliability, setHidden } from '../handlers/admin.js';
import { createRater, getLeaderboards, getOwnProfile, updateOwnProfile } from '../handlers/raters.js';
import { getAnimation, getClip, getPoster, getGenome, getSolution, listSolutions, uploadSolution } from '../handlers/solutions.js';
import { getStats } from '../handlers/stats.js';
import { getCritic, getCriticById, getCriticModelJson, getCriticStatus, getCriticWeights, retrainCritic } from '../handlers/critic.js';
import { rateTask, requestTask } from '../handlers/tasks.js';
import { requireAdmin } from '../http/admin-auth.js';
import { methodNotAllowed } from '../http/method-not-allowed.js';
import { optionalRater, raterOf, requireRater } from '../http/auth.js';
import { apiNotFound } from '../http/errors.js';
import { rateLimit, type ClientIp, type Limiter } from '../http/rate-limit.js';
import {
  adminLogQuerySchema,
  animationParams,
  criticIdParams,
  banBodySchema,
  exportQuerySchema,
  goldBodySchema,
  hiddenBodySchema,
  leaderboardQuerySchema,
  listQuerySchema,
  raterBodySchema,
  raterIdParams,
  raterUpdateSchema,
  solutionIdParams,
  taskIdParams,
  uploadBodySchema,
  voteBodySchema,
} from '../http/schemas.js';
import { validate } from '../http/validate.js';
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

/** Every /api route: path -> rate limits, authentication -> validation -> handler. */
export function apiRouter({ services, limiters, bodyLimitBytes, clientIp, adminToken }: ApiRouterOptions): Router {
  const api = express.Router();
  const json = jsonBody(bodyLimitBytes);
  const perRater = rateLimit(limiters.perRater, 'per rater', (_req, res) => raterOf(res));
  // Rating and publishing need a rater who is not banned; their own page only a rater.
  const rater = [requireRater(services.raters, { active: true }), perRater];
  const anyRater = [requireRater(services.raters), perRater];
  const admin = requireAdmin(adminToken, services.raters);

  api.use(rateLimit(limiters.perIp, 'per IP address', (req) => clientIp(req)));

  // The rating loop's two routes first: they are most of the traffic.
  api.post('/tasks', ...rater, validate({}, requestTask(services)));
  api.post('/tasks/:taskId/rating', ...rater, json, validate({ params: taskIdParams, body: voteBodySchema }, rateTask(services)));

  api.get('/health', validate({}, getHealth(services.store)));
  api.get('/openapi.json', validate({}, getOpenApi()));
  api.get('/stats', validate({}, getStats(services)));
  api.get('/critic', validate({}, getCritic(services)));
  api.get('/critic/model.json', validate({}, getCriticModelJson(services)));
  api.get('/critic/weights.bin', validate({}, getCriticWeights(services)));
  api.get('/critic/status', validate({}, getCriticStatus(services)));
  api.get('/critic/:id', validate({ params: criticIdParams }, getCriticById(services)));

  api.post('/raters', rateLimit(limiters.raterCreation, 'rater creation per IP address', (req) => clientIp(req)), json, validate({ body: raterBodySchema }, createRater(services)));
  api.get('/raters/me', ...anyRater, validate({}, getOwnProfile(services)));
  api.patch('/raters/me', ...anyRater, json, validate({ body: raterUpdateSchema }, updateOwnProfile(services)));
  api.get('/leaderboards', optionalRater(services.raters), validate({ query: leaderboardQuerySchema }, getLeaderboards(services)));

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
  api.get('/solutions/:id/poster.png', validate({ params: solutionIdParams }, getPoster(services)));
  api.get('/solutions/:id/animation.:format', validate({ params: animationParams }, getAnimation(services)));

  api.get('/export/solutions', validate({ query: exportQuerySchema }, exportSolutions(services)));
  api.get('/export/votes', validate({ query: exportQuerySchema }, exportVotes(services)));

  api.post('/admin/solutions/:id/gold', admin, json, validate({ params: solutionIdParams, body: goldBodySchema }, markGold(services)));
  api.post('/admin/solutions/:id/hidden', admin, json, validate({ params: solutionIdParams, body: hiddenBodySchema }, setHidden(services)));
  api.post('/admin/raters/:raterId/ban', admin, json, validate({ params: raterIdParams, body: banBodySchema }, banRater(services)));
  api.post('/admin/reliability/refit', admin, validate({}, refitReliability(services)));
  api.post('/admin/critic/retrain', admin, validate({}, retrainCritic(services)));
  api.get('/admin/log', admin, validate({ query: adminLogQuerySchema }, adminLog(services)));

  api.use(methodNotAllowed(api));
  api.use(apiNotFound);
  return api;
}
