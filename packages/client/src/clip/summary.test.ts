import { decodeClip } from '@crowdanim/core/clip';
import { describe, expect, it } from 'vitest';
import { WALKER, walkerClip, walkerWorldClip } from '../../test/fixtures';
import { makeScene, skeletonForClip } from './scene';
import { describeMotion, motionFacts } from './summary';

const sceneOf = (bytes: Uint8Array) => {
  const clip = decodeClip(bytes);
  return makeScene(clip, skeletonForClip(clip));
};

describe('motionFacts', () => {
  it('measures the pelvis travel and the duration, and a walker that stays up never falls', () => {
    const facts = motionFacts(sceneOf(walkerClip(31, 30)));
    expect(facts.distance).toBeCloseTo(3, 6);
    expect(facts.seconds).toBeCloseTo(31 / 30, 6);
    expect(facts.fellAt).toBeNull();
  });

  it('finds the first frame the pelvis is below the skeleton fall height, over the ground under it', () => {
    const pelvisY = WALKER.bodies.find((b) => b.name === WALKER.pelvis)!.position.y;
    // Sink the whole body from frame 45 on, to just under the fall height.
    const drop = pelvisY - WALKER.pelvisMinHeight + 0.01;
    const flat = { terrain: 'flat', ground: [{ x0: -50, x1: 50, y0: 0, y1: 0, bottom: -1 }], pushes: [] };
    const facts = motionFacts(sceneOf(walkerWorldClip(flat, 90, (f) => f * 0.01, (f) => (f >= 45 ? -drop : 0))));
    expect(facts.fellAt).toBeCloseTo(45 / 30, 6);
    // On a raised ground the same heights are a fall from the first frame.
    const raised = { terrain: 'flat', ground: [{ x0: -50, x1: 50, y0: 0.5, y1: 0.5, bottom: -1 }], pushes: [] };
    expect(motionFacts(sceneOf(walkerWorldClip(raised, 90, (f) => f * 0.01))).fellAt).toBe(0);
  });
});

describe('describeMotion', () => {
  it('says how far, which way and whether it fell', () => {
    expect(describeMotion({ seconds: 10, distance: 3.24, fellAt: null })).toBe('In 10.0 s it moves 3.2 m forward and stays upright.');
    expect(describeMotion({ seconds: 10, distance: -1.06, fellAt: 4.2 })).toBe('In 10.0 s it moves 1.1 m backward and falls after 4.2 s.');
    expect(describeMotion({ seconds: 5, distance: 0.01, fellAt: 0 })).toBe('In 5.0 s it stays in place and falls after 0.0 s.');
  });
});
