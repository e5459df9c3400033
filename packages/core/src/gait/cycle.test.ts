import { describe, expect, it } from 'vitest';
import { decodeClip } from '../clip/codec.js';
import { parseExperimentConfig } from '../config/experiment.js';
import { runEpisode } from '../episode/episode.js';
import { resolveExperiment } from '../config/experiment.js';
import { getBuiltInSkeleton } from '../skeleton/registry.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import { cycleClip, findCycle, type CycleFound } from './cycle.js';

const walker = getBuiltInSkeleton('walker');
const FPS = 30;

/**
 * A clip of walker-v1 that only findCycle's inputs need: each body's angle
 * from `angles(t)`, the pelvis at `x(t)`, `height(t)`; the other bodies ride
 * along with the pelvis (their positions are not read).
 */
function clipOf(spec: SkeletonSpec, seconds: number, angles: (t: number) => Record<string, number>, x: (t: number) => number, height: (t: number) => number) {
  const frames: [number, number, number][][] = [];
  for (let f = 0; f <= Math.round(seconds * FPS); f++) {
    const t = f / FPS;
    const a = angles(t);
    frames.push(spec.bodies.map((b) => [b.position.x + x(t), b.name === spec.pelvis ? height(t) : b.position.y, a[b.name] ?? 0]));
  }
  return { fps: FPS, frames };
}

const standing = walker.bodies.find((b) => b.name === walker.pelvis)!.position.y;
/** Legs swinging in antiphase with period `periodS`, the torso pitching twice a period. */
const gait = (periodS: number) => (t: number) => {
  const a = (2 * Math.PI * t) / periodS;
  return {
    torso: 0.05 * Math.sin(2 * a),
    thigh_left: 0.4 * Math.sin(a),
    shin_left: 0.4 * Math.sin(a) - 0.3 * (1 + Math.sin(a - 1)),
    thigh_right: -0.4 * Math.sin(a),
    shin_right: -0.4 * Math.sin(a) - 0.3 * (1 - Math.sin(a - 1)),
  };
};

