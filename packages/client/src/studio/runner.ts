// Types only from core/sim: the page thread never loads the simulation.
import type { BestSolution, ExperimentConfig, GenerationStats, RunCheckpoint } from '@crowdanim/core/sim';
import { base64ToBytes, bytesToBase64, FITNESS_TERM_IDS, type FitnessTermId } from '@crowdanim/core/schema';
import { defaultBrowserWorkers } from '@crowdanim/worker/browser';
import { z } from 'zod';
import { readJson, removeKey, STORAGE_KEYS, writeText } from '../storage';
import type { BestScenarios, ConnectRunPort, EpisodeOutcome, FromRunWorker, RunPort } from './protocol';

export type RunStatus = 'idle' | 'running' | 'paused' | 'stopped' | 'finished' | 'failed';

/** What the studio shows of the run; a new object after every change. */
export interface RunSnapshot {
  status: RunStatus;
  /** Completed generations. */
  generation: number;
  generations: number;
  history: readonly GenerationStats[];
  /** Evaluations per second, per generation (pauses excluded). */
  rates: readonly number[];
  /** The fitness of every candidate of the last generation. */
  population: readonly number[];
  best: BestSolution | null;
  /** How the best's episode went (its length, whether it fell); null when not known (bestEpisodeFacts then infers it from the terms). */
  bestEpisode: EpisodeOutcome | null;
  /** The best's clip (recorded by an evaluation worker), and which genome it shows. */
  bestClip: Uint8Array | null;
  bestClipGenome: string | null;
  /** With scenarios: a best's result in each (the best whose clip is shown); check its genome against `best`. */
  bestScenarios: BestScenarios | null;
  /** The run's own configuration (the form may have changed since). */
  config: ExperimentConfig | null;
  parentId: number | null;
  /** Evaluation workers (one per core the browser reports, minus one). */
  workers: number;
  error: string | null;
  /** Can Resume continue the run? False for a run kept without its optimiser state. */
  resumable: boolean;
  /** The run worker is working on this run (false for a run restored from storage until Resume). */
  live: boolean;
  note: string | null;
}

/** The local storage record of the last run (crowdanim.studio.run). */
export interface StoredRun {
  version: 1;
  /** ExperimentRun.checkpoint() of a completed generation; null when it did not fit in storage. */
  checkpoint: RunCheckpoint | null;
  /** Without a checkpoint: enough to show and publish the run. */
  summary?: { config: ExperimentConfig; generation: number; history: GenerationStats[]; best: BestSolution | null };
  ui: {
    status: RunStatus;
    rates: number[];
    population: number[];
    bestClip: string | null;
    bestClipGenome: string | null;
    /** Absent in records written before it was kept. */
    bestEpisode?: EpisodeOutcome | null;
    /** Absent in records written before scenarios. */
    bestScenarios?: BestScenarios | null;
    parentId: number | null;
    savedAt: string;
  };
}

/**
 * Checkpoints longer than this (JSON characters) are not written to local
 * storage: writing one costs the page thread about 20 ms per million
 * characters, and browsers allow about five million per origin. Such runs
 * keep their history and best (not resumable after a reload).
 */
export const MAX_STORED_CHECKPOINT_CHARS = 3_000_000;

/**
 * The best's episode outcome comes from the run worker and from local
 * storage (which may hold a record of another version): checked before it
 * is believed. A bad one is dropped; the studio then infers the outcome from
 * the best's fitness terms.
 */
const episodeOutcomeSchema = z.object({ genome: z.string(), seconds: z.number().nonnegative(), terminated: z.boolean() });

/** The outcome if it is a valid one of the genome `genome`, else null. */
export function episodeOutcomeOf(value: unknown, genome: string | undefined): EpisodeOutcome | null {
  const parsed = episodeOutcomeSchema.safeParse(value);
  return parsed.success && parsed.data.genome === genome ? parsed.data : null;
}

