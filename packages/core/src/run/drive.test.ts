import { describe, expect, it } from 'vitest';
import { EpisodeRunner } from '../episode/episode.js';
import type { Genome } from '../controller/genome.js';
import { driveRun, type GenerationDone } from './drive.js';
import { runExperiment } from './local.js';
import { ExperimentRun } from './run.js';

const config = { optimizer: { id: 'ga' }, population: 8, generations: 3, episodeSeconds: 0.5, seed: 5 } as const;

/** Evaluates in this thread, one await per generation, as a pool would answer. */
function asyncEvaluator(run: ExperimentRun) {
  const runner = new EpisodeRunner(run.experiment);
  return { evaluate: (genomes: readonly Genome[]) => Promise.resolve(genomes.map((g) => runner.run(g, { recordClip: false }))) };
}

describe('driveRun', () => {
  it('ends a run exactly as core’s single-thread loop, reporting each generation', async () => {
    const run = ExperimentRun.create(config);
    const seen: GenerationDone[] = [];
    let clock = 0;
    await driveRun(run, asyncEvaluator(run), { now: () => ++clock, onGeneration: (done) => void seen.push(done) });
    const reference = runExperiment(config);
    expect(run.done).toBe(true);
    expect(run.checkpoint()).toEqual(reference.checkpoint());
    expect(seen.map((d) => d.stats.generation)).toEqual([0, 1, 2]);
    expect(seen.every((d) => d.candidates.length === 8 && d.results.length === 8 && d.endedAt > d.startedAt)).toBe(true);
  });

  it('stops after untilGeneration, and continues from there to the same end', async () => {
    const run = ExperimentRun.create(config);
    await driveRun(run, asyncEvaluator(run), { untilGeneration: 1 });
    expect(run.generation).toBe(1);
    await driveRun(run, asyncEvaluator(run));
    expect(run.checkpoint()).toEqual(runExperiment(config).checkpoint());
  });

  it('rejects with the evaluator’s error and leaves the generation untold', async () => {
    const run = ExperimentRun.create(config);
    const failing = { evaluate: () => Promise.reject(new Error('worker 2 died')) };
    await expect(driveRun(run, failing)).rejects.toThrow('worker 2 died');
    expect(run.generation).toBe(0);
  });
});
