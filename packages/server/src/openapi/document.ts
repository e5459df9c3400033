import { experimentConfigJsonSchema } from '@crowdanim/core/schema';
import { z } from 'zod';
import { banBodySchema, goldBodySchema, hiddenBodySchema, raterUpdateSchema, uploadBodySchema, voteBodySchema } from '../http/schemas.js';
import { SERVER_VERSION } from '../version.js';

type Json = Record<string, unknown>;

const ref = (name: string) => ({ $ref: `#/components/schemas/${name}` });
const json = (schema: Json) => ({ 'application/json': { schema } });
const binary = { 'application/octet-stream': { schema: { type: 'string', format: 'binary' } } };

function errorResponse(description: string, codes: string[]): Json {
  return { description: `${description} (code: ${codes.join(', ')})`, content: json(ref('Error')) };
}

const idParameter = (name: string, what: string) => ({
  name,
  in: 'path',
  required: true,
  description: `the ${what}'s id (a positive integer)`,
  schema: { type: 'integer', minimum: 1 },
});

const nullableNumber = { type: ['number', 'null'] };
const aggregateProps = {
  average: { ...nullableNumber, minimum: 0, maximum: 1, description: 'mean vote; null before the first vote' },
  votes: { type: 'integer', minimum: 0 },
  good: { type: ['boolean', 'null'], description: 'average >= 0.5; null before the first vote' },
};

const summaryProps = {
  id: { type: 'integer' },
  skeleton: { type: 'string', description: 'versioned skeleton id, e.g. walker-v1' },
  network: { type: 'string', description: 'layer sizes, e.g. 21:30:30:30:4' },
  fitness: { type: 'number' },
  ...aggregateProps,
  score: { type: 'number', description: '95% Wilson lower bound of the average (the rating sort key); 0 without votes' },
  weighted: { ...nullableNumber, minimum: 0, maximum: 1, description: 'reliability-weighted P(good) from the last Dawid–Skene fit; null before one' },
  glitchFlags: { type: 'integer', minimum: 0, description: 'raters who flagged the motion as a physics glitch' },
  flagged: { type: 'boolean', description: 'glitchFlags reached CROWDANIM_GLITCH_FLAGS: out of the default gallery views' },
  createdAt: { type: 'string', format: 'date-time' },
};

/** A zod body schema as a JSON schema without its $schema key. */
function bodySchema(schema: z.ZodType): Json {
  const { $schema: _ignored, ...rest } = z.toJSONSchema(schema, { io: 'input' }) as Json;
  return rest;
}

const admin = [{ admin: [] }];
const leaderboardName = {
  rank: { type: 'integer' },
  name: { type: 'string', description: 'the display name, or "anonymous <tag>"' },
  anonymous: { type: 'boolean' },
  you: { type: 'boolean', description: 'the row of the rater whose token came with the request' },
};
const adminRefused = {
  401: errorResponse('no or unknown token', ['unauthorized']),
  403: errorResponse('a rater token, or admin actions are off (no CROWDANIM_ADMIN_TOKEN)', ['forbidden', 'admin_disabled']),
};
/** An admin action on one target: a JSON body in, its admin log entry out. */
const adminAction = (summary: string, parameter: Json, body: z.ZodType, target: string): Json => ({
  post: {
    summary,
    security: admin,
    parameters: [parameter],
    requestBody: { required: true, content: json(bodySchema(body)) },
    responses: {
      200: { description: 'the log entry', content: json(ref('AdminLogEntry')) },
      400: errorResponse('bad body', ['invalid_request']),
      ...adminRefused,
      404: errorResponse(`no such ${target}`, ['not_found']),
    },
  },
});

const limitParameter = (fallback: number) => ({ name: 'limit', in: 'query', schema: { type: 'integer', minimum: 1, maximum: 100, default: fallback } });

const bearer = [{ bearer: [] }];
const rateLimited = errorResponse('rate limit reached; see Retry-After', ['rate_limited']);
const unauthorized = errorResponse('no or unknown token', ['unauthorized']);

