import type { DecodedClip } from '@crowdanim/core/clip';
import { bodySide } from '@crowdanim/core-src/skeleton/outline.js';
import { builtInLook, type SkeletonLook } from './skeletons';
import { sceneWorld, type SceneWorld } from './world';

/** How one clip body is drawn. */
export interface BodyView {
  name: string;
  shape: 'box' | 'capsule';
  /** Box: width × height; capsule: 2·radius × (length + 2·radius). Metres. */
  width: number;
  height: number;
  radius: number;
  /** The spawn orientation: clip angles are relative to it. */
  spawnAngle: number;
  side: 'left' | 'right' | 'centre';
}

/** A clip ready to draw: its frames, how each body looks, which body the camera follows. */
export interface Scene {
  clip: DecodedClip;
  bodies: BodyView[];
  /** Index (in clip.bodyNames) of the pelvis body; the camera follows it. */
  pelvis: number;
  /** The character's name: its skeleton's description, else the clip's skeleton id. */
  character: string;
  /** Metres above the ground the view must show (the character's standing height plus room). */
  viewHeight: number;
  /** The order bodies are painted in: the far (left) side first. */
  paintOrder: number[];
  /** The height (m) below which the pelvis counts as fallen (the skeleton's pelvisMinHeight); undefined without a skeleton. */
  pelvisMinHeight?: number;
  /** The ground and pushes of a version 2 clip; undefined for flat ground without pushes (drawn as before). */
  world?: SceneWorld;
}

/**
 * The skeleton a clip was recorded with: `custom` (a config's own skeleton,
 * parsed by the caller: see custom-skeleton.ts), else the built-in skeleton
 * named by the config or by the clip (when its body names match the clip's).
 */
export function skeletonForClip(clip: DecodedClip, config?: unknown, custom?: SkeletonLook | null): SkeletonLook | null {
  const candidates: SkeletonLook[] = [];
  if (custom) candidates.push(custom);
  const fromConfig = (config as { skeleton?: unknown } | undefined)?.skeleton;
  if (typeof fromConfig === 'string') {
    const named = builtInLook(fromConfig);
    if (named) candidates.push(named);
  }
  const own = builtInLook(clip.skeleton);
  if (own) candidates.push(own);
  const names = clip.bodyNames.join('\n');
  return candidates.find((spec) => spec.bodies.map((b) => b.name).join('\n') === names) ?? candidates[0] ?? null;
}

export function makeScene(clip: DecodedClip, spec: SkeletonLook | null): Scene {
  const byName = new Map(spec?.bodies.map((b) => [b.name, b]) ?? []);
  const bodies: BodyView[] = clip.bodyNames.map((name) => {
    const body = byName.get(name);
    if (!body) return { name, shape: 'box', width: 0.12, height: 0.12, radius: 0, spawnAngle: 0, side: bodySide(name) };
    return body.shape === 'box'
      ? { name, shape: 'box', width: body.width, height: body.height, radius: 0, spawnAngle: body.angle ?? 0, side: bodySide(name) }
      : { name, shape: 'capsule', width: 2 * body.radius, height: body.length + 2 * body.radius, radius: body.radius, spawnAngle: body.angle ?? 0, side: bodySide(name) };
  });
  const pelvisName = spec?.pelvis;
  const pelvis = Math.max(0, pelvisName ? clip.bodyNames.indexOf(pelvisName) : 0);
  let top = 1;
  const first = clip.frames[0];
  if (first) {
    first.forEach(([, y], b) => {
      const body = bodies[b]!;
      top = Math.max(top, y + Math.max(body.width, body.height) / 2);
    });
  }
  const rank = { left: 0, centre: 1, right: 2 } as const;
  const paintOrder = bodies.map((_, i) => i).sort((a, b) => rank[bodies[a]!.side] - rank[bodies[b]!.side] || a - b);
  const world = sceneWorld(clip, pelvis);
  const character = spec?.description?.trim() || clip.skeleton;
  const scene: Scene = { clip, bodies, pelvis, character, viewHeight: top * 1.35, paintOrder };
  if (spec) scene.pelvisMinHeight = spec.pelvisMinHeight;
  if (world) scene.world = world;
  return scene;
}

/** Metres the pelvis travelled forward from the first frame to `frame`. */
export function distanceAt(scene: Scene, frame: number): number {
  const first = scene.clip.frames[0]?.[scene.pelvis];
  const now = scene.clip.frames[Math.min(frame, scene.clip.frames.length - 1)]?.[scene.pelvis];
  return first && now ? now[0] - first[0] : 0;
}

/** Whether a spec has exactly the clip's bodies, in order. */
export function specMatchesClip(spec: SkeletonLook | null, clip: DecodedClip): boolean {
  return spec !== null && spec.bodies.map((b) => b.name).join('\n') === clip.bodyNames.join('\n');
}
