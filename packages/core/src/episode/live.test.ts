import { Box, Vec2, World } from 'planck';
import { describe, expect, it } from 'vitest';
import { decodeClip } from '../clip/codec.js';
import { parseExperimentConfig, resolveExperiment, type ResolvedExperiment } from '../config/experiment.js';
import { genomeToBytes, randomGenome, type Genome } from '../controller/genome.js';
import { createRng } from '../rng/factory.js';
import { createCharacter } from '../runtime.js';
import { runEpisode } from './episode.js';
import { LiveEpisode, replaySession } from './live.js';

function setup(input: unknown, seed: number): { experiment: ResolvedExperiment; genome: Genome } {
  const experiment = resolveExperiment(parseExperimentConfig(input));
  const genome = randomGenome(experiment.layout, createRng('seeded', seed));
  // Small weights: a controller that moves without collapsing at once.
  for (let i = 0; i < genome.length; i++) genome[i] = genome[i]! * 0.5;
  return { experiment, genome };
}

/** The live run's poses every other step (the clip's 30 fps), for as many steps as the episode took. */
function liveFrames(experiment: ResolvedExperiment, genome: Genome, steps: number): Float32Array[] {
  const live = new LiveEpisode(experiment, genome);
  const frames = [live.pose()];
  for (let s = 0; s < steps; s++) {
    live.step();
    if (live.stepCount % 2 === 0) frames.push(live.pose());
  }
  return frames;
}

const CASES: [string, unknown][] = [
  ['version 3 (servo, adaptive clock, gait observation)', { skeleton: 'walker', episodeSeconds: 6 }],
  ['version 1 (torque, paper observation)', { version: 1, skeleton: 'walker', episodeSeconds: 6 }],
  ['stairs and pushes', { skeleton: 'walker', episodeSeconds: 6, scenarios: [{ terrain: { kind: 'stairs', start: 0.6 }, pushes: [{ time: 0.5, body: 'torso', impulse: { x: 20, y: 0 } }], randomPushes: { count: 2, seed: 3, from: 1, to: 4 } }] }],
  ['the hopper on a slope', { skeleton: 'hopper', episodeSeconds: 6, scenarios: [{ terrain: { kind: 'slope', angle: 8 } }] }],
];

describe('LiveEpisode', () => {
  it.each(CASES)('without pushes equals the clip of runEpisode bit for bit: %s', (_name, input) => {
    const { experiment, genome } = setup(input, 11);
    const result = runEpisode(input, genome);
    const clip = decodeClip(result.clip);
    const frames = liveFrames(experiment, genome, result.steps);
    expect(frames.length).toBe(clip.frames.length);
    let differing = 0;
    clip.frames.forEach((frame, f) => {
      frame.forEach((pose, b) => {
        for (let k = 0; k < 3; k++) if (!Object.is(pose[k], frames[f]![b * 3 + k])) differing++;
      });
    });
    expect(differing).toBe(0);
  });

  it('a recorded session (pushes and boxes at their steps) replays identically', () => {
    const { experiment, genome } = setup({ skeleton: 'walker', episodeSeconds: 6 }, 5);
    const live = new LiveEpisode(experiment, genome, { terrain: { kind: 'rough', amplitude: 0.05, wavelength: 1, seed: 2, start: 1, length: 20 } });
    const poses: Float32Array[] = [];
    for (let s = 0; s < 300; s++) {
      if (s === 40) live.push(0, 35, 0);
      if (s === 90) live.dropBox(0.4, 2, 0.3);
      if (s === 150) live.push(1, -20, 10);
      live.step();
      poses.push(live.pose());
    }
    expect(live.session.events.map((e) => [e.step, e.kind])).toEqual([
      [40, 'push'],
      [90, 'box'],
      [150, 'push'],
    ]);
    const again: Float32Array[] = [];
    const replayed = replaySession(experiment, genome, structuredClone(live.session), 300, (run) => again.push(run.pose()));
    expect(again).toEqual(poses);
    expect(replayed.boxPoses()).toEqual(live.boxPoses());
    // And the pushes changed the motion: not the run without them.
    const plain = replaySession(experiment, genome, { ...live.session, events: [] }, 300);
    expect(plain.pose()).not.toEqual(live.pose());
  });

  it('says a hard push made it fall, with when, and counts a gentle one as survived', () => {
    const { experiment } = setup({ skeleton: 'walker', episodeSeconds: 6 }, 1);
    // Zero weights: the servos hold the spawn pose, so the character stands still.
    const genome = new Float32Array(experiment.layout.genomeLength);
    const live = new LiveEpisode(experiment, genome, { recoverSeconds: 1 });
    for (let s = 0; s < 30; s++) live.step();
    live.push(0, 1, 0);
    expect(live.step().lastPush).toBe('pending');
    for (let s = 0; s < 70; s++) live.step();
    expect(live.status()).toMatchObject({ pushes: 1, survived: 1, lastPush: 'recovered', standing: true, fellAt: undefined });
    live.push(0, 140, 0);
    let status = live.step();
    for (let s = 0; s < 300 && status.fellAt === undefined; s++) status = live.step();
    expect(status).toMatchObject({ pushes: 2, survived: 1, lastPush: 'fell', standing: false });
    expect(status.fellAt).toBeGreaterThan(101 / 60);
    expect(status.fellAt).toBeLessThan(6);
  });
});

describe('core/runtime createCharacter', () => {
  it('in its own world moves as the live episode does', () => {
    const { experiment, genome } = setup({ skeleton: 'walker', episodeSeconds: 6 }, 11);
    const character = createCharacter({ config: experiment.config, genome: genomeToBytes(genome) });
    const live = new LiveEpisode(experiment, genome);
    for (let s = 0; s < 120; s++) {
      character.step();
      live.step();
    }
    const pose = live.pose();
    const spawn = experiment.skeleton.bodies;
    character.pose().forEach((p, b) => {
      expect(Math.fround(p.x)).toBe(pose[b * 3]);
      expect(Math.fround(p.angle - spawn[b]!.angle)).toBe(pose[b * 3 + 2]);
    });
    expect(character.steps).toBe(120);
  });

  it("in a host's world at an offset moves as at the origin, shifted", () => {
    const { experiment, genome } = setup({ skeleton: 'walker', episodeSeconds: 6 }, 11);
    const world = new World({ gravity: new Vec2(0, -9.81), continuousPhysics: false });
    world.createBody({ type: 'static' }).createFixture({ shape: new Box(1025, 0.5, new Vec2(975, -0.5), 0), friction: 1 });
    const character = createCharacter({ config: experiment.config, genome, world, position: { x: 10, y: 0 } });
    const alone = createCharacter({ config: experiment.config, genome });
    for (let s = 0; s < 90; s++) {
      character.step();
      alone.step();
    }
    const shifted = character.pose();
    alone.pose().forEach((p, b) => {
      expect(shifted[b]!.x - 10).toBeCloseTo(p.x, 3);
      expect(shifted[b]!.y).toBeCloseTo(p.y, 3);
    });
    expect(character.standing()).toBe(alone.standing());
    expect(() => character.push('tail', { x: 1, y: 0 })).toThrow(/no body "tail"/);
  });
});
