import { decodeClip, encodeClip, type DecodedClip } from '@crowdanim/core/clip';
import { z } from 'zod';
import type { Scene } from '../clip/scene';
import { sceneWorld } from '../clip/world';
import { exportOptionsSchema } from './plan';

/**
 * The export worker's messages, checked with zod on both sides. The page
 * sends one `start` (the scene: the clip in core's binary format, which
 * decodeClip checks, and how its bodies look); the worker answers with
 * `progress` after every frame and one `done` (the files) or `error`. A
 * job is one worker: the page terminates it to cancel.
 */

const bodyViewSchema = z.object({
  name: z.string(),
  shape: z.enum(['box', 'capsule']),
  width: z.number().nonnegative(),
  height: z.number().nonnegative(),
  radius: z.number().nonnegative(),
  spawnAngle: z.number(),
  side: z.enum(['left', 'right', 'centre']),
});

export const sceneMessageSchema = z.object({
  clip: z.instanceof(Uint8Array),
  bodies: z.array(bodyViewSchema),
  pelvis: z.number().int().min(0),
  viewHeight: z.number().positive(),
  paintOrder: z.array(z.number().int().min(0)),
  character: z.string(),
});
export type SceneMessage = z.infer<typeof sceneMessageSchema>;

export const toExportWorkerSchema = z.object({
  type: z.literal('start'),
  solution: z.union([z.number().int(), z.string().regex(/^[A-Za-z0-9_-]{1,40}$/)]),
  scene: sceneMessageSchema,
  options: exportOptionsSchema,
});
export type ToExportWorker = z.infer<typeof toExportWorkerSchema>;

const fileSchema = z.object({ name: z.string(), type: z.string(), blob: z.instanceof(Blob) });

export const fromExportWorkerSchema = z.discriminatedUnion('type', [
  z.object({ type: z.literal('progress'), done: z.number().int().min(0), total: z.number().int().min(0) }),
  z.object({ type: z.literal('done'), files: z.array(fileSchema) }),
  z.object({ type: z.literal('error'), message: z.string() }),
]);
export type FromExportWorker = z.infer<typeof fromExportWorkerSchema>;

/** A clip in core's binary format again (the decoded values are float32 already, so nothing changes). */
export function clipBytes(clip: DecodedClip): Uint8Array {
  const bodies = clip.bodyNames.length;
  const flat = new Float32Array(clip.frames.length * bodies * 3);
  let o = 0;
  for (const frame of clip.frames) {
    for (let b = 0; b < bodies; b++) {
      const pose = frame[b] ?? [0, 0, 0];
      flat[o++] = pose[0];
      flat[o++] = pose[1];
      flat[o++] = pose[2];
    }
  }
  return encodeClip(clip.skeleton, clip.bodyNames, clip.fps, flat, clip.frames.length, clip.world);
}

export function sceneMessage(scene: Scene): SceneMessage {
  return { clip: clipBytes(scene.clip) as Uint8Array<ArrayBuffer>, bodies: scene.bodies, pelvis: scene.pelvis, viewHeight: scene.viewHeight, paintOrder: scene.paintOrder, character: scene.character };
}

/** The scene again from its message (the world's camera heights are recomputed from the clip, as makeScene does). */
export function sceneFromMessage(message: SceneMessage): Scene {
  const clip = decodeClip(message.clip);
  if (message.bodies.length !== clip.bodyNames.length) throw new Error(`scene: ${message.bodies.length} body views for a clip of ${clip.bodyNames.length} bodies`);
  if (message.pelvis >= clip.bodyNames.length || message.paintOrder.some((b) => b >= clip.bodyNames.length)) throw new Error('scene: a body index outside the clip');
  const scene: Scene = { clip, bodies: message.bodies, pelvis: message.pelvis, character: message.character, viewHeight: message.viewHeight, paintOrder: message.paintOrder };
  const world = sceneWorld(clip, message.pelvis);
  if (world) scene.world = world;
  return scene;
}
