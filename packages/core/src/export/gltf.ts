import { Document, WebIO, type Accessor, type Animation, type Buffer, type Node } from '@gltf-transform/core';
import type { DecodedClip } from '../clip/codec.js';
import { bytesToBase64 } from '../controller/genome.js';
import { bodyOutline, bodySide } from '../skeleton/outline.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import { checkClipSkeleton, skeletonTree, type TreeBody } from './hierarchy.js';
import { jointBindPose, jointLocalPose } from './rig.js';
import { TAKE_NAMES, type AnimationTake } from './takes.js';

export interface GltfOptions {
  /** The scene's name (default: the skeleton's id). */
  name?: string;
  /**
   * How far the far (left) bodies sit behind the plane and the near (right)
   * ones in front of it, so that a 3D viewer draws the legs in order (m,
   * default 0.05; the simulation is flat). Each level down the tree adds a
   * thousandth of it, so that a shin over its thigh does not flicker.
   */
  sideDepthM?: number;
}

const DEFAULT_SIDE_DEPTH_M = 0.05;
/** Vertex colours by side (linear RGB), as the gallery paints them: the far side lighter. */
const SIDE_COLOURS: Record<ReturnType<typeof bodySide>, [number, number, number]> = { left: [0.33, 0.5, 0.75], centre: [0.015, 0.04, 0.11], right: [0.03, 0.16, 0.37] };

/**
 * Animations as one skinned glTF 2.0 file
 * (https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html), built with
 * glTF-Transform:
 * - an armature: a joint node per body at the point it hangs from its
 *   parent (export/rig.ts), nested as the skeleton's joints are (pelvis →
 *   thighs → shins …), its rest pose the spawn pose, in the XY plane
 *   (metres, y up, +x forward, as in the simulation);
 * - one skinned mesh (a child of the scene, as the specification wants):
 *   every body's outline (skeleton/outline.ts) at its spawn pose, each
 *   vertex weighted 1 to its body's joint (JOINTS_0, WEIGHTS_0), with a skin
 *   whose inverse bind matrices undo each joint's spawn position;
 * - one animation per take, named as the take (TAKE_NAMES), each with a
 *   translation and a rotation channel per joint at the clip's frame rate
 *   (LINEAR), from time 0: the whole clip, the gait cycle with its root
 *   motion, the cycle in place. The takes' order is the file's: a viewer
 *   plays the first.
 * The joints' translations keep the simulation's few millimetres of joint
 * stretch, so every body lands exactly where the clip recorded it. One
 * file: the buffer is embedded as a data URI.
 */
export async function takesToGltf(takes: readonly AnimationTake[], spec: SkeletonSpec, options: GltfOptions = {}): Promise<Record<string, unknown>> {
  if (takes.length === 0) throw new RangeError('takesToGltf: no animation to export');
  for (const take of takes) checkClipSkeleton(take.clip, spec);
  const tree = skeletonTree(spec);
  const doc = new Document();
  const buffer = doc.createBuffer('clip');
  const scene = doc.createScene(options.name ?? spec.id);

  const joints = buildArmature(doc, tree);
  scene.addChild(joints[0]!);
  const mesh = doc.createNode(`${spec.id}-body`).setMesh(buildMesh(doc, buffer, spec, tree, options.sideDepthM ?? DEFAULT_SIDE_DEPTH_M));
  mesh.setSkin(buildSkin(doc, buffer, spec, tree, joints));
  scene.addChild(mesh);
  for (const take of takes) addAnimation(doc.createAnimation(take.name), doc, buffer, take.clip, tree, joints);

  doc.getRoot().setDefaultScene(scene);
  doc.getRoot().getAsset().generator = 'crowdanim (glTF-Transform)';
  const { json, resources } = await new WebIO().writeJSON(doc);
  for (const entry of json.buffers ?? []) {
    const bytes = entry.uri === undefined ? undefined : resources[entry.uri];
    if (bytes) entry.uri = `data:application/octet-stream;base64,${bytesToBase64(bytes)}`;
  }
  return json as unknown as Record<string, unknown>;
}

/** The whole clip alone as a skinned glTF file (one animation, `whole`). */
export function clipToGltf(clip: DecodedClip, spec: SkeletonSpec, options: GltfOptions = {}): Promise<Record<string, unknown>> {
  return takesToGltf([{ name: TAKE_NAMES.whole, variant: 'whole', clip }], spec, options);
}

/** The joint nodes in tree order, each at its bind pose under its parent. */
function buildArmature(doc: Document, tree: readonly TreeBody[]): Node[] {
  const joints: Node[] = [];
  tree.forEach((body, i) => {
    const bind = jointBindPose(tree, i);
    const node = doc.createNode(body.name).setTranslation([bind.x, bind.y, 0]);
    joints.push(node);
    if (body.parent >= 0) joints[body.parent]!.addChild(node);
  });
  return joints;
}

