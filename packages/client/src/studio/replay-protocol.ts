import { z } from 'zod';

/** Page -> replay worker: run this genome's episode under this config (both validated again in the worker). */
export const toReplayWorkerSchema = z.object({ type: z.literal('replay'), requestId: z.number().int(), config: z.unknown(), genome: z.string() }).strict();
export type ToReplayWorker = z.infer<typeof toReplayWorkerSchema>;

/** Replay worker -> page: the episode's clip (core's encoding), fitness and terms, or why it could not run. */
export const fromReplayWorkerSchema = z.discriminatedUnion('type', [
  z.object({ type: z.literal('result'), requestId: z.number().int(), clip: z.instanceof(Uint8Array), fitness: z.number(), terms: z.record(z.string(), z.number()) }).strict(),
  z.object({ type: z.literal('error'), requestId: z.number().int(), message: z.string() }).strict(),
]);
export type FromReplayWorker = z.infer<typeof fromReplayWorkerSchema>;
