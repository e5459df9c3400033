import { decodeClip, type ClipWorld } from '@crowdanim/core/clip';
import { buildGround, groundHeightAt, scenarioSchema, type Ground } from '@crowdanim/core/schema';
import { fireEvent, render, screen } from '@testing-library/react';
import { describe, expect, it } from 'vitest';
import { WALKER, walkerClip, walkerWorldClip } from '../../test/fixtures';
import { ClipPlayer } from './ClipPlayer';
import { drawScene } from './render';
import { makeScene, skeletonForClip } from './scene';
import { ARROW_MAX_M, ARROW_MIN_M, cameraBase, highestGroundIn, piecesInView, PUSH_SHOW_S, pushArrow, pushesShownAt } from './world';

const groundOf = (terrain: object): Ground => buildGround(scenarioSchema.parse({ terrain }).terrain);
const worldOf = (ground: Ground, pushes: ClipWorld['pushes'] = []): ClipWorld => ({ terrain: ground.kind, ground: ground.pieces, pushes });
const sceneOf = (bytes: Uint8Array) => {
  const clip = decodeClip(bytes);
  return makeScene(clip, skeletonForClip(clip));
};
const pelvis = WALKER.bodies.findIndex((b) => b.name === WALKER.pelvis);
/** The recording 2D context stub of test/setup.ts. */
const recorder = () => document.createElement('canvas').getContext('2d') as unknown as CanvasRenderingContext2D & { __calls: string[] };

describe('ground pieces in view', () => {
  const stairs = groundOf({ kind: 'stairs' });

  it('finds the pieces whose x range meets the view, by binary search over sorted pieces', () => {
    // Default stairs: flat to 1 m, then ten steps of 0.5 m, the last one running on to the ground's end.
    expect(stairs.pieces).toHaveLength(11);
    expect(piecesInView(stairs.pieces, -1, 0.9)).toEqual([0, 1]);
    expect(piecesInView(stairs.pieces, 0, 2)).toEqual([0, 4]);
    expect(piecesInView(stairs.pieces, 1.2, 1.3)).toEqual([1, 2]);
    expect(piecesInView(stairs.pieces, 100, 110)).toEqual([10, 11]);
    expect(piecesInView(stairs.pieces, 2500, 2600)).toEqual([11, 11]);
  });

  it('takes the highest ground near a place, cutting slopes at the window', () => {
    expect(highestGroundIn(stairs, 0.6, 1.6)).toBeCloseTo(0.12, 6);
    const slope = groundOf({ kind: 'slope', angle: 10, start: 1, length: 20 });
    // 0.5 m into a 20 m incline: the top there, not the incline's far end.
    expect(highestGroundIn(slope, 1, 1.5)).toBeCloseTo(groundHeightAt(slope, 1.5), 6);
    const gaps = groundOf({ kind: 'gaps' });
    expect(highestGroundIn(gaps, 2.01, 2.24)).toBe(-1);
    expect(highestGroundIn(gaps, 1.9, 2.35)).toBe(0);
  });
});

describe('the camera height', () => {
  const fps = 30;

  it('climbs stairs with the character as a smooth ramp, no jumps between frames', () => {
    const ground = groundOf({ kind: 'stairs' });
    const frames = 240;
    const x = (f: number) => (f / frames) * 7;
    const scene = sceneOf(walkerWorldClip(worldOf(ground), frames, x, (f) => groundHeightAt(ground, x(f))));
    const base = scene.world!.base;
    expect(base).toHaveLength(frames);
    expect(base[0]).toBeCloseTo(0, 5);
    expect(base[frames - 1]).toBeCloseTo(0.6, 2);
    let largest = 0;
    for (let f = 1; f < frames; f++) {
      expect(base[f]!).toBeGreaterThanOrEqual(base[f - 1]! - 1e-6);
      largest = Math.max(largest, base[f]! - base[f - 1]!);
    }
    // Each 6 cm step is spread over the 31-frame window (two steps fit in it here): never a tenth of a step from one frame to the next.
    expect(largest).toBeLessThanOrEqual((2 * 0.06) / 31 + 1e-6);
    expect(largest).toBeLessThan(0.006);
  });

  it('stays on the platforms over a narrow gap, and goes down to the floor of a pit the character fell into', () => {
    const ground = groundOf({ kind: 'gaps' });
    // Walking from 1 m to 3.5 m over the first gap (2 m to 2.25 m), feet on the platforms.
    const over = sceneOf(walkerWorldClip(worldOf(ground), 90, (f) => 1 + f / 36));
    expect(Math.min(...over.world!.base)).toBeCloseTo(0, 5);
    expect(Math.max(...over.world!.base)).toBeCloseTo(0, 5);
    // Into the pit: at 2.12 m the walker drops to the floor 1 m down and lies there.
    const fell = sceneOf(walkerWorldClip(worldOf(ground), 90, () => 2.12, (f) => (f < 30 ? 0 : -Math.min(1, (f - 30) / 10))));
    const base = fell.world!.base;
    expect(base[0]).toBeCloseTo(0, 5);
    expect(base[89]).toBeCloseTo(-1, 5);
  });

  it('does not follow a jump on flat ground', () => {
    const ground = groundOf({ kind: 'flat' });
    const base = cameraBase(decodeClip(walkerWorldClip(worldOf(ground, [{ time: 0.5, body: 0, x: 0, y: 40 }]), 60, () => 0, (f) => Math.max(0, Math.sin(f / 10)) * 0.4)).frames, pelvis, ground, fps);
    expect([...base].every((b) => Math.abs(b) < 1e-9)).toBe(true);
  });
});

