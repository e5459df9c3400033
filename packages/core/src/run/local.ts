import { EpisodeRunner } from '../episode/episode.js';
import { ExperimentRun, type GenerationStats } from './run.js';

export type GenerationListener = (stats: GenerationStats, run: ExperimentRun) => void;

/** Runs a whole experiment in this thread with core's evaluator. */
export function runExperiment(configInput: unknown, onGeneration?: GenerationListener): ExperimentRun {
  const run = ExperimentRun.create(configInput);
  continueRun(run, { onGeneration });
  return run;
}

/** Continues a run in this thread until it is done or has completed `untilGeneration` generations. */
export function continueRun(run: ExperimentRun, options: { onGeneration?: GenerationListener; untilGeneration?: number } = {}): void {
  const runner = new EpisodeRunner(run.experiment);
  const until = options.untilGeneration ?? Infinity;
  while (!run.done && run.generation < until) {
    const stats = run.tell(run.ask().map((genome) => runner.run(genome, { recordClip: false })));
    options.onGeneration?.(stats, run);
  }
}
