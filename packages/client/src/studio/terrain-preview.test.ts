import { builtInSkeletons } from '@crowdanim/core/schema';
import { describe, expect, it } from 'vitest';
import { previewLayout, previewOf, TIMELINE_PX, type Preview } from './terrain-preview';

const walker = builtInSkeletons['walker-v1']!;
const ok = (input: Record<string, unknown>, seconds = 10): Preview => {
  const result = previewOf(input, walker, seconds);
  if (!result.ok) throw new Error(result.reason);
  return result.preview;
};

describe('the terrain preview', () => {
  it("draws core's ground of the terrain, from behind the spawn point to past its last feature, true to shape", () => {
    const preview = ok({ terrain: { kind: 'stairs' } });
    expect(preview.ground.kind).toBe('stairs');
    expect(preview.ground.pieces).toHaveLength(11);
    const layout = previewLayout(preview, 320, 120);
    // Ten steps of 0.5 m from 1 m: the last starts at 5.5 m; a metre more is shown.
    expect([layout.xMin, layout.xMax]).toEqual([-1, 6.5]);
    expect(layout.pieces).toHaveLength(11);
    expect(layout.pieces[0]).toMatchObject({ x0: -1, x1: 1, y0: 0 });
    expect(layout.pieces[10]).toMatchObject({ x0: 5.5, x1: 6.5 });
    expect(layout.pieces[10]!.y0).toBeCloseTo(0.6, 6);
    // Everything fits: the metres across the width, the character and the lowest ground above the time line.
    const toX = (x: number) => layout.originX + x * layout.scale;
    const toY = (y: number) => layout.originY - y * layout.scale;
    expect(toX(layout.xMin)).toBeGreaterThanOrEqual(0);
    expect(toX(layout.xMax)).toBeLessThanOrEqual(320);
    const head = Math.max(...layout.spawn.map((b) => b.y + Math.max(b.width, b.height) / 2));
    expect(toY(head)).toBeGreaterThanOrEqual(0);
    expect(toY(0)).toBeLessThanOrEqual(120 - TIMELINE_PX);
  });

  it('shows the character at its spawn pose, on the ground at x = 0', () => {
    const layout = previewLayout(ok({ terrain: { kind: 'flat' } }), 320, 120);
    expect(layout.spawn).toHaveLength(walker.bodies.length);
    const torso = walker.bodies.find((b) => b.name === walker.pelvis)!;
    expect(layout.spawn.find((b) => b.x === torso.position.x && b.y === torso.position.y)).toBeDefined();
    expect([layout.xMin, layout.xMax]).toEqual([-1, 4]);
  });

  it('keeps a deep pit and a long slope in view, and caps the length shown', () => {
    const gaps = previewLayout(ok({ terrain: { kind: 'gaps', depth: 3 } }), 320, 120);
    const toY = (y: number) => gaps.originY - y * gaps.scale;
    expect(toY(-3)).toBeLessThanOrEqual(120 - TIMELINE_PX);
    const slope = previewLayout(ok({ terrain: { kind: 'slope', length: 200 } }), 320, 120);
    expect(slope.xMax).toBe(40);
    expect(slope.pieces[slope.pieces.length - 1]!.x1).toBe(40);
  });

  it('marks every push on the time line, pointing along its impulse, random ones as core draws them', () => {
    const preview = ok(
      {
        terrain: { kind: 'flat' },
        pushes: [
          { time: 2.5, body: 'torso', impulse: { x: 30, y: 0 } },
          { time: 5, body: 'thigh_left', impulse: { x: 0, y: -20 } },
        ],
        randomPushes: { count: 3, seed: 4 },
      },
      10,
    );
    expect(preview.pushes).toHaveLength(5);
    const layout = previewLayout(preview, 320, 120);
    const { x0, x1 } = layout.timeline;
    const explicit = layout.markers.filter((m) => m.time === 2.5 || m.time === 5);
    expect(explicit.map((m) => [m.x, m.dx, m.dy])).toEqual([
      [x0 + 0.25 * (x1 - x0), 1, -0],
      [x0 + 0.5 * (x1 - x0), 0, 1],
    ]);
    // The seeded ones fall within their default window (1 s to 8 s), on the pelvis.
    const random = preview.pushes.filter((p) => p.time !== 2.5 && p.time !== 5);
    expect(random.every((p) => p.time >= 1 && p.time <= 8 && p.body === walker.pelvis)).toBe(true);
  });

  it('waits for a valid terrain, and leaves out a push on a body the skeleton lacks', () => {
    expect(previewOf({ terrain: { kind: 'stairs', stepHeight: 9 } }, walker, 10)).toEqual({ ok: false, reason: expect.stringMatching(/terrain/) });
    const preview = ok({ terrain: { kind: 'flat' }, pushes: [{ time: 1, body: 'head', impulse: { x: 10 } }, { time: 2, body: 'torso', impulse: { x: 10 } }] });
    expect(preview.pushes.map((p) => p.body)).toEqual(['torso']);
  });
});
