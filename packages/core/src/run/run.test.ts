import { describe, expect, it } from 'vitest';
import { parseExperimentConfig, resolveExperiment } from '../config/experiment.js';
import { encodeGenome, randomGenome } from '../controller/genome.js';
import { runEpisode } from '../episode/episode.js';
import { createRng } from '../rng/factory.js';
import { continueRun, runExperiment } from './local.js';
import { ExperimentRun } from './run.js';

const small = { population: 8, generations: 4, episodeSeconds: 1.5 } as const;

describe('run', () => {
  it.each(['de', 'ga'])('same config and seed give the same history and best genome (%s)', (id) => {
    const config = { ...small, optimizer: { id } };
    const a = runExperiment(config);
    const b = runExperiment(JSON.parse(JSON.stringify(config)));
    expect(b.history).toEqual(a.history);
    expect(b.best).toEqual(a.best);
    const c = runExperiment({ ...config, seed: 2 });
    expect(c.history).not.toEqual(a.history);
  });

  it('checkpoint and resume end bit-identical to an uninterrupted run, for every noise kind but builtin', () => {
    for (const noise of ['seeded', 'chaos'] as const) {
      const config = { ...small, noise, generations: 5 };
      const straight = runExperiment(config);
      const first = ExperimentRun.create(config);
      continueRun(first, { untilGeneration: 2 });
      const saved = JSON.parse(JSON.stringify(first.checkpoint()));
      const resumed = ExperimentRun.restore(saved);
      expect(resumed.generation).toBe(2);
      continueRun(resumed);
      expect(resumed.history).toEqual(straight.history);
      expect(resumed.best).toEqual(straight.best);
      expect(resumed.checkpoint()).toEqual(straight.checkpoint());
    }
  });

  it('honours the initial population: its genomes are generation 0\'s first candidates (as they are, without a symmetric network)', () => {
    const plain = { ...small, network: { symmetric: false } };
    const layout = resolveExperiment(parseExperimentConfig(plain)).layout;
    const seeds = [randomGenome(layout, createRng('seeded', 42)), randomGenome(layout, createRng('seeded', 43))];
    for (const id of ['de', 'ga']) {
      const run = ExperimentRun.create({ ...plain, optimizer: { id }, initialPopulation: seeds.map(encodeGenome) });
      const candidates = run.ask();
      expect(candidates.length).toBe(8);
      expect(Array.from(candidates[0]!)).toEqual(Array.from(seeds[0]!));
      expect(Array.from(candidates[1]!)).toEqual(Array.from(seeds[1]!));
    }
  });

  it('records per-generation statistics', () => {
    const run = runExperiment(small);
    expect(run.history.map((h) => h.generation)).toEqual([0, 1, 2, 3]);
    for (const h of run.history) {
      expect(h.best).toBeGreaterThanOrEqual(h.mean);
      expect(h.std).toBeGreaterThanOrEqual(0);
      expect(h.diversity).toBeGreaterThan(0);
    }
    expect(run.history.at(-1)!.evaluations).toBe(32);
    expect(run.best!.fitness).toBe(Math.max(...run.history.map((h) => h.best)));
    expect(() => run.ask()).toThrow(/finished/);
  });

  it('keeps a hall of fame of the best distinct genomes, best first', () => {
    const run = runExperiment({ ...small, generations: 3 });
    const fame = run.hallOfFame;
    expect(fame.length).toBe(16);
    expect(new Set(fame.map((f) => f.genome)).size).toBe(16);
    for (let i = 1; i < fame.length; i++) expect(fame[i - 1]!.fitness).toBeGreaterThanOrEqual(fame[i]!.fitness);
    expect(fame[0]).toEqual(run.best);
    expect(fame[0]!.fitness).toBe(Math.max(...run.history.map((h) => h.best)));
  });

  it('rejects a corrupt checkpoint with the field named', () => {
    const checkpoint = JSON.parse(JSON.stringify(runExperiment(small).checkpoint()));
    checkpoint.rngState = { kind: 'seeded', words: [1, 2] };
    expect(() => ExperimentRun.restore(checkpoint)).toThrow(/invalid checkpoint: rngState/);
  });
});

