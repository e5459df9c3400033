import { z } from 'zod';
import type { ErrorCode } from './errors.js';
import {
  adminLogQuerySchema,
  animationParams,
  animationQuerySchema,
  banBodySchema,
  criticIdParams,
  exportQuerySchema,
  goldBodySchema,
  hiddenBodySchema,
  leaderboardQuerySchema,
  listQuerySchema,
  taskQuerySchema,
  raterBodySchema,
  raterIdParams,
  raterUpdateSchema,
  solutionIdParams,
  taskIdParams,
  uploadBodySchema,
  voteBodySchema,
} from './requests.js';
import {
  adminLogEntrySchema,
  adminLogSchema,
  criticReportSchema,
  criticStatusSchema,
  comparisonFitSummarySchema,
  criticTrainingSchema,
  cycleSchema,
  exportedSolutionSchema,
  exportedPairVoteSchema,
  exportedVoteSchema,
  healthSchema,
  leaderboardsSchema,
  newRaterSchema,
  raterProfileSchema,
  refitSummarySchema,
  solutionDetailSchema,
  solutionListSchema,
  statsSchema,
  taskAssignmentSchema,
  uploadResultSchema,
  voteResultSchema,
} from './responses.js';


/**
 * Every route of the HTTP API, once: method, path, who may call it, the
 * request's schemas and every answer it can give. The server validates with
 * these and its router is checked against them; openapi.ts turns them into
 * the OpenAPI 3.1 document; createApiClient is typed by them.
 *
 * What every route may also answer is added by openapi.ts from the route's
 * traits (see commonErrors there): 429 and 500 everywhere, 401/403 by
 * `auth`, 400/413/415 with a JSON body, 404 with path parameters.
 */

export type HttpMethod = 'get' | 'post' | 'patch';

/**
 * none: anyone. optionalRater: anyone; a rater's token marks their rows.
 * rater: a rater's token. activeRater: a rater who is not banned.
 * admin: the server's CROWDANIM_ADMIN_TOKEN.
 */
export type RouteAuth = 'none' | 'optionalRater' | 'rater' | 'activeRater' | 'admin';

/** An answer with a JSON body of `schema`, or another media type (binary, CSV...), or no body (204). */
export type SuccessSpec =
  | { description: string; schema: z.ZodType; also?: Record<string, Record<string, unknown>> }
  | { description: string; content: Record<string, Record<string, unknown>> }
  | { description: string };

/** Rate limits of their own: new raters per IP address (CROWDANIM_RATE_RATER_CREATION), uploads per rater (CROWDANIM_RATE_UPLOAD). */
export type RouteLimit = 'raterCreation' | 'upload';
export const ROUTE_LIMIT_NAMES: Record<RouteLimit, string> = { raterCreation: 'rater creation per IP address', upload: 'uploads per rater' };

export interface RouteSpec {
  method: HttpMethod;
  /** Express's form: /api/solutions/:id. */
  path: string;
  summary: string;
  auth: RouteAuth;
  params?: z.ZodObject;
  query?: z.ZodObject;
  body?: z.ZodType;
  /** The body may be left out (POST /api/raters for a person). */
  bodyOptional?: boolean;
  /** The limiter this route adds to the per-IP one (and the per-rater one of rater routes). */
  limit?: RouteLimit;
  success: Record<number, SuccessSpec>;
  /** The route's own error answers, beyond the common ones. */
  errors?: Record<number, { description: string; codes: readonly ErrorCode[] }>;
  /** Answers Retry-After with these statuses. */
  retryAfter?: readonly number[];
}

const binary = (mediaType = 'application/octet-stream') => ({ [mediaType]: { schema: { type: 'string', format: 'binary' } } });
const noSuch = (what: string) => ({ 404: { description: `no such ${what}`, codes: ['not_found'] as const } });
const noCritic = { 404: { description: 'no critic trained yet (the message says what the first one waits for)', codes: ['not_found'] as const } };
const exportRows = (row: z.ZodType) => ({
  description: 'a JSON array (format=json) or CSV with a header row (format=csv), streamed',
  schema: z.array(row),
  also: { 'text/csv': { schema: { type: 'string' } } },
});

