import { z } from 'zod';
import { documented } from './documented.js';
import { ANIMATION_FORMATS, CYCLE_VARIANTS, EXPORT_FORMATS, GOLD_LABELS, SOLUTION_SORTS, UPLOAD_SOURCES } from './enums.js';

/**
 * The HTTP API's requests: bodies, query strings and path parameters as zod
 * schemas. The server validates every request with these (a bad body or
 * query is 400 `invalid_request` naming the field; a path parameter that
 * cannot name anything is 404), and openapi.ts documents them.
 */

/** The largest id a path takes: 15 digits, exact as a double. */
export const MAX_ID = 999_999_999_999_999;
const ID_TEXT = /^[1-9][0-9]{0,14}$/;

/** A positive integer id in a path (text there; anything else is 404). */
const pathId = (what: string) =>
  documented(z.string().regex(ID_TEXT, `not a ${what} id`).transform(Number), {
    type: 'integer',
    minimum: 1,
    maximum: MAX_ID,
    description: `the ${what}'s id`,
  });

/** A whole number in a query string, in [1, max]; absent means `fallback`. */
const limitQuery = (fallback: number, max = 100) =>
  documented(
    z
      .string()
      .regex(/^[0-9]{1,4}$/, 'expected a whole number')
      .transform(Number)
      .pipe(z.int().min(1).max(max))
      .default(fallback),
    { type: 'integer', minimum: 1, maximum: max, default: fallback },
  );

export const solutionIdParams = z.object({ id: pathId('solution') });
/** GET /api/critic/:id: the id GET /api/critic gives (its model is named "critic-<id>"). */
export const criticIdParams = z.object({ id: pathId('critic') });
export const taskIdParams = z.object({ taskId: pathId('task') });
export const raterIdParams = z.object({ raterId: z.uuid() });

/** GET /api/solutions/:id/animation.:format: any other format is 400 naming gltf, bvh and dragonbones (the export decides, so its message lists what it writes). */
export const animationParams = z.object({
  id: pathId('solution'),
  format: documented(z.string(), { type: 'string', enum: [...ANIMATION_FORMATS] }),
});

/** GET /api/solutions/:id/animation.:format?cycle=: the whole clip (default), or its gait cycle with root motion or in place (400 naming the three otherwise). */
export const animationQuerySchema = z.object({
  cycle: z.enum(CYCLE_VARIANTS, `expected one of ${CYCLE_VARIANTS.join(', ')}`).default('whole'),
});

/** Base64 with its padding: A-Z a-z 0-9 + /, then at most two =. */
export const BASE64_PATTERN = /^[A-Za-z0-9+/]*={0,2}$/;

/**
 * Canonical base64 of whole float32 values (a multiple of 4 bytes): groups
 * of 16 characters (12 bytes), then 4 bytes (`…==`) or 8 bytes (`…=`) with
 * the unused bits zero. What a genome upload must be.
 */
export const FLOAT32_BASE64_PATTERN = /^(?:[A-Za-z0-9+/]{16})*(?:[A-Za-z0-9+/]{5}[AQgw]==|[A-Za-z0-9+/]{10}[AEIMQUYcgkosw048]=)?$/;

const CURSOR_NUMBER = String.raw`-?(?:0|[1-9][0-9]{0,20})(?:\.[0-9]{1,25})?(?:e[+-]?[0-9]{1,3})?`;
/** An id: below 10^15, a safe integer and a BIGINT. */
const CURSOR_ID = String.raw`(?:0|[1-9][0-9]{0,14})`;
/** A vote count: below 10^9, within PostgreSQL's INTEGER. */
const CURSOR_COUNT = String.raw`(?:0|[1-9][0-9]{0,8})`;

/**
 * A page cursor: the key columns of the last row shown,
 * `wilson_votes_fitness_id_comparison` (numbers as JavaScript writes them;
 * `comparison` the Bradley–Terry score, `-1e9` without one). Any cursor of
 * this form is valid for every sort: a page starts after that position in
 * the sort's order. The four-part form of servers before pair votes is
 * still valid (its comparison key is `-1e9`).
 */
export const CURSOR_PATTERN = new RegExp(`^${CURSOR_NUMBER}_${CURSOR_COUNT}_${CURSOR_NUMBER}_${CURSOR_ID}(?:_${CURSOR_NUMBER})?$`);

/** POST /api/solutions. */
export const uploadBodySchema = z
  .object({
    /** An ExperimentConfig; core's schema validates it (422 invalid_config when it is invalid). */
    config: documented(z.record(z.string(), z.unknown(), 'expected an ExperimentConfig object'), { $ref: '#/components/schemas/ExperimentConfig' }),
    genome: z
      .string('expected a base64 string')
      .min(8, 'expected the base64 of at least one float32 value (8 characters)')
      .regex(FLOAT32_BASE64_PATTERN, 'expected canonical base64 of whole float32 values (A-Z a-z 0-9 + /, a multiple of 4 bytes, = padding)')
      .describe('Canonical base64 of the little-endian float32 genome, a multiple of 4 bytes. Its length must also be the one the config\'s network implies, which a schema cannot say: 422 invalid_genome otherwise, naming both lengths.'),
    fitness: z.number('expected a number').describe('What the client\'s own simulation scored; the server re-simulates and requires it exactly (422 fitness_mismatch).'),
    parentId: z.int().min(1).max(MAX_ID).optional(),
    generation: z.int().nonnegative().max(1_000_000).optional(),
    source: z.enum(UPLOAD_SOURCES).optional(),
  })
  .meta({ id: 'Upload' });

