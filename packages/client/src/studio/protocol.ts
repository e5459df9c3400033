// Types only: erased from the page's bundle.
import type { BestSolution, ExperimentConfig, GenerationStats, RunCheckpoint, ScenarioResult } from '@crowdanim/core/sim';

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

/**
 * How the best's episode went, as the evaluation worker that scored it
 * reported (its steps and `terminated`, validated there): what the fitness
 * terms alone do not say.
 */
export interface EpisodeOutcome {
  /** The genome (base64) whose episode this is. */
  genome: string;
  /** Simulated seconds: fewer than the config's episodeSeconds when the episode ended early. */
  seconds: number;
  /** The pelvis dropped below the skeleton's pelvisMinHeight and the episode ended there: the character fell. */
  terminated: boolean;
}

/** The best's result in each scenario of its config (core's EpisodeResult.scenarios), for the genome `genome`. */
export interface BestScenarios {
  genome: string;
  scenarios: ScenarioResult[];
}

export type FromRunWorker =
  | { type: 'started'; runId: number; workers: number }
  | {
      type: 'generation';
      runId: number;
      stats: GenerationStats;
      best: BestSolution | null;
      /** The episode of `best`; null when the run worker did not see it (a best restored from a checkpoint). */
      bestEpisode: EpisodeOutcome | null;
      /** The fitness of every candidate of the generation. */
      population: number[];
      /** Evaluations per second (pauses excluded). */
      rate: number;
    }
  /** ExperimentRun.checkpoint() as JSON text, after `generation` completed generations. */
  | { type: 'checkpoint'; runId: number; generation: number; text: string }
  /** The best's clip (of its first scenario); with scenarios, its result in each, in config order. */
  | { type: 'clip'; runId: number; genome: string; clip: Uint8Array; scenarios?: ScenarioResult[] }
  | { type: 'finished'; runId: number }
  | { type: 'failed'; runId: number; message: string };

/** The page's end of the channel (a Worker, or an in-process engine in tests). */
export interface RunPort {
  post(message: ToRunWorker): void;
  terminate(): void;
}

export type ConnectRunPort = (onMessage: (message: FromRunWorker) => void) => RunPort;
