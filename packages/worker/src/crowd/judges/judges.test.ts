import { readFileSync } from 'node:fs';
import { decodeClip, decodeGenome, parseExperimentConfig, resolveExperiment, runEpisode, skeletonSpecOf, type DecodedClip } from '@crowdanim/core/sim';
import { describe, expect, it } from 'vitest';
import { judge as balance } from './balance-judge.js';
import { judge as rhythm } from './rhythm-judge.js';

const fixture = JSON.parse(readFileSync(new URL('./fixtures/walker-natural.json', import.meta.url), 'utf8')) as { config: unknown; genome: string };
const config = parseExperimentConfig(fixture.config);
const spec = skeletonSpecOf(config);
const walk = decodeClip(runEpisode(config, decodeGenome(fixture.genome)).clip);
const still = decodeClip(runEpisode({ ...config, fitness: { terminate: false } }, new Float32Array(resolveExperiment(config).layout.genomeLength)).clip);

/** The clip with every frame's poses changed by `change(body index, pose, frame)`. */
const altered = (clip: DecodedClip, change: (b: number, pose: [number, number, number], f: number) => [number, number, number]): DecodedClip => ({
  ...clip,
  frames: clip.frames.map((frame, f) => frame.map((pose, b) => change(b, pose, f))),
});
const body = (name: string) => walk.bodyNames.indexOf(name);

describe('the literature judges', () => {
  it('the rhythm judge likes a natural walk, not a body standing still or one leg held stiff', () => {
    expect(rhythm(walk, spec)).toBeGreaterThan(0.9);
    expect(rhythm(still, spec)).toBeLessThan(0.1);
    const right = [body('thigh_right'), body('shin_right')];
    const stiff = altered(walk, (b, pose) => (right.includes(b) ? [pose[0], pose[1], 0] : pose));
    expect(rhythm(stiff, spec)).toBeLessThan(rhythm(walk, spec) - 0.2);
  });

  it('the rhythm judge ignores the torso: a pitching torso on the same legs scores the same', () => {
    const torso = body('torso');
    const pitching = altered(walk, (b, pose, f) => (b === torso ? [pose[0], pose[1], pose[2] + 0.5 * Math.sin(f / 3)] : pose));
    expect(rhythm(pitching, spec)).toBeCloseTo(rhythm(walk, spec), 10);
  });

  it('the balance judge scores a walk above standing still, and marks down a pitching torso and a body on the ground', () => {
    const walking = balance(walk, spec);
    expect(walking).toBeGreaterThan(balance(still, spec) + 0.2);
    const torso = body('torso');
    const pitching = altered(walk, (b, pose, f) => (b === torso ? [pose[0], pose[1], pose[2] + 0.5 * Math.sin(f / 3)] : pose));
    expect(balance(pitching, spec)).toBeLessThan(walking - 0.2);
    // Sunk 40 cm: the thighs are on the ground.
    const kneeling = altered(walk, (_b, pose) => [pose[0], pose[1] - 0.4, pose[2]]);
    expect(balance(kneeling, spec)).toBeLessThan(walking - 0.2);
  });
});
