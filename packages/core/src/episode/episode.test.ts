import { describe, expect, it } from 'vitest';
import { decodeClip } from '../clip/codec.js';
import { parseExperimentConfig, resolveExperiment } from '../config/experiment.js';
import { randomGenome } from '../controller/genome.js';
import { createRng } from '../rng/factory.js';
import { EpisodeRunner, evaluatePopulation, replayTorques, runEpisode } from './episode.js';

const config = parseExperimentConfig({ episodeSeconds: 4, population: 8 });
const experiment = resolveExperiment(config);
const genomes = Array.from({ length: 6 }, (_, i) => randomGenome(experiment.layout, createRng('seeded', 100 + i)));

describe('episode', () => {
  it('is deterministic: same config and genome give identical fitness, terms and clip bytes', () => {
    const a = runEpisode(config, genomes[0]!);
    const b = new EpisodeRunner(resolveExperiment(parseExperimentConfig(JSON.parse(JSON.stringify(config))))).run(genomes[0]!);
    expect(b.fitness).toBe(a.fitness);
    expect(b.terms).toEqual(a.terms);
    expect(Buffer.from(b.clip).equals(Buffer.from(a.clip))).toBe(true);
    const other = runEpisode(config, genomes[1]!);
    expect(other.fitness).not.toBe(a.fitness);
  });

  it('batched path = single-genome path, in any order', () => {
    const runner = new EpisodeRunner(experiment);
    const batched = evaluatePopulation(runner, genomes);
    const reversed = evaluatePopulation(runner, [...genomes].reverse()).reverse();
    genomes.forEach((genome, i) => {
      const single = runEpisode(config, genome);
      expect(batched[i]!.fitness).toBe(single.fitness);
      expect(reversed[i]!.fitness).toBe(single.fitness);
      expect(Buffer.from(batched[i]!.clip).equals(Buffer.from(single.clip))).toBe(true);
    });
  });

  it('records a 30 fps clip of every body, starting at the spawn pose', () => {
    const result = runEpisode(parseExperimentConfig({ episodeSeconds: 4, fitness: { terminate: false } }), genomes[0]!);
    const clip = decodeClip(result.clip);
    expect(clip.skeleton).toBe('walker-v1');
    expect(clip.fps).toBe(30);
    expect(clip.bodyNames).toEqual(['torso', 'thigh_left', 'shin_left', 'thigh_right', 'shin_right']);
    expect(clip.frames.length).toBe(4 * 30 + 1);
    const torso = experiment.skeleton.bodies[0]!;
    expect(clip.frames[0]![0]).toEqual([torso.position.x, Math.fround(torso.position.y), 0]);
    expect(result.steps).toBe(240);
  });

  it('ends the episode when the pelvis drops below the skeleton\'s threshold', () => {
    // A controller that pushes every joint to its limit collapses the walker.
    const collapse = randomGenome(experiment.layout, createRng('seeded', 1));
    const lastBias = experiment.layout.layers.at(-1)!.biasOffset;
    collapse.fill(0);
    for (let j = 0; j < 4; j++) collapse[lastBias + j] = j % 2 === 0 ? 3 : -3;
    const ended = runEpisode(config, collapse);
    expect(ended.terminated).toBe(true);
    expect(ended.steps).toBeLessThan(experiment.steps);
    expect(decodeClip(ended.clip).frames.length).toBe(1 + Math.floor(ended.steps / 2));
    const full = runEpisode(parseExperimentConfig({ ...config, fitness: { terminate: false } }), collapse);
    expect(full.steps).toBe(experiment.steps);
    expect(full.terms.timeStanding).toBeLessThan(full.steps / 60);
  });

  it('fitness is the weighted sum of the terms (walk = distance; steady-walk = distance + 0.1 s standing - 1 per fall)', () => {
    const result = runEpisode({ ...config, fitness: { preset: 'walk' } }, genomes[2]!);
    expect(result.fitness).toBe(result.terms.distance);
    const steady = runEpisode({ ...config, fitness: { preset: 'steady-walk' } }, genomes[2]!);
    expect(steady.fitness).toBe(steady.terms.distance + 0.1 * steady.terms.timeStanding + -1 * steady.terms.fell);
    expect(steady.terms.fell).toBe(steady.terminated ? 1 : 0);
    const mixed = parseExperimentConfig({ ...config, fitness: { preset: 'walk', weights: { energy: -0.5 } } });
    const withEnergy = runEpisode(mixed, genomes[2]!);
    expect(withEnergy.fitness).toBe(1 * withEnergy.terms.distance + -0.5 * withEnergy.terms.energy);
    expect(withEnergy.terms.energy).toBeGreaterThan(0);
  });

  it('replaying the recorded torques reproduces the motion (physics alone)', () => {
    const free = resolveExperiment(parseExperimentConfig({ episodeSeconds: 4, control: { actuation: 'torque' }, fitness: { terminate: false } }));
    const log = new Float64Array(free.steps * 4);
    const result = new EpisodeRunner(free).run(genomes[3]!, { torqueLog: log });
    const finalX = replayTorques(free, log, free.steps);
    const clip = decodeClip(result.clip);
    expect(clip.frames.at(-1)![0]![0]).toBe(Math.fround(finalX));
  });

  it('simulates every built-in skeleton', () => {
    for (const skeleton of ['walker', 'hopper', 'dinosaur']) {
      const c = resolveExperiment(parseExperimentConfig({ skeleton, episodeSeconds: 2, observation: 'extended' }));
      const result = new EpisodeRunner(c).run(randomGenome(c.layout, createRng('chaos', 5)));
      expect(Number.isFinite(result.fitness)).toBe(true);
      expect(decodeClip(result.clip).bodyNames.length).toBe(c.skeleton.bodies.length);
    }
  });
});