/** The OpenAPI 3.1 description of the HTTP API. */
export function openApiDocument(): Json {
  const uploadSchema = z.toJSONSchema(uploadBodySchema, { io: 'input', unrepresentable: 'any' }) as Json;
  const { $schema: _ignored, ...upload } = uploadSchema;
  const { $schema: _ignoredConfig, ...config } = experimentConfigJsonSchema() as Json;
  const vote = bodySchema(voteBodySchema);
  return {
    openapi: '3.1.0',
    info: {
      title: 'crowdanim crowd server',
      version: SERVER_VERSION,
      description:
        'Stores solutions (re-simulated and verified on upload), hands out rating tasks, records votes and aggregates them. Errors are `{ error: { code, message } }`.',
    },
    servers: [{ url: '/' }],
    components: {
      securitySchemes: {
        bearer: { type: 'http', scheme: 'bearer', description: 'the token from POST /api/raters' },
        admin: { type: 'http', scheme: 'bearer', description: 'the server\'s CROWDANIM_ADMIN_TOKEN' },
      },
      schemas: {
        Error: {
          type: 'object',
          required: ['error'],
          properties: {
            error: {
              type: 'object',
              required: ['code', 'message'],
              properties: { code: { type: 'string' }, message: { type: 'string' } },
            },
          },
        },
        ExperimentConfig: config,
        Upload: { ...upload, properties: { ...(upload.properties as Json), config: ref('ExperimentConfig') } },
        Vote: vote,
        SolutionSummary: { type: 'object', properties: summaryProps, required: Object.keys(summaryProps) },
        Solution: {
          type: 'object',
          properties: {
            ...summaryProps,
            config: ref('ExperimentConfig'),
            terms: { type: 'object', additionalProperties: { type: 'number' } },
            source: { type: 'string', enum: ['browser', 'batch', 'api', 'demo'] },
            generation: { type: ['integer', 'null'] },
            parentId: { type: ['integer', 'null'] },
            children: { type: 'array', items: { type: 'integer' }, description: 'ids of the solutions that name this one as parent' },
            hidden: { type: 'boolean', description: 'hidden by an admin' },
            critic: {
              description: 'the newest critic\'s prediction for its stored clip; null before any critic',
              oneOf: [{ type: 'null' }, { type: 'object', properties: { criticId: { type: 'integer' }, score: { type: 'number', minimum: 0, maximum: 1 } } }],
            },
          },
        },
        Critic: {
          type: 'object',
          required: ['id', 'createdAt', 'ratings', 'solutions', 'metrics', 'model'],
          properties: {
            id: { type: 'integer' },
            createdAt: { type: 'string', format: 'date-time' },
            ratings: { type: 'integer', description: 'votes behind the labelled solutions it learned from' },
            solutions: { type: 'integer', description: 'labelled solutions it learned from' },
            metrics: ref('CriticMetrics'),
            model: { type: 'object', description: 'core\'s CriticModel (ExperimentConfig fitness.critic)' },
          },
        },
        CriticMetrics: {
          type: 'object',
          description: 'held-out metrics from k-fold cross-validation: every labelled solution scored by a critic trained without its fold',
          properties: { auc: { type: ['number', 'null'] }, accuracy: { type: 'number' }, trainSamples: { type: 'integer' }, heldOutSamples: { type: 'integer' }, folds: { type: 'integer' } },
        },
        CriticTraining: {
          type: 'object',
          properties: {
            id: { type: 'integer' },
            trigger: { type: 'string', enum: ['ratings', 'admin'] },
            startedAt: { type: 'string', format: 'date-time' },
            finishedAt: { type: ['string', 'null'], format: 'date-time' },
            outcome: { type: 'string', enum: ['running', 'accepted', 'rejected', 'failed'] },
            reason: { type: ['string', 'null'] },
            criticId: { type: ['integer', 'null'] },
            auc: { type: ['number', 'null'] },
            accuracy: { type: ['number', 'null'] },
            solutions: { type: 'integer' },
            ratings: { type: 'integer' },
          },
        },
        CriticStatus: {
          type: 'object',
          properties: {
            critic: { oneOf: [{ type: 'null' }, { type: 'object', description: 'Critic without model' }] },
            retrain: {
              type: 'object',
              properties: {
                enabled: { type: 'boolean', description: 'false with CROWDANIM_CRITIC_RETRAIN_RATINGS=0' },
                everyRatings: { type: 'integer' },
                minSolutions: { type: 'integer' },
                minVotes: { type: 'integer' },
                labelledSolutions: { type: 'integer' },
                ratingsSinceLast: { type: 'integer' },
                solutionsNeeded: { type: 'integer' },
                ratingsNeeded: { type: 'integer' },
                running: { type: 'boolean' },
              },
            },
            lastTraining: { oneOf: [{ type: 'null' }, ref('CriticTraining')] },
          },
        },
        RaterProfile: {
          type: 'object',
          properties: {
            raterId: { type: 'string' },
            displayName: { type: ['string', 'null'] },
            createdAt: { type: 'string', format: 'date-time' },
            simulated: { type: 'boolean' },
            banned: { type: 'boolean' },
            votes: { type: 'integer', description: 'votes that count in averages' },
            goldVotes: { type: 'integer' },
            goldAccuracy: { ...nullableNumber, description: 'share of gold checks answered with the known class' },
            reliability: { ...nullableNumber, description: 'balanced accuracy from the last reliability fit' },
            downWeighted: { type: 'boolean' },
            glitchFlags: { type: 'integer' },
            streak: { type: 'object', properties: { current: { type: 'integer' }, best: { type: 'integer' } }, description: 'consecutive UTC days with a vote' },
            agreement: {
              type: 'object',
              properties: { compared: { type: 'integer' }, agreed: { type: 'integer' }, rate: nullableNumber },
              description: 'votes on solutions with at least 2 other votes that side with those others\' class',
            },
            published: { type: 'integer' },
          },
        },
        RaterUpdate: bodySchema(raterUpdateSchema),
        Leaderboards: {
          type: 'object',
          properties: {
            contributors: {
              type: 'array',
              items: {
                type: 'object',
                properties: {
                  ...leaderboardName,
                  solutions: { type: 'integer' },
                  rated: { type: 'integer' },
                  good: { type: 'integer' },
                  bestScore: { type: 'number', description: 'best Wilson lower bound among their solutions' },
                },
              },
            },
            raters: {
              type: 'array',
              items: {
                type: 'object',
                properties: {
                  ...leaderboardName,
                  usefulVotes: { type: 'integer', description: 'counted votes that side with the weighted class' },
                  votes: { type: 'integer' },
                },
              },
            },
          },
        },
        AdminLogEntry: {
          type: 'object',
          properties: {
            id: { type: 'integer' },
            at: { type: 'string', format: 'date-time' },
            via: { type: 'string', enum: ['api', 'cli'] },
            action: { type: 'string' },
            target: { type: 'string' },
            detail: { type: 'object' },
          },
        },
        Task: {
          type: 'object',
          required: ['taskId', 'solutionId', 'expiresAt'],
          properties: { taskId: { type: 'integer' }, solutionId: { type: 'integer' }, expiresAt: { type: 'string', format: 'date-time' } },
        },
        VoteResult: { type: 'object', properties: { solutionId: { type: 'integer' }, ...aggregateProps } },
        Stats: {
          type: 'object',
          properties: {
            solutions: { type: 'integer' },
            raters: { type: 'integer' },
            ratings: { type: 'integer' },
            complete: { type: 'integer', description: 'solutions with at least targetVotes votes' },
            openTasks: { type: 'integer' },
            targetVotes: { type: 'integer' },
            simulation: { type: 'boolean', description: 'a simulated-crowd server (CROWDANIM_SIMULATION): every rater and rating is simulated' },
            simulatedRatings: { type: 'integer' },
          },
        },
      },
    },
    paths: {
      '/api/health': {
        get: {
          summary: 'liveness',
          responses: {
            200: {
              description: 'up',
              content: json({ type: 'object', properties: { ok: { const: true }, version: { type: 'string' } } }),
            },
          },
        },
      },
      '/api/raters': {
        post: {
          summary: 'create an anonymous rater',
          requestBody: {
            required: false,
            description: 'none for a person; { "simulated": true } on a simulated-crowd server (the only raters it admits)',
            content: json({ type: 'object', properties: { simulated: { type: 'boolean' } }, additionalProperties: false }),
          },
          responses: {
            201: {
              description: 'the rater and its bearer token (shown once)',
              content: json({ type: 'object', properties: { raterId: { type: 'string' }, token: { type: 'string' } } }),
            },
            403: errorResponse('a simulated rater on a normal server, or a person on a simulated-crowd server', ['simulation_disabled', 'simulation_server']),
            429: rateLimited,
          },
        },
      },
      '/api/raters/me': {
        get: {
          summary: 'the rater\'s own page: votes, gold accuracy, reliability, streak, agreement with the crowd',
          security: bearer,
          responses: { 200: { description: 'the profile', content: json(ref('RaterProfile')) }, 401: unauthorized, 429: rateLimited },
        },
        patch: {
          summary: 'set or remove the opt-in display name shown on leaderboards',
          security: bearer,
          requestBody: { required: true, content: json(ref('RaterUpdate')) },
          responses: {
            200: { description: 'the updated profile', content: json(ref('RaterProfile')) },
            400: errorResponse('malformed or an invalid name', ['invalid_json', 'invalid_request']),
            401: unauthorized,
            403: errorResponse('simulated raters have no names', ['forbidden']),
            429: rateLimited,
          },
        },
      },
      '/api/leaderboards': {
        get: {
          summary: 'top contributors (fair ranking of their solutions) and top raters (useful votes); rows of the caller are marked `you`',
          parameters: [limitParameter(10)],
          responses: { 200: { description: 'both boards', content: json(ref('Leaderboards')) }, 400: errorResponse('bad query', ['invalid_request']) },
        },
      },
      '/api/admin/solutions/{id}/gold': adminAction(
        'mark a solution as a gold check (known good or poor), or unmark it with null',
        idParameter('id', 'solution'),
        goldBodySchema,
        'solution',
      ),
      '/api/admin/solutions/{id}/hidden': adminAction(
        'hide a solution from the gallery and the rating queue, or show it again',
        idParameter('id', 'solution'),
        hiddenBodySchema,
        'solution',
      ),
      '/api/admin/raters/{raterId}/ban': adminAction(
        'ban a rater (no more tasks, votes or uploads; votes kept, weight 0 in the weighted estimate), or lift the ban',
        { name: 'raterId', in: 'path', required: true, schema: { type: 'string', format: 'uuid' } },
        banBodySchema,
        'rater',
      ),
      '/api/admin/reliability/refit': {
        post: {
          summary: 'refit the reliability-weighted estimates now (they also refresh every CROWDANIM_REFIT_S)',
          security: admin,
          responses: {
            200: {
              description: 'what the fit saw',
              content: json({
                type: 'object',
                properties: {
                  votes: { type: 'integer' },
                  raters: { type: 'integer' },
                  solutions: { type: 'integer' },
                  goldSolutions: { type: 'integer' },
                  downWeighted: { type: 'integer' },
                  iterations: { type: 'integer' },
                  ms: { type: 'number' },
                },
              }),
            },
            ...adminRefused,
          },
        },
      },
      '/api/admin/critic/retrain': {
        post: {
          summary: 'train the naturalness critic now (after any training under way); answers once it has finished. The new critic replaces the newest only if its AUC is at most 0.05 below',
          security: admin,
          responses: { 200: { description: 'the attempt: accepted, rejected (with why) or failed', content: json(ref('CriticTraining')) }, ...adminRefused },
        },
      },
      '/api/admin/log': {
        get: {
          summary: 'the newest admin actions',
          security: admin,
          parameters: [limitParameter(50)],
          responses: { 200: { description: 'newest first', content: json({ type: 'object', properties: { items: { type: 'array', items: ref('AdminLogEntry') } } }) }, ...adminRefused },
        },
      },
      '/api/solutions': {
        post: {
          summary: 'upload a solution; the server re-simulates it and requires the exact fitness',
          security: bearer,
          requestBody: { required: true, content: json(ref('Upload')) },
          responses: {
            201: {
              description: 'stored with the server\'s own fitness, terms and clip',
              content: json({ type: 'object', properties: { id: { type: 'integer' }, fitness: { type: 'number' }, terms: { type: 'object' } } }),
            },
            400: errorResponse('malformed', ['invalid_json', 'invalid_request']),
            401: unauthorized,
            403: errorResponse('the rater is banned', ['banned']),
            413: errorResponse('body too large', ['payload_too_large']),
            422: errorResponse('well-formed but invalid', ['invalid_config', 'unknown_skeleton', 'invalid_genome', 'unknown_parent', 'fitness_mismatch']),
            429: rateLimited,
            503: errorResponse('re-simulation not possible now; see Retry-After', ['server_busy', 'resimulation_timeout', 'resimulation_unavailable']),
          },
        },
        get: {
          summary: 'list solutions, one page at a time',
          parameters: [
            { name: 'skeleton', in: 'query', schema: { type: 'string' }, description: 'a skeleton id or short name (walker)' },
            { name: 'sort', in: 'query', schema: { type: 'string', enum: ['rating', 'fitness', 'recent'], default: 'rating' } },
            { name: 'limit', in: 'query', schema: { type: 'integer', minimum: 1, maximum: 100, default: 20 } },
            { name: 'cursor', in: 'query', schema: { type: 'string' }, description: 'nextCursor of the previous page' },
            {
              name: 'flagged',
              in: 'query',
              schema: { type: 'string', enum: ['exclude', 'include'], default: 'exclude' },
              description: 'include solutions flagged as glitches (hidden and gold ones are never listed)',
            },
          ],
          responses: {
            200: {
              description: 'a page; nextCursor is null on the last one',
              content: json({
                type: 'object',
                properties: { items: { type: 'array', items: ref('SolutionSummary') }, nextCursor: { type: ['string', 'null'] } },
              }),
            },
            400: errorResponse('bad query', ['invalid_request']),
          },
        },
      },
      '/api/solutions/{id}': {
        get: {
          summary: 'one solution',
          parameters: [idParameter('id', 'solution')],
          responses: { 200: { description: 'the solution', content: json(ref('Solution')) }, 404: errorResponse('no such solution', ['not_found']) },
        },
      },
      '/api/solutions/{id}/clip': {
        get: {
          summary: 'the recorded motion (core\'s binary clip format)',
          parameters: [idParameter('id', 'solution')],
          responses: { 200: { description: 'the clip', content: binary }, 404: errorResponse('no such solution', ['not_found']) },
        },
      },
      '/api/solutions/{id}/genome': {
        get: {
          summary: 'the genome: little-endian float32 values',
          parameters: [idParameter('id', 'solution')],
          responses: { 200: { description: 'the genome', content: binary }, 404: errorResponse('no such solution', ['not_found']) },
        },
      },
      '/api/solutions/{id}/poster.png': {
        get: {
          summary: 'one frame of the motion as a 1200 × 630 PNG (the Open Graph image of the solution page); never changes',
          parameters: [idParameter('id', 'solution')],
          responses: { 200: { description: 'the poster', content: { 'image/png': { schema: { type: 'string', format: 'binary' } } } }, 404: errorResponse('no such solution', ['not_found']) },
        },
      },
      '/api/solutions/{id}/animation.{format}': {
        get: {
          summary: 'the stored clip as an animation file: glTF 2.0 (the skeleton as nodes in the XY plane, one animation with translation and rotation per body, buffer embedded) or BVH (a joint per body, centimetres and degrees); never changes',
          parameters: [
            idParameter('id', 'solution'),
            { name: 'format', in: 'path', required: true, schema: { type: 'string', enum: ['gltf', 'bvh'] } },
          ],
          responses: {
            200: {
              description: 'the animation',
              content: { 'model/gltf+json': { schema: { type: 'object' } }, 'text/plain': { schema: { type: 'string' } } },
            },
            400: errorResponse('not an animation format (the message names them)', ['invalid_request']),
            404: errorResponse('no such solution', ['not_found']),
          },
        },
      },
      '/api/tasks': {
        post: {
          summary: 'the rater\'s open task, or a new one',
          security: bearer,
          responses: {
            201: { description: 'the task (the same one until it is rated or expires); a share CROWDANIM_GOLD_RATE are gold checks', content: json(ref('Task')) },
            204: { description: 'nothing is left for this rater' },
            401: unauthorized,
            403: errorResponse('the rater is banned', ['banned']),
            429: rateLimited,
          },
        },
      },
      '/api/tasks/{taskId}/rating': {
        post: {
          summary: 'rate the task\'s solution: 1 natural and life-like, 0 not',
          security: bearer,
          parameters: [idParameter('taskId', 'task')],
          requestBody: { required: true, content: json(ref('Vote')) },
          responses: {
            201: { description: 'recorded; the solution\'s new aggregate', content: json(ref('VoteResult')) },
            400: errorResponse('malformed', ['invalid_json', 'invalid_request']),
            401: unauthorized,
            403: errorResponse('the task was issued to another rater, or the rater is banned', ['forbidden', 'banned']),
            404: errorResponse('no such task', ['not_found']),
            409: errorResponse('already rated, or the lease expired', ['task_used', 'task_expired']),
            429: rateLimited,
          },
        },
      },
      '/api/critic': {
        get: {
          summary: 'the newest naturalness critic: model, held-out metrics, the ratings behind it (the server retrains it by itself; see /api/critic/status)',
          responses: {
            200: { description: 'the critic; `model` is what an ExperimentConfig takes as fitness.critic, named "critic-<id>"', content: json(ref('Critic')) },
            404: errorResponse('no critic trained yet (the message says what the first one waits for)', ['not_found']),
          },
        },
      },
      '/api/critic/status': {
        get: {
          summary: 'the newest critic (without its model), what the next automatic retraining waits for, and the last attempt',
          responses: { 200: { description: 'with or without a critic', content: json(ref('CriticStatus')) } },
        },
      },
      '/api/critic/{id}': {
        get: {
          summary: 'any stored critic, by the id GET /api/critic gives (a config\'s fitness.critic names it "critic-<id>"); never changes',
          parameters: [{ name: 'id', in: 'path', required: true, schema: { type: 'string', pattern: '^[1-9][0-9]{0,14}$' } }],
          responses: {
            200: { description: 'the critic', content: json(ref('Critic')) },
            404: errorResponse('no such critic', ['not_found']),
          },
        },
      },
      '/api/critic/model.json': {
        get: {
          summary: 'the newest critic as a tfjs LayersModel: tf.loadLayersModel("/api/critic/model.json"); userDefinedMetadata.critic says how to feed it',
          responses: {
            200: { description: 'model.json; its weightsManifest names weights.bin', content: json({ type: 'object' }) },
            404: errorResponse('no critic trained yet', ['not_found']),
          },
        },
      },
      '/api/critic/weights.bin': {
        get: {
          summary: 'the weights model.json names',
          responses: { 200: { description: 'little-endian float32 weights', content: binary }, 404: errorResponse('no critic trained yet', ['not_found']) },
        },
      },
      '/api/stats': {
        get: { summary: 'counts', responses: { 200: { description: 'counts', content: json(ref('Stats')) } } },
      },
      '/api/openapi.json': {
        get: { summary: 'this document', responses: { 200: { description: 'OpenAPI 3.1', content: json({ type: 'object' }) } } },
      },
      '/api/export/solutions': {
        get: {
          summary: 'every solution with its aggregates, streamed',
          parameters: [{ name: 'format', in: 'query', schema: { type: 'string', enum: ['json', 'csv'], default: 'json' } }],
          responses: {
            200: {
              description: 'a JSON array or CSV with a header row',
              content: { 'application/json': { schema: { type: 'array', items: { type: 'object' } } }, 'text/csv': { schema: { type: 'string' } } },
            },
          },
        },
      },
      '/api/export/votes': {
        get: {
          summary: 'every vote (pseudonymous rater, solution, value, time), streamed',
          parameters: [{ name: 'format', in: 'query', schema: { type: 'string', enum: ['json', 'csv'], default: 'json' } }],
          responses: {
            200: {
              description: 'a JSON array or CSV with a header row',
              content: { 'application/json': { schema: { type: 'array', items: { type: 'object' } } }, 'text/csv': { schema: { type: 'string' } } },
            },
          },
        },
      },
    },
  };
}
