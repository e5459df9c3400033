import type { Genome } from '../controller/genome.js';
import type { Evaluation, ExperimentRun, GenerationStats } from './run.js';

/** The part of an AbortSignal the driver reads (core has no DOM typings). */
export interface AbortSignalLike {
  readonly aborted: boolean;
  readonly reason?: unknown;
}

/** Evaluates a generation's candidates, e.g. on a pool of workers; rejects when the signal aborts. */
export interface GenerationEvaluator<E extends Evaluation = Evaluation> {
  evaluate(genomes: readonly Genome[], options: { signal?: AbortSignalLike }): Promise<readonly E[]>;
}

/** One generation, as the driver hands it to `onGeneration`. */
export interface GenerationDone<E extends Evaluation = Evaluation> {
  stats: GenerationStats;
  candidates: readonly Genome[];
  results: readonly E[];
  /** `now()` when the candidates went out and when their results came back. */
  startedAt: number;
  endedAt: number;
}

export interface DriveOptions<E extends Evaluation = Evaluation> {
  /** Passed to the evaluator, which rejects when it aborts (the generation under way is dropped, driveRun rejects with that error). */
  signal?: AbortSignalLike;
  /** Stop after this many completed generations (default: the config's). */
  untilGeneration?: number;
  /** The clock of startedAt/endedAt, in ms (default Date.now). */
  now?: () => number;
  /** After every generation's tell, e.g. to report it or write a checkpoint; the next generation waits for it. */
  onGeneration?: (done: GenerationDone<E>, run: ExperimentRun) => void | Promise<void>;
}

/**
 * The one ask -> evaluate -> tell loop, for every way of evaluating: the
 * batch tool's worker pools and queue, the studio's run worker, the crowd
 * loop. The evaluator must already know the run's config (a pool's
 * `configure`). The run ends exactly as core's single-thread loop
 * (continueRun), whatever evaluates it, because evaluations are
 * deterministic and taken in candidate order.
 */
export async function driveRun<E extends Evaluation>(run: ExperimentRun, evaluator: GenerationEvaluator<E>, options: DriveOptions<E> = {}): Promise<void> {
  const now = options.now ?? Date.now;
  const until = options.untilGeneration ?? Infinity;
  const signal = options.signal;
  while (!run.done && run.generation < until) {
    const candidates = run.ask();
    const startedAt = now();
    const results = await evaluator.evaluate(candidates, signal ? { signal } : {});
    const stats = run.tell(results);
    await options.onGeneration?.({ stats, candidates, results, startedAt, endedAt: now() }, run);
  }
}