/** Every body's outline at spawn (a triangle fan each: the outlines are convex), weighted to its joint, coloured by side. */
function buildMesh(doc: Document, buffer: Buffer, spec: SkeletonSpec, tree: readonly TreeBody[], sideDepthM: number) {
  const positions: number[] = [];
  const colours: number[] = [];
  const jointIndices: number[] = [];
  const weights: number[] = [];
  const indices: number[] = [];
  const depthOf = (i: number): number => (tree[i]!.parent < 0 ? 0 : 1 + depthOf(tree[i]!.parent));
  tree.forEach((body, j) => {
    const side = bodySide(body.name);
    const z = (side === 'left' ? -sideDepthM : side === 'right' ? sideDepthM : 0) + depthOf(j) * sideDepthM * 1e-3;
    const c = Math.cos(body.spawnAngle);
    const s = Math.sin(body.spawnAngle);
    const first = positions.length / 3;
    const outline = bodyOutline(spec.bodies[body.index]!);
    for (const [lx, ly] of outline) {
      positions.push(body.centre.x + c * lx - s * ly, body.centre.y + s * lx + c * ly, z);
      colours.push(...SIDE_COLOURS[side]);
      jointIndices.push(j, 0, 0, 0);
      weights.push(1, 0, 0, 0);
    }
    for (let t = 1; t + 1 < outline.length; t++) indices.push(first, first + t, first + t + 1);
  });
  const accessor = (name: string, type: 'VEC3' | 'VEC4' | 'SCALAR', array: Float32Array<ArrayBuffer> | Uint8Array<ArrayBuffer> | Uint16Array<ArrayBuffer>) => doc.createAccessor(name).setType(type).setArray(array).setBuffer(buffer);
  const material = doc.createMaterial('body').setBaseColorFactor([1, 1, 1, 1]).setDoubleSided(true).setMetallicFactor(0).setRoughnessFactor(1);
  const primitive = doc
    .createPrimitive()
    .setAttribute('POSITION', accessor('outline', 'VEC3', new Float32Array(positions)))
    .setAttribute('COLOR_0', accessor('side-colour', 'VEC3', new Float32Array(colours)))
    .setAttribute('JOINTS_0', accessor('joints', 'VEC4', new Uint8Array(jointIndices)))
    .setAttribute('WEIGHTS_0', accessor('weights', 'VEC4', new Float32Array(weights)))
    .setIndices(accessor('indices', 'SCALAR', new Uint16Array(indices)))
    .setMaterial(material);
  return doc.createMesh(`${spec.id}-body`).addPrimitive(primitive);
}

/** The skin: the joints in tree order, the pelvis its skeleton root, each inverse bind matrix a translation by minus the joint's spawn pivot. */
function buildSkin(doc: Document, buffer: Buffer, spec: SkeletonSpec, tree: readonly TreeBody[], joints: readonly Node[]) {
  const matrices = new Float32Array(tree.length * 16);
  tree.forEach((body, j) => {
    // Column-major: the identity with the translation in the last column.
    matrices.set([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -body.pivot.x, -body.pivot.y, 0, 1], j * 16);
  });
  const skin = doc.createSkin(spec.id).setSkeleton(joints[0]!).setInverseBindMatrices(doc.createAccessor('inverse-bind').setType('MAT4').setArray(matrices).setBuffer(buffer));
  for (const joint of joints) skin.addJoint(joint);
  return skin;
}

/** One take's animation: a translation and a rotation channel per joint, one key per frame from time 0. */
function addAnimation(animation: Animation, doc: Document, buffer: Buffer, clip: DecodedClip, tree: readonly TreeBody[], joints: readonly Node[]) {
  const frames = clip.frames.length;
  const times = new Float32Array(frames);
  for (let f = 0; f < frames; f++) times[f] = f / clip.fps;
  const input = doc.createAccessor(`${animation.getName()}-time`).setType('SCALAR').setArray(times).setBuffer(buffer);
  tree.forEach((body, j) => {
    const translation = new Float32Array(frames * 3);
    const rotation = new Float32Array(frames * 4);
    for (let f = 0; f < frames; f++) {
      const local = jointLocalPose(clip, f, tree, j);
      translation.set([local.x, local.y, 0], f * 3);
      rotation.set([0, 0, Math.sin(local.angle / 2), Math.cos(local.angle / 2)], f * 4);
    }
    const channel = (path: 'translation' | 'rotation', output: Accessor) => {
      const sampler = doc.createAnimationSampler().setInput(input).setOutput(output).setInterpolation('LINEAR');
      animation.addSampler(sampler).addChannel(doc.createAnimationChannel().setTargetNode(joints[j]!).setTargetPath(path).setSampler(sampler));
    };
    channel('translation', doc.createAccessor(`${animation.getName()}-${body.name}-translation`).setType('VEC3').setArray(translation).setBuffer(buffer));
    channel('rotation', doc.createAccessor(`${animation.getName()}-${body.name}-rotation`).setType('VEC4').setArray(rotation).setBuffer(buffer));
  });
}
