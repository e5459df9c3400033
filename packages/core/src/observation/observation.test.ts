import { describe, expect, it } from 'vitest';
import { getBuiltInSkeleton } from '../skeleton/registry.js';
import { CharacterWorld } from '../physics/world.js';
import { PHYSICS } from '../physics/constants.js';
import { observationLabels, observationSize, writeObservation } from './observation.js';

describe('observation preset gait', () => {
  it.each(['walker-v1', 'hopper-v1', 'dinosaur-v1'])('%s: 2J + 3F + 7 entries, one label each', (id) => {
    const spec = getBuiltInSkeleton(id);
    expect(observationSize(spec, 'gait')).toBe(2 * spec.joints.length + 3 * spec.feet.length + 7);
    expect(observationLabels(spec, 'gait').length).toBe(observationSize(spec, 'gait'));
  });

  it('is centred: the spawn pose at rest reads 0 but for the joints, the feet and the clock', () => {
    const spec = getBuiltInSkeleton('walker-v1');
    const world = new CharacterWorld(spec);
    const out = new Float32Array(observationSize(spec, 'gait'));
    writeObservation(world, 'gait', 0, 10, out, 0.8);
    expect(Array.from(out.subarray(0, 5))).toEqual([0, 0, 0, 0, 0]);
    const labels = observationLabels(spec, 'gait');
    const at = (label: string) => out[labels.indexOf(label)]!;
    // hip range [-0.8, 1.5]: angle 0 maps to 2 * 0.8 / 2.3 - 1.
    expect(at('hip_left.angle')).toBeCloseTo((2 * 0.8) / 2.3 - 1, 6);
    expect(at('shin_left.contact')).toBe(-1);
    expect(at('clock.sin')).toBe(0);
    expect(at('clock.cos')).toBe(1);
    // A quarter period of the 0.8 Hz clock later, sin is 1.
    writeObservation(world, 'gait', 1 / (4 * 0.8), 10, out, 0.8);
    expect(at('clock.sin')).toBeCloseTo(1, 12);
  });

  it('reads motion: falling bodies give a negative vertical velocity and height, feet find the ground', () => {
    const spec = getBuiltInSkeleton('walker-v1');
    const world = new CharacterWorld(spec);
    for (let s = 0; s < 30; s++) world.step();
    const out = new Float32Array(observationSize(spec, 'gait'));
    writeObservation(world, 'gait', 30 * PHYSICS.timeStep, 10, out, 0.8);
    const labels = observationLabels(spec, 'gait');
    expect(out[labels.indexOf('torso.height')]!).toBeLessThan(0);
    expect(out[labels.indexOf('shin_left.contact')]!).toBe(1);
  });
});
