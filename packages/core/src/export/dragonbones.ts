import { bodyOutline, bodySide } from '../skeleton/outline.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import { checkClipSkeleton, skeletonTree, type TreeBody } from './hierarchy.js';
import { jointBindPose, jointLocalPose } from './rig.js';
import type { AnimationTake } from './takes.js';

/** The DragonBones data format this export writes (the runtime's ObjectDataParser reads 4.0 to 5.5). */
export const DRAGONBONES_VERSION = '5.5';

export interface DragonBonesOptions {
  /** The data's name, the one a DragonBones factory looks it up by (default: the skeleton's id). */
  name?: string;
  /** Pixels per metre (default 100: a 1.8 m character stands 180 px tall). */
  pixelsPerMetre?: number;
}

const DEFAULT_PIXELS_PER_METRE = 100;
/** Outline colours by side (0xRRGGBB), as the gallery paints them. */
const SIDE_COLOURS: Record<ReturnType<typeof bodySide>, number> = { left: 0x9bbbe0, centre: 0x1f3a5f, right: 0x2f6da3 };

/** A DragonBones transform: position (px, y down), rotation as skX = skY (degrees, clockwise on screen). */
export interface DragonBonesTransform {
  x?: number;
  y?: number;
  skX?: number;
  skY?: number;
}

export interface DragonBonesBone {
  name: string;
  parent?: string;
  /** The bone's length (px): to the farthest point of its body, for the editor's drawing. */
  length: number;
  transform: DragonBonesTransform;
}

export type DragonBonesDisplay =
  | { type: 'boundingBox'; subType: 'rectangle'; name: string; color: number; width: number; height: number; transform: DragonBonesTransform }
  | { type: 'boundingBox'; subType: 'polygon'; name: string; color: number; vertices: number[] };

export interface DragonBonesAnimation {
  name: string;
  /** Frames at the armature's frame rate. */
  duration: number;
  /** 0 loops forever (the cycles), 1 plays once (the whole clip). */
  playTimes: number;
  bone: { name: string; translateFrame: { duration: number; tweenEasing: number; x: number; y: number }[]; rotateFrame: { duration: number; tweenEasing: number; rotate: number }[] }[];
}

export interface DragonBonesArmature {
  type: 'Armature';
  name: string;
  frameRate: number;
  aabb: { x: number; y: number; width: number; height: number };
  bone: DragonBonesBone[];
  slot: { name: string; parent: string }[];
  skin: { name: string; slot: { name: string; display: DragonBonesDisplay[] }[] }[];
  animation: DragonBonesAnimation[];
  defaultActions: { gotoAndPlay: string }[];
}

export interface DragonBonesData {
  name: string;
  version: typeof DRAGONBONES_VERSION;
  compatibleVersion: typeof DRAGONBONES_VERSION;
  frameRate: number;
  armature: DragonBonesArmature[];
}

const round = (value: number, digits: number) => {
  const rounded = Number(value.toFixed(digits));
  return rounded === 0 ? 0 : rounded;
};
const degrees = (radians: number) => (radians * 180) / Math.PI;

/**
 * Animations as DragonBones JSON (format 5.5, the `_ske.json` of the open 2D
 * skeletal format that Cocos, Egret, Pixi and Phaser runtimes play), one
 * armature named as the skeleton:
 * - a bone per body at the point it hangs from its parent (export/rig.ts),
 *   nested as the skeleton's joints are, its setup pose the spawn pose;
 *   pixels (pixelsPerMetre), y down, angles in degrees clockwise on screen,
 *   as DragonBones has them; the armature's origin is the simulation's
 *   (the ground under the start, x forward);
 * - a slot per body on its bone, drawn far side first, with one bounding-box
 *   display of its outline: a rectangle for a box, a polygon for a capsule
 *   (no texture: a tool draws it as an outline; attach images to the slots
 *   to skin the character);
 * - an animation per take, named as the take, a translate and a rotate key
 *   per bone and clip frame (linear), at the clip's frame rate; the whole
 *   clip plays once, the cycles loop; the first take is the armature's
 *   default animation.
 * Bone translations keep the simulation's millimetres of joint stretch, so
 * each body lands where the clip recorded it.
 */
