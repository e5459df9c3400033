import { AnimationMixer, Bone, Quaternion, SkinnedMesh, Vector3, type Object3D } from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
// @ts-expect-error gltf-validator ships no type declarations
import validator from 'gltf-validator';
import type { DecodedClip } from '../clip/codec.js';
import { getBuiltInSkeleton } from '../skeleton/registry.js';
import { bodyOutline } from '../skeleton/outline.js';
import { episodeClip, windowCycle } from '../test-support/export-clips.js';
import { takesToGltf, clipToGltf } from './gltf.js';
import { skeletonTree } from './hierarchy.js';
import { jointWorldPose } from './rig.js';
import { animationTakes } from './takes.js';

interface ValidationReport {
  issues: { numErrors: number; numWarnings: number; numInfos: number; messages: { code: string; message: string; pointer?: string; severity: number }[] };
}
const validate = (json: object) =>
  (validator as { validateString: (text: string, options: object) => Promise<ValidationReport> }).validateString(JSON.stringify(json), { uri: 'animation.gltf' });

/** Node 20 has no ProgressEvent, which three's FileLoader reports reading the embedded buffer with: the few fields it sets. */
class NodeProgressEvent extends Event {
  readonly lengthComputable: boolean;
  readonly loaded: number;
  readonly total: number;
  constructor(type: string, init: { lengthComputable?: boolean; loaded?: number; total?: number } = {}) {
    super(type);
    this.lengthComputable = init.lengthComputable ?? false;
    this.loaded = init.loaded ?? 0;
    this.total = init.total ?? 0;
  }
}
(globalThis as { ProgressEvent?: unknown }).ProgressEvent ??= NodeProgressEvent;

/** three.js's GLTFLoader on the file's JSON text, in Node (the embedded buffer is a data URI, which Node's fetch reads). */
const load = (json: object) => new Promise<GLTF>((resolve, reject) => new GLTFLoader().parse(JSON.stringify(json), '', resolve, reject));

function takesOf(skeleton: string) {
  const spec = getBuiltInSkeleton(skeleton);
  const clip = episodeClip(skeleton);
  const pelvis = spec.bodies.findIndex((b) => b.name === spec.pelvis);
  return { spec, clip, takes: animationTakes(clip, windowCycle(clip, pelvis, Math.floor(clip.frames.length / 4), Math.floor((3 * clip.frames.length) / 4))) };
}

const angleOf = (object: Object3D) => {
  const q = object.getWorldQuaternion(new Quaternion());
  return 2 * Math.atan2(q.z, q.w);
};

