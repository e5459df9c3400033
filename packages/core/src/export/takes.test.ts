import { describe, expect, it } from 'vitest';
import type { CycleNotFound } from '../gait/cycle.js';
import { getBuiltInSkeleton } from '../skeleton/registry.js';
import { episodeClip, windowCycle } from '../test-support/export-clips.js';
import { animationTakes, NoCycleError } from './takes.js';

const spec = getBuiltInSkeleton('walker-v1');
const clip = episodeClip('walker-v1', 2);
const cycle = windowCycle(clip, spec.bodies.findIndex((b) => b.name === spec.pelvis), 10, 40);
const none: CycleNotFound = { version: 1, found: false, reason: 'fell', message: 'it falls after 1.2 s', fps: clip.fps };

describe('animationTakes', () => {
  it('holds the whole clip and both cycle variants, the one asked for first', () => {
    expect(animationTakes(clip, cycle).map((t) => t.name)).toEqual(['whole', 'cycle_root', 'cycle_inplace']);
    expect(animationTakes(clip, cycle, 'inplace').map((t) => t.name)).toEqual(['cycle_inplace', 'whole', 'cycle_root']);
    const [root] = animationTakes(clip, cycle, 'root');
    expect(root!.variant).toBe('root');
    expect(root!.clip.frames).toHaveLength(31);
    expect(root!.clip.frames[0]).toEqual(clip.frames[10]);
  });

  it('without a cycle: the whole clip alone, and a cycle asked for first is a NoCycleError with the reason', () => {
    expect(animationTakes(clip, none).map((t) => t.name)).toEqual(['whole']);
    expect(() => animationTakes(clip, none, 'root')).toThrow(NoCycleError);
    expect(() => animationTakes(clip, none, 'inplace')).toThrow(/cycle=inplace: the motion has no gait cycle \(fell\): it falls after 1.2 s/);
  });
});
