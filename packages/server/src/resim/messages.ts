import { z } from 'zod';

const bytes = z.custom<Uint8Array>((value) => value instanceof Uint8Array, 'expected a Uint8Array');

/**
 * The messages between the pool (main thread) and a re-simulation worker,
 * validated with zod on both ends.
 */
export const jobMessageSchema = z
  .object({
    type: z.literal('job'),
    id: z.int().nonnegative(),
    /** An ExperimentConfig (core validates it again). */
    config: z.unknown(),
    /** The genome as little-endian float32 bytes. */
    genome: bytes,
  })
  .strict();
export type JobMessage = z.infer<typeof jobMessageSchema>;

export const readyMessageSchema = z.object({ type: z.literal('ready') }).strict();

export const resultMessageSchema = z
  .object({
    type: z.literal('result'),
    id: z.int().nonnegative(),
    fitness: z.number(),
    terms: z.record(z.string(), z.number()),
    clip: bytes,
    steps: z.int().nonnegative(),
    /** Time the episode took in the worker (ms). */
    ms: z.number().nonnegative(),
  })
  .strict();

/** The episode itself threw (a config or genome core refuses). */
export const failureMessageSchema = z
  .object({ type: z.literal('failure'), id: z.int().nonnegative(), message: z.string() })
  .strict();

export const workerMessageSchema = z.discriminatedUnion('type', [readyMessageSchema, resultMessageSchema, failureMessageSchema]);
export type WorkerMessage = z.infer<typeof workerMessageSchema>;

export const workerDataSchema = z
  .object({
    /** URL of the worker's TypeScript module (worker.ts), imported by threads/bootstrap.mjs. */
    entry: z.string(),
    /** Episodes to run before reporting ready, so the first real job runs on warm code. */
    warmup: z.int().nonnegative(),
  })
  .strict();
export type WorkerData = z.infer<typeof workerDataSchema>;
