import { FITNESS_TERM_IDS, type FitnessTermId } from '@crowdanim/core/schema';
import { z } from 'zod';

/**
 * Messages between an evaluation pool and its workers (Web Workers or
 * worker_threads alike). Both ends validate what they receive.
 *
 * Genomes travel as one Float32Array holding `count` genomes back to back,
 * which structured cloning copies in one go.
 */
const termsSchema = z.record(z.enum(FITNESS_TERM_IDS as [FitnessTermId, ...FitnessTermId[]]), z.number());

export const toWorkerSchema = z.discriminatedUnion('type', [
  z.object({
    type: z.literal('configure'),
    /** A parsed ExperimentConfig (its initialPopulation is not needed and may be empty). */
    config: z.unknown(),
    configId: z.int(),
  }),
  z.object({
    type: z.literal('evaluate'),
    jobId: z.int(),
    configId: z.int(),
    count: z.int().min(1),
    genomes: z.instanceof(Float32Array),
    /** Return each episode's encoded clip too. */
    recordClip: z.boolean(),
  }),
]);
export type ToWorker = z.infer<typeof toWorkerSchema>;

export const evaluationResultSchema = z.object({
  fitness: z.number(),
  terms: termsSchema,
  steps: z.int(),
  terminated: z.boolean(),
  clip: z.instanceof(Uint8Array).optional(),
  /** Per scenario, when the config lists scenarios (core's EpisodeResult.scenarios). */
  scenarios: z.array(z.object({ fitness: z.number(), terms: termsSchema, steps: z.int(), terminated: z.boolean() })).optional(),
});
export type WorkerEvaluation = z.infer<typeof evaluationResultSchema>;

export const fromWorkerSchema = z.discriminatedUnion('type', [
  z.object({ type: z.literal('ready') }),
  z.object({ type: z.literal('configured'), configId: z.int() }),
  z.object({ type: z.literal('result'), jobId: z.int(), results: z.array(evaluationResultSchema) }),
  z.object({ type: z.literal('failed'), jobId: z.int().nullable(), message: z.string() }),
]);
export type FromWorker = z.infer<typeof fromWorkerSchema>;

