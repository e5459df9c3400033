import {
  decodeGenome,
  driveRun,
  encodeGenome,
  EpisodeRunner,
  ExperimentRun,
  parseExperimentConfig,
  PHYSICS,
  resolveExperiment,
  type ExperimentConfig,
  type Genome,
  type ScenarioResult,
} from '@crowdanim/core/sim';
import type { createBrowserPool } from '@crowdanim/worker/browser';
import type { EpisodeOutcome, FromRunWorker, ToRunWorker } from './protocol';

/** The pool type (the browser entry point exports the factory, not the class). */
export type EvaluationPool = ReturnType<typeof createBrowserPool>;
type Emit = (message: FromRunWorker, transfer?: Transferable[]) => void;

const now = () => performance.now();

/**
 * The run, inside the run worker: core's ask -> pool.evaluate -> tell loop
 * (driveRun), one generation after another, reporting each generation, the best's clip
 * (recorded by an evaluation worker) and checkpoints. Platform-free, so the
 * tests drive it in-process with a fake pool.
 */
export class RunEngine {
  private pool: EvaluationPool | undefined;
  private run: ExperimentRun | undefined;
  private runId = -1;
  private abort: AbortController | undefined;
  private loopingRun: ExperimentRun | undefined;
  private clipPending = false;
  private clipGenome: string | null = null;
  private bestEpisode: EpisodeOutcome | null = null;
  private pausedSince: number | undefined;
  private pausedTotal = 0;
  private lastCheckpointAt = -Infinity;
  private checkpointCostMs = 0;
  private warming: Promise<unknown> | undefined;
  /** The episodes of the best of a config with scenarios, run here (see bestEpisodeHere). */
  private here: { config: ExperimentConfig; runner: EpisodeRunner } | undefined;

  constructor(
    private readonly poolFactory: () => EvaluationPool,
    private readonly emit: Emit,
  ) {}

  private ensurePool(): EvaluationPool {
    this.pool ??= this.poolFactory();
    return this.pool;
  }

  handle(message: ToRunWorker): void {
    try {
      switch (message.type) {
        case 'warm':
          this.warm();
          return;
        case 'start':
          this.begin(message.runId, ExperimentRun.create(message.config), null);
          return;
        case 'restore':
          this.begin(message.runId, ExperimentRun.restore(message.checkpoint), message.bestClipGenome);
          return;
        case 'pause':
          if (message.runId !== this.runId) return;
          this.pool?.pause();
          this.pausedSince ??= now();
          return;
        case 'resume':
          if (message.runId !== this.runId) return;
          if (this.pausedSince !== undefined) this.pausedTotal += now() - this.pausedSince;
          this.pausedSince = undefined;
          this.pool?.resume();
          return;
        case 'stop':
          if (message.runId !== this.runId) return;
          this.cancel();
          return;
      }
    } catch (e) {
      this.emit({ type: 'failed', runId: 'runId' in message ? message.runId : -1, message: (e as Error).message });
    }
  }

  /**
   * Starts the evaluation workers and runs one short episode on each, so
   * that the first generation of a run finds them loaded and their code
   * compiled (the first episodes of a cold worker run several times slower).
   */
  private warm(): void {
    if (this.pool || this.warming) return;
    const pool = this.ensurePool();
    const config = parseExperimentConfig({ episodeSeconds: 1 });
    const genome = new Float32Array(resolveExperiment(config).layout.genomeLength);
    pool.configure(config);
    this.warming = pool
      .evaluate(Array.from({ length: pool.size * 2 }, () => genome))
      .catch(() => undefined)
      .finally(() => (this.warming = undefined));
  }

  private cancel(): void {
    this.abort?.abort();
    this.pool?.resume();
    this.pausedSince = undefined;
    this.run = undefined;
  }

  private begin(runId: number, run: ExperimentRun, clipGenome: string | null): void {
    this.cancel();
    this.runId = runId;
    this.run = run;
    this.clipGenome = clipGenome;
    this.bestEpisode = null;
    this.lastCheckpointAt = -Infinity;
    const pool = this.ensurePool();
    this.emit({ type: 'started', runId, workers: pool.size });
    void this.loop(runId, run);
  }

