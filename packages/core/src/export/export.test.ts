import { describe, expect, it } from 'vitest';
import { cycleClip } from '../gait/cycle.js';
import { getBuiltInSkeleton } from '../skeleton/registry.js';
import { episodeClip, windowCycle } from '../test-support/export-clips.js';
import { clipToBvh } from './bvh.js';
import { skeletonTree } from './hierarchy.js';

/** A BVH file's motion lines as numbers, one row per frame. */
const motionOf = (text: string) =>
  text
    .split('Frame Time: ')[1]!
    .trim()
    .split('\n')
    .slice(1)
    .map((line) => line.split(' ').map(Number));

describe('BVH export', () => {
  it('has a joint per body, a frame per clip frame at the clip rate, and each joint\'s rotation relative to its parent in degrees', () => {
    const spec = getBuiltInSkeleton('dinosaur-v1');
    const clip = episodeClip('dinosaur-v1', 1);
    const text = clipToBvh(clip, spec);
    expect(text.match(/^\s*(ROOT|JOINT) /gm)).toHaveLength(spec.bodies.length);
    expect(text).toContain(`Frames: ${clip.frames.length}\nFrame Time: ${(1 / clip.fps).toFixed(6)}`);
    const motion = motionOf(text);
    expect(motion).toHaveLength(clip.frames.length);
    const tree = skeletonTree(spec);
    const f = 20;
    const values = motion[f]!;
    expect(values).toHaveLength(6 + 3 * (tree.length - 1));
    expect(values[0]).toBeCloseTo(clip.frames[f]![tree[0]!.index]![0] * 100, 3);
    const child = tree[2]!;
    const parent = tree[child.parent]!;
    const expected = ((clip.frames[f]![child.index]![2] - clip.frames[f]![parent.index]![2]) * 180) / Math.PI;
    expect(values[6 + 3 * 1]).toBeCloseTo(expected, 4);
  });

  it('of a cycle: root motion ends where it started shifted by the travel, in place ends where it started; the joints\' channels match the window\'s frames', () => {
    const spec = getBuiltInSkeleton('walker-v1');
    const clip = episodeClip('walker-v1', 2);
    const pelvis = spec.bodies.findIndex((b) => b.name === spec.pelvis);
    const cycle = windowCycle(clip, pelvis, 15, 45);
    const whole = motionOf(clipToBvh(clip, spec));
    const root = motionOf(clipToBvh(cycleClip(clip, cycle, 'root'), spec));
    const inplace = motionOf(clipToBvh(cycleClip(clip, cycle, 'inplace'), spec));
    expect(root).toHaveLength(31);
    expect(inplace).toHaveLength(31);
    // Root motion: the window's frames as recorded (x in cm).
    expect(root[0]).toEqual(whole[15]);
    expect(root[30]).toEqual(whole[45]);
    expect(root[30]![0]! - root[0]![0]!).toBeCloseTo(cycle.travel.x * 100, 3);
    // In place: the same joint rotations and height, no forward travel over the cycle.
    expect(inplace[0]!.slice(1)).toEqual(whole[15]!.slice(1));
    expect(inplace[30]!.slice(1)).toEqual(whole[45]!.slice(1));
    expect(inplace[30]![0]).toBeCloseTo(inplace[0]![0]!, 3);
    expect(inplace[30]![0]! - root[30]![0]!).toBeCloseTo(-cycle.travel.x * 100, 3);
  });
});
