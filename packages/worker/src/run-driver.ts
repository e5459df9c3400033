import type { ExperimentRun, GenerationStats } from '@crowdanim/core/sim';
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
 * Drives a run's generations on a pool: ask -> evaluate on the workers ->
 * tell. Pause and resume are the pool's (`pool.pause()`, `pool.resume()`);
 * cancel is the signal. The run ends exactly as core's single-thread loop.
 */
export async function driveRun(run: ExperimentRun, pool: RunEvaluator, options: DriveOptions = {}): Promise<void> {
  pool.configure(run.config);
  const until = options.untilGeneration ?? Infinity;
  while (!run.done && run.generation < until) {
    const started = performance.now();
    const results = await pool.evaluate(run.ask(), { signal: options.signal });
    const stats = run.tell(results);
    await options.onGeneration?.(stats, run, (performance.now() - started) / 1000);
  }
}