describe('push arrows', () => {
  const pushes = [
    { time: 2, body: 0, x: 30, y: 0 },
    { time: 2.2, body: 1, x: 0, y: 0 },
  ];

  it(`shows a push for ${PUSH_SHOW_S} s from its time, ageing from 0 towards 1, and never a zero impulse`, () => {
    expect(pushesShownAt(pushes, 1.95)).toEqual([]);
    expect(pushesShownAt(pushes, 2)).toEqual([{ push: pushes[0], age: 0 }]);
    expect(pushesShownAt(pushes, 2.25)[0]!.age).toBeCloseTo(0.5, 6);
    expect(pushesShownAt(pushes, 2 + PUSH_SHOW_S - 0.01)).toHaveLength(1);
    expect(pushesShownAt(pushes, 2 + PUSH_SHOW_S)).toEqual([]);
  });

  it('points along the impulse, ends at the body, and grows with the impulse within bounds', () => {
    const arrow = pushArrow(30, 0, 1, 0.9, 0.1)!;
    expect(arrow.tipX).toBeCloseTo(0.9, 9);
    expect(arrow.tipY).toBeCloseTo(0.9, 9);
    expect(arrow.tailX).toBeLessThan(arrow.tipX);
    expect(arrow.tailY).toBeCloseTo(0.9, 9);
    expect(arrow.length).toBeCloseTo(0.6, 9);
    const up = pushArrow(0, 10, 0, 1)!;
    expect(up.tailY).toBeLessThan(up.tipY);
    expect(pushArrow(1, 0, 0, 0)!.length).toBe(ARROW_MIN_M);
    expect(pushArrow(-150, 150, 0, 0)!.length).toBe(ARROW_MAX_M);
    expect(pushArrow(0, 0, 0, 0)).toBeUndefined();
  });
});

describe('drawing a world', () => {
  it('fills the pieces in view, strokes their tops and reports the frame view', () => {
    const ground = groundOf({ kind: 'stairs' });
    const scene = sceneOf(walkerWorldClip(worldOf(ground), 10, () => 0));
    const ctx = recorder();
    const view = drawScene(ctx, 640, 320, scene, 0);
    // 640 px wide at the scale the walker gets: about ±2 m around the pelvis, so the flat ground and the first steps.
    const half = 320 / view.scale;
    expect(view.groundDrawn).toBe(piecesInView(ground.pieces, -half, half)[1]);
    expect(view.groundDrawn).toBeGreaterThanOrEqual(3);
    // Four corners per piece, filled in one path.
    expect(ctx.__calls.filter((c) => c === 'closePath()').length).toBeGreaterThanOrEqual(view.groundDrawn);
    expect(view.originY).toBe(256);
    expect(view.originX).toBeCloseTo(320, 6);
  });

  it('draws an arrow while a push is shown and none after', () => {
    const scene = sceneOf(walkerWorldClip(worldOf(groundOf({ kind: 'flat' }), [{ time: 0.5, body: pelvis, x: 40, y: 0 }]), 60, () => 0));
    expect(drawScene(recorder(), 640, 320, scene, 10).pushesShown).toBe(0);
    expect(drawScene(recorder(), 640, 320, scene, 15).pushesShown).toBe(1);
    expect(drawScene(recorder(), 640, 320, scene, 29).pushesShown).toBe(1);
    expect(drawScene(recorder(), 640, 320, scene, 30).pushesShown).toBe(0);
  });

  it('marks the canvas with the terrain and what the frame drew; a clip without a world is the flat ground', () => {
    const ground = groundOf({ kind: 'stairs' });
    const { unmount } = render(<ClipPlayer scene={sceneOf(walkerWorldClip(worldOf(ground), 30, (f) => f / 10))} label="Clip" controls autoplay={false} />);
    const canvas = screen.getByRole('img', { name: 'Clip' }) as HTMLCanvasElement;
    expect(canvas.dataset.terrain).toBe('stairs');
    expect(canvas.dataset.groundPieces).toBe('11');
    expect(Number(canvas.dataset.groundDrawn)).toBeGreaterThanOrEqual(3);
    const [originX, originY, scale] = canvas.dataset.worldView!.split(' ').map(Number);
    expect(originY).toBe(256);
    expect(scale).toBeGreaterThan(0);
    fireEvent.change(screen.getByRole('slider', { name: 'Position' }), { target: { value: '29' } });
    // The camera followed the pelvis 2.9 m on.
    expect(Number(canvas.dataset.worldView!.split(' ')[0])).toBeCloseTo(originX! - 2.9 * scale!, 0);
    unmount();

    render(<ClipPlayer scene={sceneOf(walkerClip(30, 30))} label="Clip" />);
    const flat = screen.getByRole('img', { name: 'Clip' }) as HTMLCanvasElement;
    expect(flat.dataset.terrain).toBe('flat');
    expect(flat.dataset.groundPieces).toBe('0');
    expect(flat.dataset.groundDrawn).toBe('0');
  });
});