/**
 * The best's per-scenario results come from the run worker and from local
 * storage: checked the same way (a bad one is dropped, and the studio shows
 * no per-scenario line until the next clip).
 */
const bestScenariosSchema = z.object({
  genome: z.string(),
  scenarios: z
    .array(
      z.object({
        fitness: z.number(),
        terms: z.partialRecord(z.enum(FITNESS_TERM_IDS as [FitnessTermId, ...FitnessTermId[]]), z.number()),
        steps: z.int().nonnegative(),
        terminated: z.boolean(),
      }),
    )
    .min(1)
    .max(8),
});

/** The per-scenario results if they are valid (and, given `genome`, that genome's), else null. */
export function bestScenariosOf(value: unknown, genome?: string): BestScenarios | null {
  const parsed = bestScenariosSchema.safeParse(value);
  return parsed.success && (genome === undefined || parsed.data.genome === genome) ? (parsed.data as BestScenarios) : null;
}

const EMPTY: RunSnapshot = {
  status: 'idle',
  generation: 0,
  generations: 0,
  history: [],
  rates: [],
  population: [],
  best: null,
  bestEpisode: null,
  bestClip: null,
  bestClipGenome: null,
  bestScenarios: null,
  config: null,
  parentId: null,
  workers: 0,
  error: null,
  resumable: false,
  live: false,
  note: null,
};

/** The run worker as a module worker (Vite bundles it, with the evaluation workers it starts). */
export const connectRunWorker: ConnectRunPort = (onMessage) => {
  const worker = new Worker(new URL('./run-worker.ts', import.meta.url), { type: 'module' });
  worker.addEventListener('message', (event: MessageEvent<FromRunWorker>) => onMessage(event.data));
  worker.addEventListener('error', (event: ErrorEvent) => {
    event.preventDefault();
    onMessage({ type: 'failed', runId: -1, message: `the run worker failed: ${event.message || 'it could not load'}` });
  });
  return { post: (message) => worker.postMessage(message), terminate: () => worker.terminate() };
};

/**
 * The page's side of a run: commands to the run worker, its reports turned
 * into snapshots for React (useSyncExternalStore), and the last checkpoint
 * kept in local storage so a reload can resume. The page thread does no
 * optimiser work and no simulation.
 */
export class StudioRunner {
  private snapshot: RunSnapshot;
  private readonly listeners = new Set<() => void>();
  private port: RunPort | undefined;
  private runId = 0;
  /** The last checkpoint's JSON text (what storage holds), and the parsed one of a restored run. */
  private checkpointText: string | null = null;
  private restoredCheckpoint: RunCheckpoint | null = null;
  private storeCostMs = 0;
  private lastStoreAt = -Infinity;
  private storePending = false;

  constructor(private readonly connect: ConnectRunPort = connectRunWorker) {
    this.snapshot = { ...EMPTY, workers: defaultBrowserWorkers() };
  }

  subscribe = (listener: () => void): (() => void) => {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  };

  getSnapshot = (): RunSnapshot => this.snapshot;

  private update(patch: Partial<RunSnapshot>): void {
    this.snapshot = { ...this.snapshot, ...patch };
    for (const listener of this.listeners) listener();
  }

  private ensurePort(): RunPort {
    this.port ??= this.connect((message) => this.receive(message));
    return this.port;
  }

  /** Loads the run worker and its evaluation workers ahead of the first Start. */
  warm(): void {
    if (!this.port) this.ensurePort().post({ type: 'warm' });
  }

  /** Starts a new run of `config` (already validated); replaces a run restored from storage. */
  start(config: ExperimentConfig, options: { parentId?: number | null; note?: string | null } = {}): void {
    if (this.snapshot.live && (this.snapshot.status === 'running' || this.snapshot.status === 'paused')) {
      throw new Error('a run is in progress: stop it first');
    }
    const runId = ++this.runId;
    this.checkpointText = null;
    this.restoredCheckpoint = null;
    this.update({
      ...EMPTY,
      status: 'running',
      generations: config.generations,
      config,
      parentId: options.parentId ?? null,
      workers: this.snapshot.workers || defaultBrowserWorkers(),
      resumable: true,
      live: true,
      note: options.note ?? null,
    });
    this.ensurePort().post({ type: 'start', runId, config });
  }