export const apiRoutes = {
  requestTask: {
    method: 'post',
    path: '/api/tasks',
    summary: "the rater's open task, or a new one (ahead=1: the one after it)",
    auth: 'activeRater',
    query: taskQuerySchema,
    success: {
      201: {
        description:
          'the task (the same one until it is rated or expires); a share CROWDANIM_GOLD_RATE are gold checks; with pairs=1 a share CROWDANIM_PAIR_SHARE are pair tasks (`kind: "pair"`, two solutions of one skeleton)',
        schema: taskAssignmentSchema,
      },
      204: { description: 'nothing is left for this rater' },
    },
  },
  rateTask: {
    method: 'post',
    path: '/api/tasks/:taskId/rating',
    summary: "rate the task: on a single task `value` (1 natural and life-like, 0 not); on a pair task `choice` (the more natural side, or tie)",
    auth: 'activeRater',
    params: taskIdParams,
    body: voteBodySchema,
    success: { 201: { description: "recorded; the solution's new aggregate (a pair: both solutions' comparison tallies)", schema: voteResultSchema } },
    errors: {
      403: { description: 'the task was issued to another rater', codes: ['forbidden'] },
      404: { description: 'no such task', codes: ['not_found'] },
      409: {
        description: 'the task was rated already, its lease expired, this rater rated its solution before, or the vote is of the other kind (value on a pair task, choice on a single one)',
        codes: ['task_used', 'task_expired', 'already_rated', 'wrong_task_kind'],
      },
    },
  },
  releaseTask: {
    method: 'post',
    path: '/api/tasks/:taskId/release',
    summary: 'hand an unrated task back (the rater left), so its solution is free for others at once instead of when the lease expires',
    auth: 'activeRater',
    params: taskIdParams,
    success: { 204: { description: 'the task is no longer open (handed back now, or released or expired before)' } },
    errors: {
      403: { description: 'the task was issued to another rater', codes: ['forbidden'] },
      404: { description: 'no such task', codes: ['not_found'] },
      409: { description: 'the task was rated already', codes: ['task_used'] },
    },
  },
  getHealth: {
    method: 'get',
    path: '/api/health',
    summary: 'liveness: the server answers and its database too',
    auth: 'none',
    success: { 200: { description: 'up', schema: healthSchema } },
  },
  getOpenApi: {
    method: 'get',
    path: '/api/openapi.json',
    summary: 'this document',
    auth: 'none',
    success: { 200: { description: 'OpenAPI 3.1', content: { 'application/json': { schema: { type: 'object' } } } } },
  },
  getStats: {
    method: 'get',
    path: '/api/stats',
    summary: 'counts',
    auth: 'none',
    success: { 200: { description: 'counts', schema: statsSchema } },
  },
  getCritic: {
    method: 'get',
    path: '/api/critic',
    summary: 'the newest naturalness critic: model, held-out metrics, the ratings behind it (the server retrains it by itself; see /api/critic/status)',
    auth: 'none',
    success: { 200: { description: 'the critic; `model` is what an ExperimentConfig takes as fitness.critic, named "critic-<id>"', schema: criticReportSchema } },
    errors: noCritic,
  },
  getCriticModelJson: {
    method: 'get',
    path: '/api/critic/model.json',
    summary: 'the newest critic as a tfjs LayersModel: tf.loadLayersModel("/api/critic/model.json"); userDefinedMetadata.critic says how to feed it',
    auth: 'none',
    success: { 200: { description: 'model.json; its weightsManifest names weights.bin', content: { 'application/json': { schema: { type: 'object' } } } } },
    errors: noCritic,
  },
  getCriticWeights: {
    method: 'get',
    path: '/api/critic/weights.bin',
    summary: 'the weights model.json names: little-endian float32',
    auth: 'none',
    success: { 200: { description: 'the weights', content: binary() } },
    errors: noCritic,
  },
  getCriticStatus: {
    method: 'get',
    path: '/api/critic/status',
    summary: 'the newest critic (without its model), what the next automatic retraining waits for, and the last attempt',
    auth: 'none',
    success: { 200: { description: 'with or without a critic', schema: criticStatusSchema } },
  },
  getCriticById: {
    method: 'get',
    path: '/api/critic/:id',
    summary: "any stored critic, by the id GET /api/critic gives (a config's fitness.critic names it \"critic-<id>\"); never changes",
    auth: 'none',
    params: criticIdParams,
    success: { 200: { description: 'the critic', schema: criticReportSchema } },
    errors: noSuch('critic'),
  },
  createRater: {
    method: 'post',
    path: '/api/raters',
    summary: 'create an anonymous rater',
    auth: 'none',
    body: raterBodySchema,
    bodyOptional: true,
    limit: 'raterCreation',
    success: { 201: { description: 'the rater and its bearer token (shown once)', schema: newRaterSchema } },
    errors: {
      403: { description: 'a simulated rater on a normal server, or a person on a simulated-crowd server', codes: ['simulation_disabled', 'simulation_server'] },
    },
  },
  getOwnProfile: {
    method: 'get',
    path: '/api/raters/me',
    summary: "the rater's own page: votes, gold accuracy, reliability, streak, agreement with the crowd",
    auth: 'rater',
    success: { 200: { description: 'the profile', schema: raterProfileSchema } },
  },
  updateOwnProfile: {
    method: 'patch',
    path: '/api/raters/me',
    summary: 'set or remove the opt-in display name shown on leaderboards',
    auth: 'rater',
    body: raterUpdateSchema,
    success: { 200: { description: 'the updated profile', schema: raterProfileSchema } },
    errors: { 403: { description: 'simulated raters have no names', codes: ['forbidden'] } },
  },
  getLeaderboards: {
    method: 'get',
    path: '/api/leaderboards',
    summary: 'top contributors (fair ranking of their solutions) and top raters (useful votes); rows of the caller are marked `you`',
    auth: 'optionalRater',
    query: leaderboardQuerySchema,
    success: { 200: { description: 'both boards', schema: leaderboardsSchema } },
  },
  uploadSolution: {
    method: 'post',
    path: '/api/solutions',
    summary: 'upload a solution; the server re-simulates it and requires the exact fitness',
    auth: 'activeRater',
    body: uploadBodySchema,
    limit: 'upload',
    success: { 201: { description: "stored with the server's own fitness, terms and clip", schema: uploadResultSchema } },
    errors: {
      422: { description: 'well-formed but invalid', codes: ['invalid_config', 'unknown_skeleton', 'invalid_genome', 'unknown_parent', 'fitness_mismatch'] },
      503: { description: 're-simulation not possible now; see Retry-After', codes: ['server_busy', 'resimulation_timeout', 'resimulation_unavailable'] },
    },
    retryAfter: [503],
  },
  listSolutions: {
    method: 'get',
    path: '/api/solutions',
    summary: 'list solutions, one page at a time',
    auth: 'none',
    query: listQuerySchema,
    success: { 200: { description: 'a page; nextCursor is null on the last one', schema: solutionListSchema } },
  },
  getSolution: {
    method: 'get',
    path: '/api/solutions/:id',
    summary: 'one solution',
    auth: 'none',
    params: solutionIdParams,
    success: { 200: { description: 'the solution', schema: solutionDetailSchema } },
    errors: noSuch('solution'),
  },
  getClip: {
    method: 'get',
    path: '/api/solutions/:id/clip',
    summary: "the recorded motion (core's binary clip format)",
    auth: 'none',
    params: solutionIdParams,
    success: { 200: { description: 'the clip', content: binary() } },
    errors: noSuch('solution'),
  },
  getGenome: {
    method: 'get',
    path: '/api/solutions/:id/genome',
    summary: 'the genome: little-endian float32 values',
    auth: 'none',
    params: solutionIdParams,
    success: { 200: { description: 'the genome', content: binary() } },
    errors: noSuch('solution'),
  },
  getPoster: {
    method: 'get',
    path: '/api/solutions/:id/poster.png',
    summary: 'one frame of the motion as a 1200 × 630 PNG (the Open Graph image of the solution page); never changes',
    auth: 'none',
    params: solutionIdParams,
    success: { 200: { description: 'the poster', content: binary('image/png') } },
    errors: noSuch('solution'),
  },
  getAnimation: {
    method: 'get',
    path: '/api/solutions/:id/animation.:format',
    summary:
      "the stored clip as an animation file. `gltf`: skinned glTF 2.0 (an armature of a joint per body, one mesh of the outlines weighted to their joints, buffer embedded) holding the animations `whole`, `cycle_root` and `cycle_inplace` (the last two when the motion has a gait cycle), the one `cycle` names first. `bvh`: Biovision (a joint per body, centimetres and degrees), the part `cycle` names alone. `dragonbones`: DragonBones JSON 5.5 (a bone and a slot per body, the same animations as the glTF, the one `cycle` names the default), downloaded as crowdanim-<id>_ske.json. The whole clip's BVH never changes; the rest hold core's findCycle's cycle and are cached for an hour",
    auth: 'none',
    params: animationParams,
    query: animationQuerySchema,
    success: {
      200: {
        description: 'the animation',
        content: { 'model/gltf+json': { schema: { type: 'object' } }, 'text/plain': { schema: { type: 'string' } }, 'application/json': { schema: { type: 'object' } } },
      },
    },
    errors: {
      400: { description: 'not an animation format (gltf, bvh, dragonbones), or a cycle other than whole, root, inplace (the message names them)', codes: ['invalid_request'] },
      ...noSuch('solution'),
      422: { description: 'cycle=root or inplace, and the motion has no gait cycle (the message says why; GET /api/solutions/:id/cycle has the reason)', codes: ['no_cycle'] },
    },
  },
  getCycle: {
    method: 'get',
    path: '/api/solutions/:id/cycle',
    summary:
      "the gait's cycle in the stored clip: the period, the stride, the window of whole periods whose last pose best matches its first, and the seam's errors (unblended); or found: false with the reason (a fall, a stand, no steady rhythm); cached for an hour, since it may change with core's findCycle",
    auth: 'none',
    params: solutionIdParams,
    success: { 200: { description: 'the cycle, or why there is none', schema: cycleSchema } },
    errors: noSuch('solution'),
  },
  exportSolutions: {
    method: 'get',
    path: '/api/export/solutions',
    summary: 'every solution with its aggregates, streamed (gold checks left out)',
    auth: 'none',
    query: exportQuerySchema,
    success: { 200: exportRows(exportedSolutionSchema) },
  },
  exportVotes: {
    method: 'get',
    path: '/api/export/votes',
    summary: 'every vote (pseudonymous rater, solution, value, time), streamed (votes on gold checks left out)',
    auth: 'none',
    query: exportQuerySchema,
    success: { 200: exportRows(exportedVoteSchema) },
  },
  exportPairVotes: {
    method: 'get',
    path: '/api/export/pair-votes',
    summary: 'every pair vote (pseudonymous rater, left, right, choice, time), streamed (votes on gold pairs left out)',
    auth: 'none',
    query: exportQuerySchema,
    success: { 200: exportRows(exportedPairVoteSchema) },
  },
  markGold: {
    method: 'post',
    path: '/api/admin/solutions/:id/gold',
    summary: 'mark a solution as a gold check (known good or poor), or unmark it with null',
    auth: 'admin',
    params: solutionIdParams,
    body: goldBodySchema,
    success: { 200: { description: 'the log entry', schema: adminLogEntrySchema } },
    errors: noSuch('solution'),
  },
  setHidden: {
    method: 'post',
    path: '/api/admin/solutions/:id/hidden',
    summary: 'hide a solution from the gallery and the rating queue, or show it again',
    auth: 'admin',
    params: solutionIdParams,
    body: hiddenBodySchema,
    success: { 200: { description: 'the log entry', schema: adminLogEntrySchema } },
    errors: noSuch('solution'),
  },
  banRater: {
    method: 'post',
    path: '/api/admin/raters/:raterId/ban',
    summary: 'ban a rater (no more tasks, votes or uploads; votes kept, weight 0 in the weighted estimate), or lift the ban',
    auth: 'admin',
    params: raterIdParams,
    body: banBodySchema,
    success: { 200: { description: 'the log entry', schema: adminLogEntrySchema } },
    errors: noSuch('rater'),
  },
  refitReliability: {
    method: 'post',
    path: '/api/admin/reliability/refit',
    summary: 'refit the reliability-weighted estimates now (they also refresh every CROWDANIM_REFIT_S)',
    auth: 'admin',
    success: { 200: { description: 'what the fit saw', schema: refitSummarySchema } },
  },
  refitComparisons: {
    method: 'post',
    path: '/api/admin/comparisons/refit',
    summary: 'refit the Bradley–Terry scores from pair votes now (they also refresh in the background, every 2 s at most while pair votes arrive)',
    auth: 'admin',
    success: { 200: { description: 'what the fit saw', schema: comparisonFitSummarySchema } },
  },
  retrainCritic: {
    method: 'post',
    path: '/api/admin/critic/retrain',
    summary:
      'train the naturalness critic now (after any training under way); answers once it has finished. The new critic replaces the newest only if its AUC is at most 0.05 below',
    auth: 'admin',
    success: { 200: { description: 'the attempt: accepted, rejected (with why) or failed', schema: criticTrainingSchema } },
  },
  adminLog: {
    method: 'get',
    path: '/api/admin/log',
    summary: 'the newest admin actions',
    auth: 'admin',
    query: adminLogQuerySchema,
    success: { 200: { description: 'newest first', schema: adminLogSchema } },
  },
} as const satisfies Record<string, RouteSpec>;

export type ApiRoutes = typeof apiRoutes;
export type OperationId = keyof ApiRoutes;

/** /api/solutions/:id -> /api/solutions/{id} (OpenAPI's form). */
export const openApiPath = (path: string): string => path.replace(/:([A-Za-z]+)/g, '{$1}');
