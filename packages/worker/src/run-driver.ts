import { driveRun as driveGenerations, type ExperimentRun, type GenerationStats } from '@crowdanim/core/sim';
import type { EvaluationPool } from './pool.js';

export interface DriveOptions {
  /** Stops the run: the current generation's evaluation is abandoned and the promise rejects with an AbortError. */
  signal?: AbortSignal;
  /** Called after every generation, e.g. to write a checkpoint. */
  onGeneration?: (stats: GenerationStats, run: ExperimentRun, seconds: number) => void | Promise<void>;
  /** Stop after this many completed generations (default: the config's). */
  untilGeneration?: number;
}

/** What driving a run needs of a pool: the local EvaluationPool and the queue's QueuePool alike. */
export type RunEvaluator = Pick<EvaluationPool, 'configure' | 'evaluate'>;

/**
 * Drives a run's generations on a pool with core's one ask -> evaluate ->
 * tell loop (driveRun in core/src/run/drive.ts), configuring the pool
 * first. Pause and resume are the pool's (`pool.pause()`, `pool.resume()`);
 * cancel is the signal.
 */
export async function driveRun(run: ExperimentRun, pool: RunEvaluator, options: DriveOptions = {}): Promise<void> {
  pool.configure(run.config);
  const signal = options.signal;
  // The signal the driver passes on is the caller's own: hand the pool the AbortSignal itself.
  const evaluator = { evaluate: (genomes: Parameters<RunEvaluator['evaluate']>[0]) => pool.evaluate(genomes, signal ? { signal } : {}) };
  await driveGenerations(run, evaluator, {
    ...(signal ? { signal } : {}),
    ...(options.untilGeneration !== undefined ? { untilGeneration: options.untilGeneration } : {}),
    now: () => performance.now(),
    onGeneration: (done, driven) => options.onGeneration?.(done.stats, driven, (done.endedAt - done.startedAt) / 1000),
  });
}