describe('learning', () => {
  it('DE on the walk preset clearly improves the walker\'s best distance within a small budget', () => {
    // Budget: population 32 x 30 generations = 960 episodes of 4 s (about 5 s here), network 21:12:4.
    const run = runExperiment({
      population: 32,
      generations: 30,
      episodeSeconds: 4,
      seed: 3,
      network: { hidden: [12] },
      optimizer: { id: 'de', params: { F: 0.5, CR: 0.9 } },
    });
    const first = run.history[0]!.best;
    const last = run.best!.fitness;
    console.log(`learning: walker DE best distance ${first.toFixed(3)} m (generation 0) -> ${last.toFixed(3)} m (after 30 generations)`);
    expect(last).toBeGreaterThan(first + 0.2);
    expect(last).toBeGreaterThan(first * 1.2);
  });
});

describe('several starts (optimizer.starts)', () => {
  const multi = { population: 6, generations: 9, episodeSeconds: 1, optimizer: { starts: { count: 3, trial: 2 } } } as const;
  const evaluate = (run: ExperimentRun) => run.tell(run.ask().map((genome) => runEpisode(run.config, genome)));

  it('gives each start its trial in turn, from a generation 0 of its own, then goes on with the best', () => {
    const seeded = randomGenome(resolveExperiment(parseExperimentConfig({ ...multi, network: { symmetric: false } })).layout, createRng('seeded', 3));
    const run = ExperimentRun.create({ ...multi, network: { symmetric: false }, initialPopulation: [encodeGenome(seeded)] });
    const firsts: Float32Array[][] = [];
    while (!run.done) {
      if (run.generation % 2 === 0 && run.generation < 6) firsts.push(run.ask());
      evaluate(run);
    }
    // Every start begins with the seeded genome, then random networks of its own.
    for (const population of firsts) expect(Array.from(population[0]!)).toEqual(Array.from(seeded));
    expect(Array.from(firsts[1]![1]!)).not.toEqual(Array.from(firsts[0]![1]!));
    expect(Array.from(firsts[2]![1]!)).not.toEqual(Array.from(firsts[1]![1]!));
    // The chosen start is the one whose trial saw the best fitness.
    const trialBests = [0, 1, 2].map((s) => Math.max(run.history[2 * s]!.best, run.history[2 * s + 1]!.best));
    const chosen = (run.checkpoint().optimizerState as { chosen: number }).chosen;
    expect(chosen).toBe(trialBests.indexOf(Math.max(...trialBests)));
    expect(run.history).toHaveLength(9);
  });

  it('resumes from a checkpoint during a trial or after the choice to the same end, and one start is the plain run', () => {
    const straight = runExperiment(multi);
    for (const stop of [3, 7]) {
      const partial = ExperimentRun.create(multi);
      while (partial.generation < stop) evaluate(partial);
      const resumed = ExperimentRun.restore(JSON.parse(JSON.stringify(partial.checkpoint())));
      while (!resumed.done) evaluate(resumed);
      expect(resumed.history).toEqual(straight.history);
      expect(resumed.best).toEqual(straight.best);
    }
    const one = { population: 6, generations: 3, episodeSeconds: 1, optimizer: { id: 'sep-cma-es' } };
    expect(parseExperimentConfig({ version: 2, ...one }).optimizer).not.toHaveProperty('starts');
    expect(parseExperimentConfig(one).optimizer.starts).toEqual({ count: 2, trial: 47 });
    expect(() => parseExperimentConfig({ optimizer: { starts: { count: 9, trial: 5 } } })).toThrow(/optimizer\.starts\.count/);
    // A count of 1 is the plain run: one optimiser state, whatever the trial.
    const plain = runExperiment({ ...one, optimizer: { ...one.optimizer, starts: { count: 1, trial: 1 } } });
    expect(plain.history).toEqual(runExperiment({ ...one, optimizer: { ...one.optimizer, starts: { count: 1, trial: 50 } } }).history);
    expect(plain.checkpoint().optimizerState).toHaveProperty('strategy');
  });
});
