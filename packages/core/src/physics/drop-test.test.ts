import { describe, expect, it } from 'vitest';
import { decodeClip } from '../clip/codec.js';
import { builtInSkeletons } from '../skeleton/registry.js';
import { skeletonSpecSchema } from '../skeleton/spec.js';
import { skeletonTemplates } from '../skeleton/templates.js';
import { dropTest } from './drop-test.js';

describe('dropTest', () => {
  it('holds the hopper up with its motors, then lets it fold, recorded as a 3 s clip', () => {
    const result = dropTest(builtInSkeletons['hopper-v1']!);
    expect(result.standsHeld).toBe(true);
    expect(result.standsLimp).toBe(false);
    expect(result.fellAt).toBeGreaterThan(1.5);
    expect(result.heldContacts).toEqual([]);
    expect(result.jointSeparation.metres).toBeLessThan(0.05);
    expect(result.summary).toMatch(/^Stands with its motors holding the pose; folds when limp \(pelvis 0\.\d\d m\)\.$/);
  });

  it('records the walker, balanced on straight legs, standing even when limp', () => {
    const result = dropTest(builtInSkeletons['walker-v1']!);
    expect(result.summary).toBe('Stands with its motors holding the pose; stays up when limp.');
    const clip = decodeClip(result.clip);
    expect(clip.frames).toHaveLength(91);
    expect(clip.bodyNames).toEqual(['torso', 'thigh_left', 'shin_left', 'thigh_right', 'shin_right']);
  });

  it('is the same bit for bit each time', () => {
    const spec = skeletonTemplates['quadruped-v1']!;
    expect(dropTest(spec).clip).toEqual(dropTest(spec).clip);
  });

  it('says so when a character falls even with its motors on', () => {
    // A tall pole leaning over one small foot tips over.
    const pole = skeletonSpecSchema.parse({
      id: 'pole-v1',
      bodies: [
        { name: 'pole', shape: 'box', width: 0.1, height: 1.6, position: { x: 0.3, y: 0.91 }, angle: 0.4, density: 100 },
        { name: 'foot', shape: 'box', width: 0.1, height: 0.1, position: { x: 0, y: 0.06 }, density: 100 },
      ],
      joints: [{ name: 'ankle', parent: 'pole', child: 'foot', anchor: { x: 0, y: 0.1 }, lowerAngle: -0.1, upperAngle: 0.1, maxTorque: 5 }],
      pelvis: 'pole',
      feet: ['foot'],
      pelvisMinHeight: 0.5,
    });
    const result = dropTest(pole);
    expect(result.standsHeld).toBe(false);
    expect(result.summary).toMatch(/^Falls while its motors hold the pose \(pelvis below 0\.5 m after 1\.\d s\)/);
    expect(result.heldContacts).toEqual(['pole']);
  });
});