describe('skinned glTF export', () => {
  it.each(['walker-v1', 'hopper-v1', 'dinosaur-v1'])('%s: passes the Khronos glTF-Validator with no errors and no warnings', async (skeleton) => {
    const { spec, takes } = takesOf(skeleton);
    const report = await validate(await takesToGltf(takes, spec));
    const problems = report.issues.messages.filter((m) => m.severity <= 1);
    expect(problems, JSON.stringify(problems.slice(0, 5))).toEqual([]);
    expect([report.issues.numErrors, report.issues.numWarnings]).toEqual([0, 0]);
  });

  it('has a joint per body in the skeleton\'s hierarchy, one skinned mesh of the outlines weighted to their joints, and an animation per take', async () => {
    const { spec, takes } = takesOf('walker-v1');
    const json = (await takesToGltf(takes, spec)) as {
      nodes: { name: string; children?: number[]; mesh?: number; skin?: number }[];
      skins: { joints: number[]; skeleton: number; inverseBindMatrices: number }[];
      meshes: { primitives: { attributes: Record<string, number> }[] }[];
      animations: { name: string; channels: { target: { node: number; path: string } }[] }[];
      accessors: { count: number; componentType: number }[];
    };
    const tree = skeletonTree(spec);
    expect(json.skins).toHaveLength(1);
    const skin = json.skins[0]!;
    expect(skin.joints.map((n) => json.nodes[n]!.name)).toEqual(tree.map((b) => b.name));
    // Parent → child as the skeleton's joints: each joint's node lists its child bodies' nodes.
    for (const joint of spec.joints) {
      const parent = json.nodes.find((n) => n.name === joint.parent)!;
      expect((parent.children ?? []).map((c) => json.nodes[c]!.name)).toContain(joint.child);
    }
    expect(json.nodes[skin.skeleton]!.name).toBe(spec.pelvis);
    expect(json.accessors[skin.inverseBindMatrices]!.count).toBe(spec.bodies.length);
    const meshNodes = json.nodes.filter((n) => n.mesh !== undefined);
    expect(meshNodes).toHaveLength(1);
    expect(meshNodes[0]!.skin).toBe(0);
    const attributes = json.meshes[0]!.primitives[0]!.attributes;
    const vertices = spec.bodies.reduce((sum, b) => sum + bodyOutline(b).length, 0);
    for (const name of ['POSITION', 'JOINTS_0', 'WEIGHTS_0']) expect(json.accessors[attributes[name]!]!.count).toBe(vertices);
    expect(json.animations.map((a) => a.name)).toEqual(['whole', 'cycle_root', 'cycle_inplace']);
    for (const animation of json.animations) expect(animation.channels).toHaveLength(spec.bodies.length * 2);
  });

  it('plays in three.js: GLTFLoader reads it, an AnimationMixer puts every joint and skinned vertex where the take\'s clip has them, at several times', async () => {
    const { spec, takes } = takesOf('walker-v1');
    const gltf = await load(await takesToGltf(takes, spec));
    expect(gltf.animations.map((a) => a.name)).toEqual(takes.map((t) => t.name));
    const meshes: SkinnedMesh[] = [];
    gltf.scene.traverse((o) => {
      if (o instanceof SkinnedMesh) meshes.push(o);
    });
    expect(meshes).toHaveLength(1);
    const mesh = meshes[0]!;
    const tree = skeletonTree(spec);
    expect(mesh.skeleton.bones.map((b) => b.name)).toEqual(tree.map((b) => b.name));
    expect(mesh.skeleton.bones.every((b) => b instanceof Bone)).toBe(true);

    for (const take of takes) {
      const mixer = new AnimationMixer(gltf.scene);
      const animation = gltf.animations.find((a) => a.name === take.name)!;
      expect(animation.duration).toBeCloseTo((take.clip.frames.length - 1) / take.clip.fps, 5);
      mixer.clipAction(animation).play();
      const last = take.clip.frames.length - 1;
      for (const frame of [0, Math.floor(last / 3), Math.floor((2 * last) / 3), last - 1]) {
        mixer.setTime(frame / take.clip.fps);
        gltf.scene.updateMatrixWorld(true);
        checkPose(take.clip, frame, mesh, tree, spec);
      }
      mixer.stopAllAction();
      mixer.uncacheRoot(gltf.scene);
    }
  });

  it('the whole clip alone is one animation, "whole"; refuses a clip of another skeleton', async () => {
    const spec = getBuiltInSkeleton('walker-v1');
    const json = (await clipToGltf(episodeClip('walker-v1', 1), spec)) as { animations: { name: string }[] };
    expect(json.animations.map((a) => a.name)).toEqual(['whole']);
    await expect(clipToGltf(episodeClip('hopper-v1', 1), spec)).rejects.toThrow(/are not skeleton walker-v1's/);
  });
});

/** Every bone's world position and angle, and each body's first outline vertex as skinned, against the clip's frame. */
function checkPose(clip: DecodedClip, frame: number, mesh: SkinnedMesh, tree: ReturnType<typeof skeletonTree>, spec: ReturnType<typeof getBuiltInSkeleton>) {
  const bones = mesh.skeleton.bones;
  let vertex = 0;
  tree.forEach((body, j) => {
    const expected = jointWorldPose(clip, frame, body);
    const position = bones[j]!.getWorldPosition(new Vector3());
    const where = `${body.name} at frame ${frame}`;
    expect(position.x, where).toBeCloseTo(expected.x, 4);
    expect(position.y, where).toBeCloseTo(expected.y, 4);
    expect(Math.cos(angleOf(bones[j]!) - expected.angle), where).toBeCloseTo(1, 6);
    // The body's first outline point, skinned, lands on the recorded body.
    const [x, y, a] = clip.frames[frame]![body.index]!;
    const [lx, ly] = bodyOutline(spec.bodies[body.index]!)[0]!;
    const theta = body.spawnAngle + a;
    const skinned = mesh.getVertexPosition(vertex, new Vector3()).applyMatrix4(mesh.matrixWorld);
    expect(skinned.x, where).toBeCloseTo(x + Math.cos(theta) * lx - Math.sin(theta) * ly, 4);
    expect(skinned.y, where).toBeCloseTo(y + Math.sin(theta) * lx + Math.cos(theta) * ly, 4);
    vertex += bodyOutline(spec.bodies[body.index]!).length;
  });
}
