import { z } from 'zod';
import { SOLUTION_SORTS } from '../repositories/solutions.js';
import { UPLOAD_SOURCES } from '../services/solutions.js';

/** The HTTP API's request shapes (zod), shared by the routes and the OpenAPI document. */

export const uploadBodySchema = z.object({
  /** An ExperimentConfig; core's schema validates it (422 when it is invalid). */
  config: z.record(z.string(), z.unknown(), 'expected an ExperimentConfig object'),
  genome: z
    .string('expected a base64 string')
    .min(1)
    .regex(/^[A-Za-z0-9+/]*={0,2}$/, 'expected base64 (A-Z a-z 0-9 + /, = padding)'),
  fitness: z.number('expected a number'),
  parentId: z.int().positive().optional(),
  generation: z.int().nonnegative().max(1_000_000).optional(),
  source: z.enum(UPLOAD_SOURCES).optional(),
});

/** A path id: a positive integer of at most 15 digits, else undefined. */
const positiveId = (text: string): number | undefined => (/^[1-9][0-9]{0,14}$/.test(text) ? Number(text) : undefined);

/** An `:id` path parameter: a positive integer, else 404 ("not a <what> id"). */
const idParams = (what: string) =>
  z.object({ id: z.string() }).transform((p, ctx) => {
    const id = positiveId(p.id);
    if (id === undefined) {
      ctx.addIssue({ code: 'custom', message: `not a ${what} id` });
      return z.NEVER;
    }
    return { id };
  });

export const solutionIdParams = idParams('solution');
/** GET /api/critic/:id: the id GET /api/critic gives (a critic's model is named "critic-<id>"). */
export const criticIdParams = idParams('critic');

/** GET /api/solutions/:id/animation.:format: the id here (404); the format in the export, which names the formats in its 400. */
export const animationParams = z.object({ id: z.string(), format: z.string() }).transform((p, ctx) => {
  const id = positiveId(p.id);
  if (id === undefined) {
    ctx.addIssue({ code: 'custom', message: 'not a solution id' });
    return z.NEVER;
  }
  return { id, format: p.format };
});

export const taskIdParams = z.object({ taskId: z.string() }).transform((p, ctx) => {
  const taskId = /^[1-9][0-9]{0,14}$/.test(p.taskId) ? Number(p.taskId) : NaN;
  if (Number.isNaN(taskId)) {
    ctx.addIssue({ code: 'custom', message: 'not a task id' });
    return z.NEVER;
  }
  return { taskId };
});

export const listQuerySchema = z.object({
  skeleton: z.string().min(1).max(100).optional(),
  sort: z.enum(SOLUTION_SORTS).default('rating'),
  limit: z
    .string()
    .regex(/^[0-9]{1,4}$/, 'expected a whole number')
    .transform(Number)
    .pipe(z.int().min(1).max(100))
    .default(20),
  cursor: z.string().min(1).max(400).optional(),
  /** `include` keeps solutions flagged as glitches (left out by default). */
  flagged: z.enum(['include', 'exclude'], 'expected "include" or "exclude"').default('exclude'),
});

/** POST /api/raters: no body for a person; `{ "simulated": true }` on a simulated-crowd server. */
export const raterBodySchema = z.object({ simulated: z.boolean().optional() }).strict().optional();

export const voteBodySchema = z.object({
  value: z.union([z.literal(0), z.literal(1)], 'expected 0 or 1'),
  /** The motion exploits the physics (flying, jittering through the ground). */
  glitch: z.boolean('expected true or false').optional(),
});

/** 2-32 characters: letters, digits, spaces and . _ - (no markup, no control characters), starting with a letter or digit. */
export const DISPLAY_NAME = /^[\p{L}\p{N}](?:[\p{L}\p{N} ._-]*[\p{L}\p{N}._-])?$/u;

export const raterUpdateSchema = z
  .object({
    displayName: z
      .string('expected a string or null')
      .trim()
      .min(2, 'a display name has 2 to 32 characters')
      .max(32, 'a display name has 2 to 32 characters')
      .regex(DISPLAY_NAME, 'a display name may hold letters, digits, spaces and . _ - only, starting with a letter or digit')
      .refine((name) => !/^anonymous\b/i.test(name), 'names starting with "anonymous" are reserved for raters without a name')
      .nullable(),
  })
  .strict();

const limitQuery = (fallback: number) =>
  z
    .string()
    .regex(/^[0-9]{1,3}$/, 'expected a whole number')
    .transform(Number)
    .pipe(z.int().min(1).max(100))
    .default(fallback);

export const leaderboardQuerySchema = z.object({ limit: limitQuery(10) });

export const raterIdParams = z.object({ raterId: z.uuid() });

export const goldBodySchema = z.object({ label: z.enum(['good', 'poor'], 'expected "good", "poor" or null').nullable() }).strict();
export const hiddenBodySchema = z.object({ hidden: z.boolean('expected true or false') }).strict();
export const banBodySchema = z.object({ banned: z.boolean('expected true or false') }).strict();
export const adminLogQuerySchema = z.object({ limit: limitQuery(50) });

export const exportQuerySchema = z.object({
  format: z.enum(['csv', 'json']).default('json'),
});
