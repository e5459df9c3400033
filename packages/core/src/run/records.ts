import { z } from 'zod';
import type { FitnessTerms } from '../fitness/terms.js';

/** A run's stored records, shared by checkpoints (run.ts) and result files (result-file.ts); zod only, for pages that validate without simulating. */
export const termsSchema = z.record(z.string(), z.number()) as unknown as z.ZodType<FitnessTerms>;

/** One stored best solution, as in a checkpoint's hall of fame and a result file. */
export const bestSolutionSchema = z.object({
  genome: z.string(),
  fitness: z.number(),
  terms: termsSchema,
  generation: z.int(),
  scenarios: z.array(z.object({ fitness: z.number(), terms: termsSchema, steps: z.int(), terminated: z.boolean() })).optional(),
});

/** A run's per-generation figures, as a checkpoint and a result file hold them. */
export const generationStatsSchema = z.object({
  generation: z.int(),
  best: z.number(),
  mean: z.number(),
  std: z.number(),
  diversity: z.number(),
  evaluations: z.int(),
});
