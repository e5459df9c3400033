import { describe, expect, it } from 'vitest';
import { parseExperimentConfig, resolveExperiment } from '../config/experiment.js';
import { advanceClock, CLOCK_SPAN, controllerOutputs } from '../controller/clock.js';
import { decodeGenome, randomGenome } from '../controller/genome.js';
import { EpisodeRunner, runEpisode } from '../episode/episode.js';
import { bodyPlan } from '../gait/body-plan.js';
import { genomeMirror, mirrorMaps, symmetrize } from '../gait/mirror.js';
import { PHYSICS } from '../physics/constants.js';
import { createRng } from '../rng/factory.js';
import { ExperimentRun } from '../run/run.js';
import { getBuiltInSkeleton } from '../skeleton/registry.js';
import { skeletonTemplates } from '../skeleton/templates.js';
import { fitnessPresets } from './presets.js';
import { combineTerms, fitnessTerms, PACE_BAND, type EpisodeStats } from './terms.js';

const standStill = (config: object) => {
  const experiment = resolveExperiment(parseExperimentConfig(config));
  return new EpisodeRunner(experiment).run(new Float32Array(experiment.layout.genomeLength));
};

describe('the natural priors', () => {
  it('natural-walk is the weighted sum of its documented terms', () => {
    const config = parseExperimentConfig({ episodeSeconds: 4 });
    expect(config.fitness.preset).toBe('natural-walk');
    const genome = randomGenome(resolveExperiment(config).layout, createRng('seeded', 7));
    const result = runEpisode(config, genome);
    expect(result.fitness).toBe(combineTerms(result.terms, fitnessPresets['natural-walk'].weights));
    for (const id of ['tilt', 'pelvisSpin', 'crouch', 'nonFootContact', 'offPace', 'asymmetry', 'energy'] as const) {
      expect(fitnessPresets['natural-walk'].weights[id], id).toBeLessThan(0);
    }
  });

  it('a walker held in its spawn pose scores no tilt, no crouch, no contact, and the whole pace band short', () => {
    const result = standStill({ episodeSeconds: 4, fitness: { terminate: false } });
    const plan = bodyPlan(getBuiltInSkeleton('walker'));
    expect(result.terms.tilt).toBeLessThan(1e-6);
    expect(result.terms.pelvisSpin).toBeLessThan(1e-4);
    expect(result.terms.crouch).toBeLessThan(0.01);
    expect(result.terms.nonFootContact).toBe(0);
    expect(result.terms.offPace).toBeCloseTo(PACE_BAND.low * plan.froudeSpeed * 4 - result.terms.distance, 9);
  });

  it('a body that collapses crouches, tilts and lies on its thighs and torso; terminateOnContact ends it there', () => {
    // The paper's torque network with random weights throws the walker down within a second or two.
    const collapse = (fitness: object) => {
      const experiment = resolveExperiment(parseExperimentConfig({ version: 1, episodeSeconds: 4, fitness: { preset: 'walk', terminate: false, ...fitness } }));
      return new EpisodeRunner(experiment).run(randomGenome(experiment.layout, createRng('seeded', 2)));
    };
    const limp = collapse({});
    expect(limp.terms.crouch).toBeGreaterThan(0.3);
    expect(limp.terms.nonFootContact).toBeGreaterThan(1);
    expect(limp.terms.tilt).toBeGreaterThan(1);
    const ended = collapse({ terminateOnContact: true });
    expect(ended.terminated).toBe(true);
    expect(ended.terms.fell).toBe(1);
    expect(ended.steps).toBeLessThan(limp.steps);
    expect(ended.terms.nonFootContact).toBeCloseTo(PHYSICS.timeStep, 12);
  });

  it('offPace counts metres outside the pace band of the Froude speed over the planned episode', () => {
    const stats = { pelvisStartX: 0, froudeSpeed: 1.5, plannedSeconds: 10 } as EpisodeStats;
    const at = (distance: number) => fitnessTerms.offPace.compute({ ...stats, pelvisEndX: distance });
    const low = PACE_BAND.low * 15;
    const high = PACE_BAND.high * 15;
    expect(at(0)).toBeCloseTo(low, 12);
    expect(at(low - 2)).toBeCloseTo(2, 12);
    expect(at((low + high) / 2)).toBe(0);
    expect(at(high + 3)).toBeCloseTo(3, 12);
  });

  it('cost of transport is the positive joint work over weight and distance (at least 1 m)', () => {
    const config = parseExperimentConfig({ episodeSeconds: 3, fitness: { terminate: false } });
    const genome = randomGenome(resolveExperiment(config).layout, createRng('seeded', 11));
    const result = runEpisode(config, genome);
    expect(result.terms.costOfTransport).toBeGreaterThan(0);
    const stats = { positiveWork: 120, weight: 600, pelvisStartX: 0 } as EpisodeStats;
    expect(fitnessTerms.costOfTransport.compute({ ...stats, pelvisEndX: 4 })).toBeCloseTo(0.05, 12);
    expect(fitnessTerms.costOfTransport.compute({ ...stats, pelvisEndX: 0.2 })).toBeCloseTo(0.2, 12);
  });
});