export const listQuerySchema = z.object({
  skeleton: z.string().min(1).max(100).optional().describe('A skeleton id or its short name (walker).'),
  sort: z.enum(SOLUTION_SORTS).default('rating'),
  limit: limitQuery(20),
  cursor: z
    .string()
    .max(200)
    .regex(CURSOR_PATTERN, 'expected a cursor wilson_votes_fitness_id_comparison, as nextCursor gives')
    .optional()
    .describe('nextCursor of the previous page: `wilson_votes_fitness_id_comparison`, the last row\'s key columns. Any cursor of this form is valid for every sort (the page starts after that position in the sort\'s order).'),
  flagged: z.enum(['include', 'exclude'], 'expected "include" or "exclude"').default('exclude').describe('`include` keeps solutions flagged as glitches (left out by default; hidden and gold ones are never listed).'),
});

/** POST /api/tasks: `ahead=1` asks for the task after the open one, to fetch its clip while the open one is answered; `pairs=1` says the client can show pair tasks. */
export const taskQuerySchema = z.object({
  ahead: z
    .enum(['0', '1'], 'expected 0 or 1')
    .default('0')
    .describe("`1`: the task after the rater's open one, a second open task on another solution (created when there is none; a rater holds at most two), so a client can fetch the next clip while the rater answers the current one. Without it the call gives the oldest open task."),
  pairs: z
    .enum(['0', '1'], 'expected 0 or 1')
    .default('0')
    .describe('`1`: this client can show pair tasks ("which of these two is more natural?"); a share CROWDANIM_PAIR_SHARE of its new tasks are pairs. Without it every task is a single solution, as for clients that predate pairs.'),
});

/** POST /api/raters: no body for a person; `{ "simulated": true }` on a simulated-crowd server. */
export const raterBodySchema = z.object({ simulated: z.boolean().optional() }).strict().optional();

/** On a pair task: the more natural side, or `tie` ("can't tell"). */
export const PAIR_CHOICES = ['left', 'right', 'tie'] as const;
export type PairChoice = (typeof PAIR_CHOICES)[number];

/**
 * POST /api/tasks/:taskId/rating. On a single task `value`: 1 natural and
 * life-like, 0 not (`glitch` flags a physics exploit). On a pair task
 * `choice`: the more natural of the two, or `tie`. Exactly one of the two;
 * the wrong one for the task's kind is 409 wrong_task_kind.
 */
export const voteBodySchema = z
  .object({
    value: z.union([z.literal(0), z.literal(1)], 'expected 0 or 1').optional().describe('On a single task: 1 natural and life-like, 0 not.'),
    glitch: z.boolean('expected true or false').optional().describe('On a single task: the motion exploits the physics (flying, jittering through the ground).'),
    choice: z.enum(PAIR_CHOICES, 'expected left, right or tie').optional().describe('On a pair task: the more natural side, or tie when the rater cannot tell.'),
  })
  .strict()
  .refine((vote) => (vote.value === undefined) !== (vote.choice === undefined), {
    message: 'give value (0 or 1) for a single task or choice (left, right or tie) for a pair task: exactly one of the two',
  })
  .refine((vote) => vote.glitch === undefined || vote.choice === undefined, { message: 'glitch goes with value on a single task, not with choice' })
  .meta({ id: 'Vote' });

/** 2-32 characters: letters, digits, spaces and . _ - (no markup, no control characters), starting with a letter or digit. */
export const DISPLAY_NAME = /^[\p{L}\p{N}](?:[\p{L}\p{N} ._-]*[\p{L}\p{N}._-])?$/u;

/** PATCH /api/raters/me. */
export const raterUpdateSchema = z
  .object({
    /** null removes the name (and the rater from named leaderboard rows). Names starting with "anonymous" are reserved. */
    displayName: z
      .string('expected a string or null')
      .trim()
      .min(2, 'a display name has 2 to 32 characters')
      .max(32, 'a display name has 2 to 32 characters')
      .regex(DISPLAY_NAME, 'a display name may hold letters, digits, spaces and . _ - only, starting with a letter or digit')
      .refine((name) => !/^anonymous\b/i.test(name), 'names starting with "anonymous" are reserved for raters without a name')
      .nullable(),
  })
  .strict()
  .meta({ id: 'RaterUpdate' });

export const leaderboardQuerySchema = z.object({ limit: limitQuery(10) });

export const goldBodySchema = z.object({ label: z.enum(GOLD_LABELS, 'expected "good", "poor" or null').nullable() }).strict();
export const hiddenBodySchema = z.object({ hidden: z.boolean('expected true or false') }).strict();
export const banBodySchema = z.object({ banned: z.boolean('expected true or false') }).strict();
export const adminLogQuerySchema = z.object({ limit: limitQuery(50) });

export const exportQuerySchema = z.object({ format: z.enum(EXPORT_FORMATS).default('json') });
