import { Document, WebIO, type Node } from '@gltf-transform/core';
import type { DecodedClip } from '../clip/codec.js';
import { bytesToBase64 } from '../controller/genome.js';
import { bodyOutline } from '../skeleton/outline.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import { checkClipSkeleton, framePose, skeletonTree } from './hierarchy.js';

/**
 * A clip as glTF 2.0 (https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html),
 * built with glTF-Transform: the skeleton as a node hierarchy hanging from
 * the pelvis, each body a node with a flat mesh of its outline in the XY
 * plane (metres, y up, +x forward, as in the simulation), and one
 * animation "motion" with a translation and a rotation channel per body,
 * sampled at the clip's frame rate (LINEAR). Each node's transform is its
 * body's pose relative to its parent body's, so the hierarchy reproduces
 * the recorded world poses. One file: the buffer is embedded as a data URI.
 */
export async function clipToGltf(clip: DecodedClip, spec: SkeletonSpec, options: { name?: string } = {}): Promise<Record<string, unknown>> {
  checkClipSkeleton(clip, spec);
  const tree = skeletonTree(spec);
  const doc = new Document();
  const buffer = doc.createBuffer('clip');
  const material = doc.createMaterial('body').setBaseColorFactor([0.2, 0.24, 0.3, 1]).setDoubleSided(true).setMetallicFactor(0).setRoughnessFactor(1);
  const frames = clip.frames.length;
  const times = new Float32Array(frames);
  for (let f = 0; f < frames; f++) times[f] = f / clip.fps;
  const input = doc.createAccessor('time').setType('SCALAR').setArray(times).setBuffer(buffer);
  const animation = doc.createAnimation('motion');
  const nodes: Node[] = [];
  const scene = doc.createScene(options.name ?? spec.id);

  for (const body of tree) {
    const bodySpec = spec.bodies[body.index]!;
    const outline = bodyOutline(bodySpec);
    const positions = new Float32Array(outline.flatMap(([x, y]) => [x, y, 0]));
    const indices = new Uint16Array((outline.length - 2) * 3);
    for (let t = 0; t < outline.length - 2; t++) indices.set([0, t + 1, t + 2], t * 3);
    const primitive = doc
      .createPrimitive()
      .setAttribute('POSITION', doc.createAccessor(`${body.name}-outline`).setType('VEC3').setArray(positions).setBuffer(buffer))
      .setIndices(doc.createAccessor(`${body.name}-indices`).setType('SCALAR').setArray(indices).setBuffer(buffer))
      .setMaterial(material);
    const mesh = doc.createMesh(body.name).addPrimitive(primitive);

    const translation = new Float32Array(frames * 3);
    const rotation = new Float32Array(frames * 4);
    const parent = body.parent >= 0 ? tree[body.parent]! : undefined;
    for (let f = 0; f < frames; f++) {
      const local = localPose(clip, f, body, parent);
      translation.set([local.x, local.y, 0], f * 3);
      rotation.set([0, 0, Math.sin(local.angle / 2), Math.cos(local.angle / 2)], f * 4);
    }
    const node = doc
      .createNode(body.name)
      .setMesh(mesh)
      .setTranslation([translation[0]!, translation[1]!, 0])
      .setRotation([0, 0, rotation[2]!, rotation[3]!]);
    nodes.push(node);
    if (parent) nodes[body.parent]!.addChild(node);
    else scene.addChild(node);
    for (const [path, values, type] of [
      ['translation', translation, 'VEC3'],
      ['rotation', rotation, 'VEC4'],
    ] as const) {
      const sampler = doc
        .createAnimationSampler()
        .setInput(input)
        .setOutput(doc.createAccessor(`${body.name}-${path}`).setType(type).setArray(values).setBuffer(buffer))
        .setInterpolation('LINEAR');
      animation.addSampler(sampler).addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath(path).setSampler(sampler));
    }
  }
  doc.getRoot().setDefaultScene(scene);
  doc.getRoot().getAsset().generator = 'crowdanim (glTF-Transform)';

  const { json, resources } = await new WebIO().writeJSON(doc);
  for (const entry of json.buffers ?? []) {
    const bytes = entry.uri === undefined ? undefined : resources[entry.uri];
    if (bytes) entry.uri = `data:application/octet-stream;base64,${bytesToBase64(bytes)}`;
  }
  return json as unknown as Record<string, unknown>;
}

/** A body's pose in its parent body's frame (the pelvis: in the world), for one frame. */
function localPose(clip: DecodedClip, frame: number, body: Parameters<typeof framePose>[2], parent: Parameters<typeof framePose>[2] | undefined) {
  const pose = framePose(clip, frame, body);
  if (!parent) return pose;
  const base = framePose(clip, frame, parent);
  const dx = pose.x - base.x;
  const dy = pose.y - base.y;
  const c = Math.cos(-base.angle);
  const s = Math.sin(-base.angle);
  return { x: c * dx - s * dy, y: s * dx + c * dy, angle: pose.angle - base.angle };
}
