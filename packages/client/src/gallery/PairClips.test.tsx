import { decodeClip } from '@crowdanim/core/clip';
import { act, fireEvent, render, screen } from '@testing-library/react';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { walkerClip } from '../../test/fixtures';
import { SharedClock } from '../clip/playback';
import { makeScene, skeletonForClip } from '../clip/scene';
import { pairLayout } from './pair';
import { PairClips } from './PairClips';

const sceneOf = (frames: number) => {
  const clip = decodeClip(walkerClip(frames, 30));
  return makeScene(clip, skeletonForClip(clip));
};

describe('SharedClock', () => {
  it('advances once per animation frame, however many players ask, and loops at its duration', () => {
    const clock = new SharedClock(1);
    expect(clock.at(1000)).toBe(0);
    expect(clock.at(1050)).toBeCloseTo(0.05);
    // The second player in the same frame reads the same time.
    expect(clock.at(1050)).toBeCloseTo(0.05);
    for (let now = 1100; now <= 2000; now += 50) clock.at(now);
    // 1 s after the start (0.05 s steps): back at the start, plus the rounding of the steps.
    expect(clock.time).toBeLessThan(0.01 + 1e-9);
    clock.at(2050);
    expect(clock.time).toBeCloseTo(0.05);
  });

  it('takes at most a tenth of a second per frame, and resumes from the paused instant', () => {
    const clock = new SharedClock(10);
    clock.at(0);
    expect(clock.at(5000)).toBeCloseTo(0.1);
    clock.playing = false;
    expect(clock.at(5100)).toBeCloseTo(0.1);
    clock.playing = true;
    // The first frame after resuming only sets the time base: the paused seconds are not played.
    expect(clock.at(9000)).toBeCloseTo(0.1);
    expect(clock.at(9020)).toBeCloseTo(0.12);
  });
});

describe('PairClips', () => {
  beforeEach(() => {
    vi.useFakeTimers({ toFake: ['requestAnimationFrame', 'cancelAnimationFrame', 'setTimeout', 'clearTimeout', 'performance'] });
  });
  afterEach(() => {
    vi.useRealTimers();
  });

  const frames = () => ['Left animation', 'Right animation'].map((name) => Number((screen.getByRole('img', { name }) as HTMLCanvasElement).dataset.frame));
  const elapse = (ms: number) => act(() => void vi.advanceTimersByTime(ms));
  const props = { layout: pairLayout(false), summaries: ['left moves', 'right moves'], ids: ['l', 'r'] as [string, string], shown: true, lean: 0, placeholder: 'Loading…' };

  it('shows the same frame of both clips at every moment, the shorter holding its last pose, and loops them together', () => {
    // 1 s and 0.5 s at 30 fps.
    render(<PairClips scenes={[sceneOf(30), sceneOf(15)]} {...props} />);
    expect(frames()).toEqual([0, 0]);
    for (let i = 0; i < 25; i++) {
      elapse(16);
      const [left, right] = frames();
      if (left! < 15) expect(right).toBe(left);
      else expect(right).toBe(14);
    }
    // One clock advanced once per frame, not once per player: 0.4 s is frame 12 (give or take the frame in flight), not 24.
    expect(frames()[0]).toBeGreaterThanOrEqual(11);
    expect(frames()[0]).toBeLessThanOrEqual(12);
    elapse(400);
    const [late, held] = frames();
    expect(late).toBeGreaterThan(20);
    expect(held).toBe(14);
    // Past the longer clip's end both start again, together.
    elapse(300);
    const [left, right] = frames();
    expect(left).toBeLessThan(10);
    expect(right).toBe(left);
    expect(screen.getByRole('img', { name: 'Left animation' }).getAttribute('aria-describedby')).toBe('l');
    expect(document.getElementById('r')!.textContent).toBe('right moves');
  });

  it('under reduced motion starts both paused, with one Play button for the two', () => {
    vi.spyOn(window, 'matchMedia').mockImplementation(
      (query: string) => ({ matches: query.includes('reduce'), addEventListener: () => undefined, removeEventListener: () => undefined }) as unknown as MediaQueryList,
    );
    render(<PairClips scenes={[sceneOf(30), sceneOf(30)]} {...props} layout={pairLayout(true)} />);
    expect(screen.getAllByRole('button')).toHaveLength(1);
    const names = ['Top animation', 'Bottom animation'];
    const shown = () => names.map((name) => Number((screen.getByRole('img', { name }) as HTMLCanvasElement).dataset.frame));
    elapse(500);
    expect(shown()).toEqual([0, 0]);
    fireEvent.click(screen.getByRole('button', { name: 'Play both' }));
    elapse(300);
    const [top, bottom] = shown();
    expect(top).toBeGreaterThan(5);
    expect(bottom).toBe(top);
    fireEvent.click(screen.getByRole('button', { name: 'Pause both' }));
    elapse(300);
    expect(shown()).toEqual([top, top]);
  });
});