  private async loop(runId: number, run: ExperimentRun): Promise<void> {
    const abort = new AbortController();
    this.abort = abort;
    this.loopingRun = run;
    const pool = this.ensurePool();
    const current = () => !abort.signal.aborted && this.run === run;
    try {
      if (this.warming) await this.warming;
      if (!current()) return;
      pool.configure(run.config);
      if (run.generation === 0) this.checkpoint(runId, run, true);
      this.requestBestClip(runId, run, abort.signal);
      let pausedBefore = this.pausedTotal;
      await driveRun(run, { evaluate: (candidates) => pool.evaluate(candidates, { signal: abort.signal }) }, {
        signal: abort.signal,
        now,
        onGeneration: ({ stats, candidates, results, startedAt, endedAt }) => {
          // The time paused during this generation does not count in its rate.
          const stillPaused = this.pausedSince !== undefined ? now() - this.pausedSince : 0;
          const seconds = Math.max(1e-6, (endedAt - startedAt - (this.pausedTotal - pausedBefore) - stillPaused) / 1000);
          pausedBefore = this.pausedTotal;
          this.noteBestEpisode(run, candidates, results);
          const best = run.best;
          const bestEpisode = best && this.bestEpisode?.genome === best.genome ? this.bestEpisode : null;
          this.emit({ type: 'generation', runId, stats, best, bestEpisode, population: results.map((r) => r.fitness), rate: candidates.length / seconds });
          this.requestBestClip(runId, run, abort.signal);
          this.checkpoint(runId, run, run.done);
        },
      });
      if (current()) this.emit({ type: 'finished', runId });
    } catch (e) {
      if ((e as Error).name === 'AbortError' || abort.signal.aborted) return;
      this.emit({ type: 'failed', runId, message: (e as Error).message });
    } finally {
      if (this.loopingRun === run) this.loopingRun = undefined;
    }
  }

  /**
   * Keeps how the run's best episode went when the best is new. The run
   * keeps only the best's terms, so its candidate is found among this
   * generation's: the first with its fitness and genome, as the hall of fame
   * takes the first of equals. Only candidates of equal fitness are encoded.
   */
  private noteBestEpisode(run: ExperimentRun, candidates: readonly Genome[], results: readonly { fitness: number; steps: number; terminated: boolean }[]): void {
    const best = run.best;
    if (!best || this.bestEpisode?.genome === best.genome) return;
    for (let i = 0; i < results.length; i++) {
      const result = results[i]!;
      if (result.fitness === best.fitness && encodeGenome(candidates[i]!) === best.genome) {
        this.bestEpisode = { genome: best.genome, seconds: result.steps * PHYSICS.timeStep, terminated: result.terminated };
        return;
      }
    }
  }

  /**
   * Sends the checkpoint of the generation just completed. It holds the
   * whole population: when taking it costs more than a few milliseconds it
   * is sent at most every 20 times its cost, and always at the end.
   */
  private checkpoint(runId: number, run: ExperimentRun, force: boolean): void {
    const t = now();
    if (!force && this.checkpointCostMs > 5 && t - this.lastCheckpointAt < Math.max(1000, this.checkpointCostMs * 20)) return;
    const text = JSON.stringify(run.checkpoint());
    this.lastCheckpointAt = now();
    this.checkpointCostMs = this.lastCheckpointAt - t;
    this.emit({ type: 'checkpoint', runId, generation: run.generation, text });
  }

  /**
   * Asks for the best genome's clip when the best has changed (one request
   * at a time): from an evaluation worker, or, for a config with
   * scenarios, from this worker itself (bestEpisodeHere), with the best's
   * result per scenario.
   */
  private requestBestClip(runId: number, run: ExperimentRun, signal: AbortSignal): void {
    const best = run.best;
    if (!best || this.clipPending || best.genome === this.clipGenome || !this.pool) return;
    this.clipPending = true;
    const genome = best.genome;
    const episode: Promise<{ clip?: Uint8Array; scenarios?: ScenarioResult[] } | undefined> = run.config.scenarios
      ? this.bestEpisodeHere(run.config, genome, signal)
      : this.pool.evaluate([decodeGenome(genome)], { recordClip: true, signal }).then((results) => results[0]);
    episode
      .then(
        (result) => {
          const clip = result?.clip;
          if (!clip || this.run !== run) return;
          this.clipGenome = genome;
          const scenarios = result.scenarios;
          this.emit({ type: 'clip', runId, genome, clip, ...(scenarios ? { scenarios } : {}) }, [clip.buffer as ArrayBuffer]);
        },
        () => undefined,
      )
      .finally(() => {
        this.clipPending = false;
        if (this.run === run && !signal.aborted && run.best && run.best.genome !== this.clipGenome) this.requestBestClip(runId, run, signal);
      });
  }

  /**
   * The best's episodes of a config with scenarios, run in this (the run)
   * worker: the evaluation workers report a genome's combined fitness only
   * (packages/worker's protocol has no per-scenario results), and the
   * studio shows the best's fitness in each scenario. One episode per
   * scenario per new best (about 20 ms per 10 s walker episode), on a later
   * task, so the generation in flight is dispatched first; never on the
   * page's thread.
   */
  private bestEpisodeHere(config: ExperimentConfig, genome: string, signal: AbortSignal): Promise<{ clip: Uint8Array; scenarios?: ScenarioResult[] }> {
    return new Promise((resolve, reject) => {
      setTimeout(() => {
        if (signal.aborted) return reject(Object.assign(new Error('cancelled'), { name: 'AbortError' }));
        try {
          if (this.here?.config !== config) this.here = { config, runner: new EpisodeRunner(resolveExperiment(config)) };
          const result = this.here.runner.run(decodeGenome(genome), { recordClip: true });
          resolve({ clip: result.clip, ...(result.scenarios ? { scenarios: result.scenarios } : {}) });
        } catch (e) {
          reject(e as Error);
        }
      }, 0);
    });
  }
}
