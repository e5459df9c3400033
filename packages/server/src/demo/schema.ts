import { z } from 'zod';

/** The committed demo set (demo/solutions.json), written by `pnpm seed:demo` (packages/worker/src/cli/seed-demo.ts). */
export const DEMO_SET_VERSION = 1;

export const demoSolutionSchema = z
  .object({
    /** A short human label, e.g. "walker, walk preset, DE seed 1". */
    name: z.string().min(1),
    skeleton: z.string().min(1),
    /** The full parsed ExperimentConfig of the run that found it. */
    config: z.record(z.string(), z.unknown()),
    /** Base64 of the little-endian float32 genome. */
    genome: z.string().min(1),
    fitness: z.number(),
    generation: z.int().nonnegative(),
    /** A gold check's known class: the server marks it when it loads the set. */
    gold: z.enum(['good', 'poor']).optional(),
    /**
     * What the motion promises (e.g. walks 10 m without falling, on its feet,
     * without a crouch); the demo set's test re-simulates it and holds it to
     * this, the gait figures read by core's gait report.
     */
    claim: z
      .object({
        minDistance: z.number(),
        noFall: z.boolean(),
        /** No body but the feet touches the ground. */
        onFeet: z.boolean().optional(),
        /** The pelvis's mean height over its standing height, at least. */
        minPelvisHeight: z.number().optional(),
      })
      .strict()
      .optional(),
  })
  .strict();

export const demoSetSchema = z
  .object({
    version: z.literal(DEMO_SET_VERSION),
    /** The command that remakes this file. */
    command: z.string(),
    solutions: z.array(demoSolutionSchema),
  })
  .strict();

export type DemoSolution = z.infer<typeof demoSolutionSchema>;
export type DemoSet = z.infer<typeof demoSetSchema>;
