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

export const solutionIdParams = z.object({ id: z.string() }).transform((p, ctx) => {
  const id = /^[1-9][0-9]{0,14}$/.test(p.id) ? Number(p.id) : NaN;
  if (Number.isNaN(id)) {
    ctx.addIssue({ code: 'custom', message: 'not a solution id' });
    return z.NEVER;
  }
  return { id };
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
});

/** POST /api/raters: no body for a person; `{ "simulated": true }` on a simulated-crowd server. */
export const raterBodySchema = z.object({ simulated: z.boolean().optional() }).strict().optional();

export const voteBodySchema = z.object({
  value: z.union([z.literal(0), z.literal(1)], 'expected 0 or 1'),
});

export const exportQuerySchema = z.object({
  format: z.enum(['csv', 'json']).default('json'),
});