describe('findCycle', () => {
  it('finds the period, the stride and a near-exact seam of a periodic walk, after the start-up', () => {
    const clip = clipOf(walker, 10, gait(0.8), (t) => 1.2 * t, (t) => standing + 0.02 * Math.cos((4 * Math.PI * t) / 0.8));
    const cycle = findCycle(clip, walker);
    expect(cycle.found).toBe(true);
    const c = cycle as CycleFound;
    expect(c.periodS).toBeCloseTo(0.8, 5);
    expect(c.strideM).toBeCloseTo(0.96, 5);
    expect(c.startFrame).toBeGreaterThanOrEqual(FPS);
    expect(c.endFrame - c.startFrame).toBe(Math.round(c.periods * 0.8 * FPS));
    expect(c.seamErrorRad).toBeLessThan(1e-9);
    expect(c.seamSpeedErrorRadS).toBeLessThan(1e-9);
    expect(c.seamHeightErrorM).toBeLessThan(1e-9);
    expect(c.travel.x).toBeCloseTo(c.periods * 0.96, 5);
  });

  it('takes the number of periods whose length is closest to whole frames when the period falls between frames', () => {
    // 0.85 s is 25.5 frames: one period cannot close exactly, two (51 frames) can.
    const clip = clipOf(walker, 10, gait(0.85), (t) => t, () => standing);
    const c = findCycle(clip, walker) as CycleFound;
    expect(c.found).toBe(true);
    expect(c.periods % 2).toBe(0);
    expect(c.periodS).toBeCloseTo(0.85, 5);
    expect(c.seamErrorRad).toBeLessThan(1e-9);
    // Held to one period, the seam is half a frame off and says so.
    const one = findCycle(clip, walker, { maxPeriods: 1 }) as CycleFound;
    expect(one.found).toBe(true);
    expect(one.seamErrorRad).toBeGreaterThan(0.01);
    expect(one.seamErrorRad).toBeLessThan(0.1);
  });

  it('says no cycle for a stand, a pose that slides, a motion that does not repeat, a fall and a clip too short', () => {
    const still = () => ({});
    expect(findCycle(clipOf(walker, 10, gait(0.8), () => 0, () => standing), walker)).toMatchObject({ found: false, reason: 'stands' });
    expect(findCycle(clipOf(walker, 10, still, (t) => t, () => standing), walker)).toMatchObject({ found: false, reason: 'still' });
    // Frequencies that share no period within 3 s.
    const drifting = (t: number) => ({ thigh_left: 0.4 * Math.sin(2 * Math.PI * 0.9 * t * t * 0.1), shin_right: 0.3 * Math.sin(7.3 * t + 2 * Math.sin(0.7 * t * t)) });
    expect(findCycle(clipOf(walker, 10, drifting, (t) => t, () => standing), walker)).toMatchObject({ found: false, reason: 'aperiodic' });
    const falls = clipOf(walker, 5, gait(0.8), (t) => t, (t) => Math.max(0.1, standing - 0.2 * t));
    expect(findCycle(falls, walker)).toMatchObject({ found: false, reason: 'fell' });
    // The episode's own verdict wins over the heights.
    expect(findCycle(clipOf(walker, 10, gait(0.8), (t) => t, () => standing), walker, { fell: true })).toMatchObject({ found: false, reason: 'fell' });
    expect(findCycle(clipOf(walker, 1.2, gait(0.8), (t) => t, () => standing), walker)).toMatchObject({ found: false, reason: 'too_short' });
    const reason = findCycle(falls, walker);
    expect(reason.found === false && reason.message.length).toBeGreaterThan(10);
  });

  it('says no cycle when no window closes within maxSeamErrorRad', () => {
    const clip = clipOf(walker, 10, gait(0.85), (t) => t, () => standing);
    expect(findCycle(clip, walker, { maxPeriods: 1, slackFrames: 0, maxSeamErrorRad: 0.01 })).toMatchObject({ found: false, reason: 'seam' });
  });

  it('says no cycle for a walker without a controller: it collapses', () => {
    const config = parseExperimentConfig({ skeleton: 'walker', episodeSeconds: 6, seed: 1 });
    const episode = runEpisode(config, new Float32Array(resolveExperiment(config).layout.genomeLength));
    const cycle = findCycle(decodeClip(episode.clip), walker, { fell: episode.terminated });
    expect(cycle.found).toBe(false);
    expect(cycle.found === false ? cycle.reason : '').toMatch(/fell|stands|still/);
  });
});

describe('cycleClip', () => {
  const clip = { ...clipOf(walker, 10, gait(0.8), (t) => 1.2 * t, () => standing), world: { terrain: 'flat', ground: [], pushes: [] } };
  const cycle = findCycle(clip, walker) as CycleFound;

  it('root: the window with both ends, the last pose the first shifted by the travel', () => {
    const root = cycleClip(clip, cycle, 'root');
    expect(root.frames).toHaveLength(cycle.endFrame - cycle.startFrame + 1);
    expect(root.frames[0]).toEqual(clip.frames[cycle.startFrame]);
    const first = root.frames[0]!;
    const last = root.frames.at(-1)!;
    last.forEach((pose, b) => {
      expect(pose[0] - first[b]![0]).toBeCloseTo(cycle.travel.x, 9);
      expect(pose[2]).toBeCloseTo(first[b]![2], 9);
    });
    expect(root.world).toBeDefined();
  });

  it('inplace: the forward travel removed, first and last x equal, the sway kept, no world', () => {
    const inplace = cycleClip(clip, cycle, 'inplace');
    const first = inplace.frames[0]!;
    inplace.frames.at(-1)!.forEach((pose, b) => expect(pose[0]).toBeCloseTo(first[b]![0], 9));
    expect(inplace.frames[3]![0]![0]).toBeCloseTo(first[0]![0], 9);
    expect(inplace.world).toBeUndefined();
    // The source clip is untouched.
    expect(clip.frames[cycle.endFrame]![0]![0]).toBeCloseTo(clip.frames[cycle.startFrame]![0]![0] + cycle.travel.x, 9);
  });

  it('refuses a cycle outside the clip', () => {
    expect(() => cycleClip({ fps: FPS, frames: clip.frames.slice(0, 10) }, cycle, 'root')).toThrow(RangeError);
  });
});
