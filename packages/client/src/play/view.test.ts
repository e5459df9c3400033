import { describe, expect, it } from 'vitest';
import type { BodyView } from '../clip/scene';
import { bodyAt, dragImpulse, MAX_DRAG_IMPULSE, statusText, tallyText } from './view';

const box = (name: string, width: number, height: number, spawnAngle = 0): BodyView => ({ name, shape: 'box', width, height, radius: 0, spawnAngle, side: 'centre' });

describe('play view', () => {
  const bodies = [box('torso', 0.2, 0.6), box('leg', 0.1, 0.5, Math.PI / 2)];
  // torso upright at (0, 1); the leg's spawn angle is a quarter turn: it lies along x at (1, 0.2).
  const poses = Float32Array.from([0, 1, 0, 1, 0.2, 0]);

  it('finds the body under a point, in its rotated frame, and the nearest within the margin', () => {
    expect(bodyAt(bodies, [0, 1], poses, 0.05, 1.25)).toBe(0);
    expect(bodyAt(bodies, [0, 1], poses, 1.2, 0.22)).toBe(1);
    // Inside the leg's unrotated outline (0.25 up) but 0.17 m off its rotated one: beyond the margin.
    expect(bodyAt(bodies, [0, 1], poses, 1, 0.42)).toBe(-1);
    // 0.07 m off it: grabbed.
    expect(bodyAt(bodies, [0, 1], poses, 1, 0.32)).toBe(1);
  });

  it('gives no body far from all of them', () => {
    expect(bodyAt(bodies, [0, 1], poses, 3, 3)).toBe(-1);
  });

  it('turns a drag into an impulse along it, capped, and a tap into none', () => {
    expect(dragImpulse(0.01, 0)).toBeUndefined();
    const push = dragImpulse(0.6, 0)!;
    expect(push.x).toBeCloseTo(30);
    expect(push.y).toBe(0);
    const hard = dragImpulse(3, 4)!;
    expect(Math.hypot(hard.x, hard.y)).toBeCloseTo(MAX_DRAG_IMPULSE);
    expect(hard.y / hard.x).toBeCloseTo(4 / 3);
  });

  it('says what happened', () => {
    const base = { step: 120, standing: true, pushes: 1, survived: 0, lastPush: 'pending' as const };
    expect(statusText(base)).toMatch(/Pushed/);
    expect(statusText({ ...base, lastPush: 'recovered', survived: 1 })).toBe('Recovered');
    expect(statusText({ ...base, standing: false, fellAt: 2.41, lastPush: 'fell' })).toBe('Fell after 2.4 s');
    expect(tallyText({ ...base, survived: 1, pushes: 2 })).toBe('Pushes survived: 1 of 2');
  });
});
