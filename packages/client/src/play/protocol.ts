import { z } from 'zod';

/**
 * Messages between the play page (/play/:id) and its worker, which owns the
 * live run (core's LiveEpisode) and steps it at 60 Hz: the page only draws
 * the poses it streams and sends what the person does. Both ends validate
 * every message with these schemas.
 */

const finite = z.number().finite();
const float32s = z.custom<Float32Array>((v) => v instanceof Float32Array, 'a Float32Array');
const bytes = z.custom<Uint8Array>((v) => v instanceof Uint8Array, 'a Uint8Array');

/** Page -> play worker. */
export const toPlayWorkerSchema = z.discriminatedUnion('type', [
  /** A run of this solution (config JSON, genome bytes) on `terrain` (a core Terrain, validated in the worker; omitted: the config's first scenario's). */
  z.object({ type: z.literal('start'), config: z.unknown(), genome: bytes, terrain: z.unknown().optional() }).strict(),
  /** An impulse (N·s) at a body's centre of mass, before the next step. */
  z.object({ type: z.literal('push'), body: z.number().int().min(0), x: finite, y: finite }).strict(),
  /** A box dropped on the character (over its pelvis) or in its way (on the ground ahead). */
  z.object({ type: z.literal('box'), where: z.enum(['on', 'ahead']) }).strict(),
  /** The run again from its start on the same ground, without the person's pushes and boxes. */
  z.object({ type: z.literal('reset') }).strict(),
  /** The run again from its start with the recorded pushes and boxes at their steps. */
  z.object({ type: z.literal('replay') }).strict(),
  /** Simulated seconds per second: 1 real time, less slow motion. */
  z.object({ type: z.literal('speed'), rate: z.number().min(0.05).max(1) }).strict(),
  z.object({ type: z.literal('pause'), paused: z.boolean() }).strict(),
]);
export type ToPlayWorker = z.infer<typeof toPlayWorkerSchema>;

export const liveStatusSchema = z
  .object({
    step: z.number().int().min(0),
    standing: z.boolean(),
    fellAt: finite.optional(),
    pushes: z.number().int().min(0),
    survived: z.number().int().min(0),
    lastPush: z.enum(['none', 'pending', 'recovered', 'fell']),
  })
  .strict();
export type PlayStatus = z.infer<typeof liveStatusSchema>;

/** Play worker -> page. */
export const fromPlayWorkerSchema = z.discriminatedUnion('type', [
  /** A run started (start, reset or replay): `replaying` when it replays the recorded session. */
  z.object({ type: z.literal('started'), run: z.number().int(), replaying: z.boolean(), events: z.number().int().min(0) }).strict(),
  /**
   * The run after step `status.step`: per body x, y (m) and angle from spawn
   * (rad); per box x, y, angle, edge; physics steps per second over the last
   * second; while replaying, whether every step so far matched the recorded run.
   */
  z
    .object({
      type: z.literal('frame'),
      run: z.number().int(),
      poses: float32s,
      boxes: float32s,
      status: liveStatusSchema,
      stepsPerSecond: finite,
      replayMatches: z.boolean().optional(),
    })
    .strict(),
  z.object({ type: z.literal('error'), message: z.string() }).strict(),
]);
export type FromPlayWorker = z.infer<typeof fromPlayWorkerSchema>;
