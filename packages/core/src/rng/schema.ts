/** zod schema of RngState, so checkpoints can validate a stored generator before restoring it. */
import { z } from 'zod';
import type { RngState } from './types.js';

const MAX_UINT32 = 0xffffffff;

const uint32 = z.number().int().min(0).max(MAX_UINT32);
const words = z.tuple([uint32, uint32, uint32, uint32]);

export const rngStateSchema: z.ZodType<RngState> = z.discriminatedUnion('kind', [
  z.strictObject({ kind: z.literal('builtin') }),
  z.strictObject({ kind: z.literal('seeded'), words }),
  z.strictObject({
    kind: z.literal('chaos'),
    // Degenerate points (0, 0.5, 0.75, 1) are allowed: the generator re-seeds from `perturb`.
    x: z.number().min(0).max(1),
    perturb: words,
    steps: z.number().int().min(0).max(Number.MAX_SAFE_INTEGER),
  }),
]);