  pause(): void {
    if (this.snapshot.status !== 'running') return;
    this.port?.post({ type: 'pause', runId: this.runId });
    this.update({ status: 'paused' });
    this.store(true);
  }

  resume(): void {
    const s = this.snapshot;
    if (s.status !== 'paused' || !s.resumable) return;
    if (!s.live) {
      // A run restored from storage: the run worker picks it up from its checkpoint.
      const checkpoint = this.restoredCheckpoint ?? (this.checkpointText ? (JSON.parse(this.checkpointText) as RunCheckpoint) : null);
      if (!checkpoint) return;
      const runId = ++this.runId;
      this.update({ status: 'running', live: true, note: null, error: null });
      this.ensurePort().post({ type: 'restore', runId, checkpoint, bestClipGenome: s.bestClipGenome });
      return;
    }
    this.port?.post({ type: 'resume', runId: this.runId });
    this.update({ status: 'running' });
    this.store(true);
  }

  stop(): void {
    const s = this.snapshot;
    if (s.status !== 'running' && s.status !== 'paused') return;
    this.port?.post({ type: 'stop', runId: this.runId });
    this.runId++; // Reports still in flight for the stopped run are ignored.
    this.update({ status: 'stopped', resumable: false, live: false });
    this.store(true);
  }

  private receive(message: FromRunWorker): void {
    if (message.type === 'failed' && message.runId === -1) {
      this.update({ status: 'failed', live: false, resumable: false, error: message.message });
      this.port = undefined;
      return;
    }
    if (message.runId !== this.runId) return;
    const s = this.snapshot;
    switch (message.type) {
      case 'started':
        this.update({ workers: message.workers });
        return;
      case 'generation':
        this.update({
          generation: message.stats.generation + 1,
          history: [...s.history, message.stats],
          rates: [...s.rates, message.rate],
          population: message.population,
          best: message.best,
          // The run worker reports an outcome only for a best it evaluated; a restored best keeps the stored one.
          bestEpisode: episodeOutcomeOf(message.bestEpisode, message.best?.genome) ?? episodeOutcomeOf(s.bestEpisode, message.best?.genome),
        });
        return;
      case 'checkpoint':
        this.checkpointText = message.text;
        this.restoredCheckpoint = null;
        this.store(message.generation >= s.generations);
        return;
      case 'clip':
        this.update({
          bestClip: message.clip,
          bestClipGenome: message.genome,
          bestScenarios: message.scenarios ? bestScenariosOf({ genome: message.genome, scenarios: message.scenarios }) : null,
        });
        this.store();
        return;
      case 'finished':
        this.update({ status: 'finished', live: false, resumable: false });
        this.store(true);
        return;
      case 'failed':
        this.update({ status: 'failed', live: false, resumable: false, error: message.message });
        this.store(true);
        return;
    }
  }

