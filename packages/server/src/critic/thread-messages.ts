import { criticModelSchema } from '@crowdanim/core';
import { z } from 'zod';

const bytes = z.custom<Uint8Array>((value) => value instanceof Uint8Array, 'expected a Uint8Array');

/** The job a critic-training thread gets in its workerData (a CriticTrainingJob). */
export const trainingJobSchema = z
  .object({
    seed: z.int(),
    epochs: z.int().positive().optional(),
    // voteCount 0: labelled by pair votes only.
    rated: z.array(z.object({ id: z.int().positive(), config: z.string(), clip: bytes, voteSum: z.int().nonnegative(), voteCount: z.int().nonnegative() }).strict()),
    pairs: z.array(z.object({ left: z.int().positive(), right: z.int().positive(), choice: z.enum(['left', 'right', 'tie']) }).strict()),
    solutions: z.array(z.object({ id: z.int().positive(), config: z.string(), clip: bytes }).strict()),
    incumbent: z.object({ id: z.int().positive(), model: z.string(), learnedFrom: z.array(z.int().positive()) }).strict().optional(),
  })
  .strict();

export const trainingWorkerDataSchema = z.object({ entry: z.string(), job: trainingJobSchema }).strict();

/** What the thread posts back: a ComputedCritic, or why training failed. */
export const trainingResultSchema = z.discriminatedUnion('type', [
  z
    .object({
      type: z.literal('trained'),
      model: criticModelSchema,
      // auc null when the binary labels are of one class (or none), pairAccuracy null without held-out pairs: the retrainer rejects a critic with neither.
      metrics: z
        .object({
          auc: z.number().nullable(),
          accuracy: z.number(),
          trainSamples: z.int(),
          heldOutSamples: z.int(),
          folds: z.int(),
          binarySamples: z.int(),
          pairAccuracy: z.number().nullable(),
          trainPairs: z.int(),
          heldOutPairs: z.int(),
        })
        .strict(),
      modelJson: z.record(z.string(), z.unknown()),
      weights: bytes,
      views: z.array(z.tuple([z.int().positive(), z.number(), z.number()])),
      ratings: z.int().nonnegative(),
      solutions: z.int().nonnegative(),
      comparison: z
        .union([
          z.object({ incumbentId: z.int().positive(), solutions: z.int().positive(), auc: z.number().min(0).max(1), incumbentAuc: z.number().min(0).max(1) }).strict(),
          z
            .object({
              incumbentId: z.int().positive(),
              solutions: z.int().positive(),
              pairs: z.int().positive(),
              pairAccuracy: z.number().min(0).max(1),
              incumbentPairAccuracy: z.number().min(0).max(1),
            })
            .strict(),
        ])
        .nullable(),
    })
    .strict(),
  z.object({ type: z.literal('failed'), message: z.string() }).strict(),
]);
export type TrainingResultMessage = z.infer<typeof trainingResultSchema>;
