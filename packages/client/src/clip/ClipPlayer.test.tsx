import { decodeClip } from '@crowdanim/core/clip';
import { act, fireEvent, render, screen } from '@testing-library/react';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { WALKER, walkerClip } from '../../test/fixtures';
import { ClipPlayer } from './ClipPlayer';
import { Playback } from './playback';
import { distanceAt, makeScene, skeletonForClip } from './scene';

const scene = () => {
  const clip = decodeClip(walkerClip(30, 30));
  return makeScene(clip, skeletonForClip(clip));
};

const canvas = () => screen.getByRole('img', { name: 'Clip' }) as HTMLCanvasElement;
const frameShown = () => Number(canvas().dataset.frame);

/** Advances the fake clock in animation-frame steps. */
function elapse(ms: number) {
  act(() => {
    vi.advanceTimersByTime(ms);
  });
}

describe('Playback', () => {
  it('maps real time to frames at the clip fps and speed, looping', () => {
    const p = new Playback(30, 30);
    p.advance(0.5);
    expect(p.frame).toBe(15);
    p.speed = 2;
    p.advance(0.25);
    expect(p.frame).toBe(0);
    p.playing = false;
    p.advance(1);
    expect(p.frame).toBe(0);
    p.seek(29);
    expect(p.frame).toBe(29);
    p.seek(99);
    expect(p.frame).toBe(29);
  });
});

describe('scene', () => {
  it('decodes a clip of a built-in skeleton and follows its pelvis', () => {
    const s = scene();
    expect(s.clip.bodyNames).toEqual(WALKER.bodies.map((b) => b.name));
    expect(s.bodies.map((b) => b.shape)).toEqual(WALKER.bodies.map((b) => b.shape));
    expect(s.pelvis).toBe(WALKER.bodies.findIndex((b) => b.name === WALKER.pelvis));
    expect(distanceAt(s, 10)).toBeCloseTo(1, 5);
  });
});

describe('ClipPlayer', () => {
  beforeEach(() => {
    vi.useFakeTimers({ toFake: ['requestAnimationFrame', 'cancelAnimationFrame', 'setTimeout', 'clearTimeout', 'performance'] });
  });
  afterEach(() => {
    vi.useRealTimers();
  });

  it('plays at real speed, pauses, scrubs and changes speed', () => {
    render(<ClipPlayer scene={scene()} label="Clip" controls info />);
    expect(frameShown()).toBe(0);
    expect(screen.getByText('t = 0.0 s')).toBeTruthy();

    elapse(500);
    // Half a second at 30 fps: frame 15 (give or take the frame in flight).
    expect(frameShown()).toBeGreaterThanOrEqual(14);
    expect(frameShown()).toBeLessThanOrEqual(15);
    const slider = screen.getByRole('slider', { name: 'Position' }) as HTMLInputElement;
    expect(Number(slider.value)).toBe(frameShown());

    const playedTo = frameShown();
    fireEvent.click(screen.getByRole('button', { name: 'Pause' }));
    const held = frameShown();
    expect(held).toBe(playedTo);
    elapse(1000);
    expect(frameShown()).toBe(held);
    expect(screen.getByRole('button', { name: 'Play' })).toBeTruthy();

    fireEvent.change(slider, { target: { value: '20' } });
    expect(frameShown()).toBe(20);
    expect(screen.getByText('t = 0.7 s')).toBeTruthy();
    expect(screen.getByText('distance 2.00 m')).toBeTruthy();

    fireEvent.change(screen.getByRole('combobox', { name: 'Speed' }), { target: { value: '2' } });
    fireEvent.click(screen.getByRole('button', { name: 'Play' }));
    elapse(250);
    // A quarter second at double speed: 15 frames on from 20, looping past the end (30 frames).
    expect(frameShown()).toBeGreaterThanOrEqual(4);
    expect(frameShown()).toBeLessThanOrEqual(5);

    fireEvent.change(screen.getByRole('combobox', { name: 'Speed' }), { target: { value: '0.25' } });
    const before = frameShown();
    elapse(400);
    expect(frameShown() - before).toBeGreaterThanOrEqual(2);
    expect(frameShown() - before).toBeLessThanOrEqual(3);
  });

  it('draws every body of the skeleton each frame', () => {
    render(<ClipPlayer scene={scene()} label="Clip" />);
    const ctx = canvas().getContext('2d') as unknown as { __calls: string[] };
    const rotations = ctx.__calls.filter((c) => c.startsWith('rotate('));
    expect(rotations).toHaveLength(WALKER.bodies.length);
    elapse(100);
    expect(frameShown()).toBeGreaterThan(0);
  });

  it('shows a placeholder without a scene', () => {
    render(<ClipPlayer scene={null} label="Clip" placeholder="Loading…" controls />);
    expect(screen.getByText('Loading…')).toBeTruthy();
    expect((screen.getByRole('button', { name: 'Pause' }) as HTMLButtonElement).disabled).toBe(true);
  });
});