  /** Shows the run kept in local storage; one that was going on comes back paused, so Resume continues it. */
  restore(): void {
    const stored = readJson<StoredRun>(STORAGE_KEYS.studioRun);
    if (!stored || stored.version !== 1 || !stored.ui) return;
    try {
      const ui = stored.ui;
      const clip = ui.bestClip ? base64ToBytes(ui.bestClip) : null;
      const going = ui.status === 'running' || ui.status === 'paused';
      const common = {
        ...EMPTY,
        population: ui.population ?? [],
        bestClip: clip,
        bestClipGenome: ui.bestClipGenome ?? null,
        bestScenarios: ui.bestClipGenome ? bestScenariosOf(ui.bestScenarios, ui.bestClipGenome) : null,
        parentId: ui.parentId ?? null,
        workers: defaultBrowserWorkers(),
      };
      if (stored.checkpoint) {
        const cp = stored.checkpoint;
        const config = cp.config;
        const done = cp.generation >= config.generations;
        const status: RunStatus = done ? 'finished' : going ? 'paused' : ui.status;
        this.restoredCheckpoint = cp;
        this.update({
          ...common,
          status,
          generation: cp.generation,
          generations: config.generations,
          history: cp.history,
          rates: (ui.rates ?? []).slice(0, cp.generation),
          best: cp.hallOfFame[0] ?? null,
          bestEpisode: episodeOutcomeOf(ui.bestEpisode, cp.hallOfFame[0]?.genome),
          config,
          resumable: status === 'paused',
          note: status === 'paused' ? 'Restored from this browser: press Resume to continue the run.' : null,
        });
      } else if (stored.summary) {
        const sm = stored.summary;
        this.update({
          ...common,
          status: ui.status === 'finished' ? 'finished' : 'stopped',
          generation: sm.generation,
          generations: sm.config.generations,
          history: sm.history,
          rates: ui.rates ?? [],
          best: sm.best,
          bestEpisode: episodeOutcomeOf(ui.bestEpisode, sm.best?.genome),
          config: sm.config,
          note: 'This run was too large to keep whole in this browser: its history and best are shown; it cannot be resumed.',
        });
      }
    } catch (e) {
      removeKey(STORAGE_KEYS.studioRun);
      this.update({ ...EMPTY, workers: defaultBrowserWorkers(), note: `The saved run could not be restored (${(e as Error).message}).` });
    }
  }

  /**
   * Writes the run to local storage. Writing a large checkpoint costs the
   * page thread a few milliseconds per megabyte, so unless forced (pause,
   * stop, the end) it is written at most every 25 times that cost.
   */
  private store(force = false): void {
    const t = performance.now();
    if (!force && this.storeCostMs > 4 && t - this.lastStoreAt < Math.max(1000, this.storeCostMs * 25)) {
      this.storePending = true;
      return;
    }
    this.storePending = false;
    this.writeStored();
    this.lastStoreAt = performance.now();
    this.storeCostMs = this.lastStoreAt - t;
  }

  private uiText(): string {
    const s = this.snapshot;
    return JSON.stringify({
      status: s.status,
      rates: [...s.rates],
      population: [...s.population],
      bestClip: s.bestClip ? bytesToBase64(s.bestClip) : null,
      bestClipGenome: s.bestClipGenome,
      bestEpisode: s.bestEpisode,
      bestScenarios: s.bestScenarios,
      parentId: s.parentId,
      savedAt: new Date().toISOString(),
    } satisfies StoredRun['ui']);
  }

  private writeStored(): void {
    const s = this.snapshot;
    if (s.status === 'idle' || !s.config) return;
    if (this.checkpointText === null && this.restoredCheckpoint) this.checkpointText = JSON.stringify(this.restoredCheckpoint);
    const ui = this.uiText();
    if (this.checkpointText && this.checkpointText.length <= MAX_STORED_CHECKPOINT_CHARS && writeText(STORAGE_KEYS.studioRun, `{"version":1,"checkpoint":${this.checkpointText},"ui":${ui}}`)) return;
    // Too large for this browser's storage: keep what shows and publishes the run.
    const summary = JSON.stringify({ config: { ...s.config, initialPopulation: [] }, generation: s.generation, history: s.history, best: s.best });
    writeText(STORAGE_KEYS.studioRun, `{"version":1,"checkpoint":null,"summary":${summary},"ui":${ui}}`);
  }

  /** Writes the latest state now (when the page is hidden or closed). */
  flush(): void {
    if (this.storePending || this.snapshot.status !== 'idle') this.writeStored();
    this.storePending = false;
  }

  dispose(): void {
    this.port?.terminate();
    this.port = undefined;
  }
}
