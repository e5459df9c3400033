// Types only: erased from the page's bundle.
import type { BestSolution, ExperimentConfig, GenerationStats, RunCheckpoint } from '@crowdanim/core/sim';

/**
 * Messages between the studio page and its run worker. The run worker owns
 * the ExperimentRun (ask/tell cost tens of milliseconds per generation for
 * a population of 64, too much for the page thread) and drives the pool of
 * evaluation workers; the page only shows what it reports.
 */
export type ToRunWorker =
  /** Start the evaluation workers now, so the first generation does not wait for them to load. */
  | { type: 'warm' }
  | { type: 'start'; runId: number; config: ExperimentConfig }
  | { type: 'restore'; runId: number; checkpoint: RunCheckpoint; bestClipGenome: string | null }
  | { type: 'pause'; runId: number }
  | { type: 'resume'; runId: number }
  | { type: 'stop'; runId: number };

export type FromRunWorker =
  | { type: 'started'; runId: number; workers: number }
  | {
      type: 'generation';
      runId: number;
      stats: GenerationStats;
      best: BestSolution | null;
      /** The fitness of every candidate of the generation. */
      population: number[];
      /** Evaluations per second (pauses excluded). */
      rate: number;
    }
  /** ExperimentRun.checkpoint() as JSON text, after `generation` completed generations. */
  | { type: 'checkpoint'; runId: number; generation: number; text: string }
  | { type: 'clip'; runId: number; genome: string; clip: Uint8Array }
  | { type: 'finished'; runId: number }
  | { type: 'failed'; runId: number; message: string };

/** The page's end of the channel (a Worker, or an in-process engine in tests). */
export interface RunPort {
  post(message: ToRunWorker): void;
  terminate(): void;
}

export type ConnectRunPort = (onMessage: (message: FromRunWorker) => void) => RunPort;