export function takesToDragonBones(takes: readonly AnimationTake[], spec: SkeletonSpec, options: DragonBonesOptions = {}): DragonBonesData {
  if (takes.length === 0) throw new RangeError('takesToDragonBones: no animation to export');
  for (const take of takes) checkClipSkeleton(take.clip, spec);
  const fps = takes[0]!.clip.fps;
  if (takes.some((t) => t.clip.fps !== fps) || !Number.isInteger(fps)) throw new RangeError(`takesToDragonBones: the takes need one whole frame rate, not ${takes.map((t) => t.clip.fps).join(', ')}`);
  const scale = options.pixelsPerMetre ?? DEFAULT_PIXELS_PER_METRE;
  const tree = skeletonTree(spec);
  const order = tree.map((_, j) => j).sort((a, b) => sideRank(tree[a]!) - sideRank(tree[b]!) || a - b);
  const armature: DragonBonesArmature = {
    type: 'Armature',
    name: spec.id,
    frameRate: fps,
    aabb: bindBounds(spec, tree, scale),
    bone: tree.map((body, j) => bone(spec, tree, j, scale)),
    slot: order.map((j) => ({ name: tree[j]!.name, parent: tree[j]!.name })),
    skin: [{ name: '', slot: order.map((j) => ({ name: tree[j]!.name, display: [display(spec, tree[j]!, scale)] })) }],
    animation: takes.map((take) => animation(take, tree, scale)),
    defaultActions: [{ gotoAndPlay: takes[0]!.name }],
  };
  return { name: options.name ?? spec.id, version: DRAGONBONES_VERSION, compatibleVersion: DRAGONBONES_VERSION, frameRate: fps, armature: [armature] };
}

const sideRank = (body: TreeBody) => ({ left: 0, centre: 1, right: 2 })[bodySide(body.name)];

/** A body's outline at spawn, relative to its pivot (m, y up). */
function outlineFromPivot(spec: SkeletonSpec, body: TreeBody): [number, number][] {
  const c = Math.cos(body.spawnAngle);
  const s = Math.sin(body.spawnAngle);
  return bodyOutline(spec.bodies[body.index]!).map(([lx, ly]) => [body.centre.x + c * lx - s * ly - body.pivot.x, body.centre.y + s * lx + c * ly - body.pivot.y]);
}

function bone(spec: SkeletonSpec, tree: readonly TreeBody[], j: number, scale: number): DragonBonesBone {
  const body = tree[j]!;
  const bind = jointBindPose(tree, j);
  const length = Math.max(...outlineFromPivot(spec, body).map(([x, y]) => Math.hypot(x, y)));
  return {
    name: body.name,
    ...(body.parent >= 0 ? { parent: tree[body.parent]!.name } : {}),
    length: round(length * scale, 2),
    transform: { x: round(bind.x * scale, 3), y: round(-bind.y * scale, 3) },
  };
}

function display(spec: SkeletonSpec, body: TreeBody, scale: number): DragonBonesDisplay {
  const bodySpec = spec.bodies[body.index]!;
  const color = SIDE_COLOURS[bodySide(body.name)];
  if (bodySpec.shape === 'box') {
    const rotation = round(-degrees(body.spawnAngle), 4);
    return {
      type: 'boundingBox',
      subType: 'rectangle',
      name: `${body.name}_outline`,
      color,
      width: round(bodySpec.width * scale, 3),
      height: round(bodySpec.height * scale, 3),
      transform: { x: round((body.centre.x - body.pivot.x) * scale, 3), y: round(-(body.centre.y - body.pivot.y) * scale, 3), skX: rotation, skY: rotation },
    };
  }
  return { type: 'boundingBox', subType: 'polygon', name: `${body.name}_outline`, color, vertices: outlineFromPivot(spec, body).flatMap(([x, y]) => [round(x * scale, 3), round(-y * scale, 3)]) };
}

/** The armature's bounds in its setup pose (px, y down). */
function bindBounds(spec: SkeletonSpec, tree: readonly TreeBody[], scale: number): DragonBonesArmature['aabb'] {
  const points = tree.flatMap((body) => outlineFromPivot(spec, body).map(([x, y]) => [(x + body.pivot.x) * scale, -(y + body.pivot.y) * scale] as const));
  const xs = points.map(([x]) => x);
  const ys = points.map(([, y]) => y);
  const x = Math.min(...xs);
  const y = Math.min(...ys);
  return { x: round(x, 2), y: round(y, 2), width: round(Math.max(...xs) - x, 2), height: round(Math.max(...ys) - y, 2) };
}

/** One take: per bone, its offset from the setup pose in every frame (translate px, rotate degrees), linear keys a frame long, the last of none. */
function animation(take: AnimationTake, tree: readonly TreeBody[], scale: number): DragonBonesAnimation {
  const last = take.clip.frames.length - 1;
  return {
    name: take.name,
    duration: last,
    playTimes: take.variant === 'whole' ? 1 : 0,
    bone: tree.map((body, j) => {
      const bind = jointBindPose(tree, j);
      const translateFrame: DragonBonesAnimation['bone'][number]['translateFrame'] = [];
      const rotateFrame: DragonBonesAnimation['bone'][number]['rotateFrame'] = [];
      for (let f = 0; f <= last; f++) {
        const local = jointLocalPose(take.clip, f, tree, j);
        const duration = f < last ? 1 : 0;
        translateFrame.push({ duration, tweenEasing: 0, x: round((local.x - bind.x) * scale, 3), y: round(-(local.y - bind.y) * scale, 3) });
        rotateFrame.push({ duration, tweenEasing: 0, rotate: round(-degrees(local.angle), 4) });
      }
      return { name: body.name, translateFrame, rotateFrame };
    }),
  };
}
