import { z } from 'zod';

/** Page -> drop-test worker: try this skeleton (validated again in the worker). */
export const toDropWorkerSchema = z.object({ type: z.literal('drop'), requestId: z.number().int(), spec: z.unknown() }).strict();
export type ToDropWorker = z.infer<typeof toDropWorkerSchema>;

/** Drop-test worker -> page. */
export const fromDropWorkerSchema = z.discriminatedUnion('type', [
  z.object({ type: z.literal('result'), requestId: z.number().int(), clip: z.instanceof(Uint8Array), summary: z.string(), standsHeld: z.boolean(), standsLimp: z.boolean() }).strict(),
  z.object({ type: z.literal('error'), requestId: z.number().int(), message: z.string() }).strict(),
]);
export type FromDropWorker = z.infer<typeof fromDropWorkerSchema>;
