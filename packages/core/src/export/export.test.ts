import { describe, expect, it } from 'vitest';
import { decodeClip } from '../clip/codec.js';
import { parseExperimentConfig, resolveExperiment } from '../config/experiment.js';
import { randomGenome } from '../controller/genome.js';
import { runEpisode } from '../episode/episode.js';
import { createRng } from '../rng/factory.js';
import { getBuiltInSkeleton } from '../skeleton/registry.js';
import { clipToBvh } from './bvh.js';
import { clipToGltf } from './gltf.js';
import { skeletonTree } from './hierarchy.js';

function clipOf(skeleton: string, seconds = 2) {
  const config = parseExperimentConfig({ skeleton, episodeSeconds: seconds, fitness: { terminate: false } });
  const genome = randomGenome(resolveExperiment(config).layout, createRng('seeded', 7));
  return decodeClip(runEpisode(config, genome).clip);
}

type Json = Record<string, unknown> & { nodes: { name: string; children?: number[] }[]; animations: { channels: { target: { node: number; path: string }; sampler: number }[]; samplers: { output: number }[] }[]; accessors: { count: number }[] };

describe('glTF export', () => {
  it('nests the bodies from the pelvis and animates each with translation and rotation at the clip rate; the hierarchy gives back the recorded world poses', async () => {
    const spec = getBuiltInSkeleton('walker-v1');
    const clip = clipOf('walker-v1');
    const json = (await clipToGltf(clip, spec)) as Json;
    expect(json.nodes.map((n) => n.name)).toEqual(skeletonTree(spec).map((b) => b.name));
    const [animation] = json.animations;
    expect(animation!.channels).toHaveLength(spec.bodies.length * 2);
    for (const channel of animation!.channels) expect(json.accessors[animation!.samplers[channel.sampler]!.output]!.count).toBe(clip.frames.length);
    expect(JSON.stringify(json.buffers)).toMatch(/"uri":"data:application\/octet-stream;base64,/);

    // Compose each node's local transforms from the rest values at frame 0: the world poses come back.
    const tree = skeletonTree(spec);
    const world: { x: number; y: number; angle: number }[] = [];
    // glTF leaves out a default (identity) translation or rotation.
    const nodes = (json as unknown as { nodes: { translation?: number[]; rotation?: number[] }[] }).nodes;
    tree.forEach((body, i) => {
      const t = nodes[i]!.translation ?? [0, 0, 0];
      const r = nodes[i]!.rotation ?? [0, 0, 0, 1];
      const angle = 2 * Math.atan2(r[2]!, r[3]!);
      if (body.parent < 0) world.push({ x: t[0]!, y: t[1]!, angle });
      else {
        const p = world[body.parent]!;
        world.push({ x: p.x + Math.cos(p.angle) * t[0]! - Math.sin(p.angle) * t[1]!, y: p.y + Math.sin(p.angle) * t[0]! + Math.cos(p.angle) * t[1]!, angle: p.angle + angle });
      }
      const [x, y, a] = clip.frames[0]![body.index]!;
      expect(world[i]!.x).toBeCloseTo(x, 5);
      expect(world[i]!.y).toBeCloseTo(y, 5);
      expect(Math.cos(world[i]!.angle - (body.spawnAngle + a))).toBeCloseTo(1, 6);
    });
  });

  it('refuses a clip of another skeleton', async () => {
    await expect(clipToGltf(clipOf('hopper-v1'), getBuiltInSkeleton('walker-v1'))).rejects.toThrow(/are not skeleton walker-v1's/);
  });
});

describe('BVH export', () => {
  it('has a joint per body, a frame per clip frame at the clip rate, and each joint\'s rotation relative to its parent in degrees', () => {
    const spec = getBuiltInSkeleton('dinosaur-v1');
    const clip = clipOf('dinosaur-v1', 1);
    const text = clipToBvh(clip, spec);
    expect(text.match(/^\s*(ROOT|JOINT) /gm)).toHaveLength(spec.bodies.length);
    expect(text).toContain(`Frames: ${clip.frames.length}\nFrame Time: ${(1 / clip.fps).toFixed(6)}`);
    const motion = text.split('Frame Time: ')[1]!.trim().split('\n').slice(1);
    expect(motion).toHaveLength(clip.frames.length);
    const tree = skeletonTree(spec);
    const f = 20;
    const values = motion[f]!.split(' ').map(Number);
    expect(values).toHaveLength(6 + 3 * (tree.length - 1));
    expect(values[0]).toBeCloseTo(clip.frames[f]![tree[0]!.index]![0] * 100, 3);
    const child = tree[2]!;
    const parent = tree[child.parent]!;
    const expected = ((clip.frames[f]![child.index]![2] - clip.frames[f]![parent.index]![2]) * 180) / Math.PI;
    expect(values[6 + 3 * 1]).toBeCloseTo(expected, 4);
  });
});