describe('mirror symmetry', () => {
  const cases = [
    { name: 'walker', skeleton: 'walker' as unknown },
    { name: 'dinosaur (centre joints)', skeleton: 'dinosaur' as unknown },
    { name: 'quadruped', skeleton: skeletonTemplates['quadruped-v1'] as unknown },
  ];
  it.each(cases)('a symmetrized network answers the mirrored state with the mirrored action: $name', ({ skeleton }) => {
    for (const [hidden, observation] of [[[], 'gait'], [[8], 'gait'], [[7, 5], 'gait'], [[6], 'extended'], [[], 'paper']] as const) {
      const config = parseExperimentConfig({ skeleton, network: { hidden: [...hidden] }, observation, episodeSeconds: 2, fitness: { terminate: false } });
      const experiment = resolveExperiment(config);
      const mirror = genomeMirror(experiment.layout, mirrorMaps(experiment.skeleton, config.observation, bodyPlan(experiment.skeleton)));
      const genome = randomGenome(experiment.layout, createRng('seeded', 5));
      // The mirror of the mirror is the network itself.
      for (let i = 0; i < genome.length; i++) expect(mirror.index[mirror.index[i]!]).toBe(i);
      expect(runEpisode(config, genome).terms.asymmetry).toBeGreaterThan(1e-3);
      expect(runEpisode(config, symmetrize(genome, mirror)).terms.asymmetry).toBe(0);
    }
  });

  it('asymmetry is 0 when not weighed, and for a skeleton without mirrored bodies', () => {
    const config = parseExperimentConfig({ episodeSeconds: 2, fitness: { weights: { asymmetry: 0 } } });
    const genome = randomGenome(resolveExperiment(config).layout, createRng('seeded', 5));
    expect(runEpisode(config, genome).terms.asymmetry).toBe(0);
    const hopper = parseExperimentConfig({ skeleton: 'hopper', episodeSeconds: 2 });
    expect(runEpisode(hopper, randomGenome(resolveExperiment(hopper).layout, createRng('seeded', 5))).terms.asymmetry).toBe(0);
  });

  it('a symmetric network: the run evaluates and keeps the symmetric part of every candidate', () => {
    const seeded = randomGenome(resolveExperiment(parseExperimentConfig({})).layout, createRng('seeded', 9));
    const encoded = Buffer.from(seeded.buffer).toString('base64');
    const run = ExperimentRun.create({ population: 4, generations: 3, episodeSeconds: 1, initialPopulation: [encoded] });
    expect(run.config.network.symmetric).toBe(true);
    const experiment = run.experiment;
    const mirror = genomeMirror(experiment.layout, mirrorMaps(experiment.skeleton, run.config.observation, bodyPlan(experiment.skeleton)));
    // A seeded genome enters as its symmetric part.
    expect(Array.from(run.ask()[0]!)).toEqual(Array.from(symmetrize(seeded, mirror)));
    while (!run.done) {
      const candidates = run.ask();
      for (const genome of candidates) expect(Array.from(genome)).toEqual(Array.from(symmetrize(genome, mirror)));
      run.tell(candidates.map((genome) => runEpisode(run.config, genome)));
    }
    expect(runEpisode(run.config, decodeGenome(run.best!.genome)).terms.asymmetry).toBe(0);
    // A checkpoint resumes to the same end.
    const again = ExperimentRun.create({ population: 4, generations: 3, episodeSeconds: 1, initialPopulation: [encoded] });
    again.tell(again.ask().map((genome) => runEpisode(again.config, genome)));
    const resumed = ExperimentRun.restore(again.checkpoint());
    while (!resumed.done) resumed.tell(resumed.ask().map((genome) => runEpisode(resumed.config, genome)));
    expect(resumed.best).toEqual(run.best);
    expect(resumed.history).toEqual(run.history);
    const plain = ExperimentRun.create({ population: 4, episodeSeconds: 1, network: { symmetric: false } });
    expect(runEpisode(plain.config, plain.ask()[1]!).terms.asymmetry).toBeGreaterThan(0);
  });
});

describe('the adaptive clock', () => {
  it('advances at clockHz, from half to one and a half times it by the network\'s last output', () => {
    const dt = PHYSICS.timeStep;
    expect(advanceClock(0, 1, 0, dt)).toBeCloseTo(2 * Math.PI * dt, 15);
    expect(advanceClock(1, 1, 1, dt) - 1).toBeCloseTo(2 * Math.PI * (1 + CLOCK_SPAN) * dt, 12);
    expect(advanceClock(0, 1, -5, dt)).toBeCloseTo(2 * Math.PI * (1 - CLOCK_SPAN) * dt, 15);
  });

  it('adds one output to the network, and the output changes the motion', () => {
    const walker = getBuiltInSkeleton('walker');
    expect(controllerOutputs(walker, { clock: 'adaptive' })).toBe(5);
    expect(controllerOutputs(walker, {})).toBe(4);
    const config = parseExperimentConfig({ network: { hidden: [] }, episodeSeconds: 3, fitness: { terminate: false } });
    const experiment = resolveExperiment(config);
    expect(experiment.layout.sizes).toEqual([21, 5]);
    const genome = randomGenome(experiment.layout, createRng('seeded', 2));
    const faster = Float32Array.from(genome);
    // The clock output's bias is the layout's last value.
    faster[faster.length - 1] = 3;
    const a = runEpisode(config, genome);
    expect(Buffer.from(runEpisode(config, Float32Array.from(genome)).clip).equals(Buffer.from(a.clip))).toBe(true);
    expect(Buffer.from(runEpisode(config, faster).clip).equals(Buffer.from(a.clip))).toBe(false);
  });
});
