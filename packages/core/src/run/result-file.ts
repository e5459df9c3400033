import { z } from 'zod';
import { bestSolutionSchema, generationStatsSchema } from './records.js';

/**
 * A run's result file: what `pnpm batch --out` writes and the studio
 * downloads (its "Download run result") and opens again ("Open a run
 * result"). Only what the run determines, so an interrupted and resumed run
 * writes the same bytes. `gait` is the best's gait report
 * (src/gait/report.ts) or null.
 */
export const RESULT_FILE_FORMAT = 'crowdanim-batch-result';
export const RESULT_FILE_VERSION = 1;

export const resultFileSchema = z
  .object({
    format: z.literal(RESULT_FILE_FORMAT, { error: `not a run result file (its "format" is not "${RESULT_FILE_FORMAT}")` }),
    version: z.literal(RESULT_FILE_VERSION, { error: `a run result file of another version (this one reads version ${RESULT_FILE_VERSION})` }),
    config: z.unknown(),
    history: z.array(generationStatsSchema),
    best: bestSolutionSchema.nullable(),
    top: z.array(bestSolutionSchema),
    gait: z.unknown(),
  })
  .loose();
export type ResultFile = z.infer<typeof resultFileSchema>;
