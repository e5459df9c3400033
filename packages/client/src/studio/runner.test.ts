import { decodeClip, decodeGenome, ExperimentRun, FITNESS_TERM_IDS, parseExperimentConfig, PHYSICS, runEpisode, type ExperimentConfig, type Genome } from '@crowdanim/core/sim';
import { describe, expect, it } from 'vitest';
import { walkerClip } from '../../test/fixtures';
import { RunEngine, type EvaluationPool } from './engine';
import type { ConnectRunPort } from './protocol';
import { StudioRunner, type RunSnapshot } from './runner';

/**
 * A stand-in for the Web Worker pool: fitness = -|genome - 0.05|², answered asynchronously; pause holds answers.
 * A genome whose first weight is negative "falls" after half a second.
 */
class FakePool {
  size = 2;
  paused = false;
  configured: ExperimentConfig | undefined;
  evaluations = 0;
  private waiting: (() => void)[] = [];

  configure(config: ExperimentConfig) {
    this.configured = config;
  }
  pause() {
    this.paused = true;
  }
  resume() {
    this.paused = false;
    for (const go of this.waiting.splice(0)) go();
  }
  async evaluate(genomes: readonly Genome[], options: { recordClip?: boolean; signal?: AbortSignal } = {}) {
    await new Promise((r) => setTimeout(r, 1));
    while (this.paused) await new Promise<void>((r) => this.waiting.push(r));
    if (options.signal?.aborted) throw Object.assign(new Error('cancelled'), { name: 'AbortError' });
    this.evaluations += genomes.length;
    const terms = Object.fromEntries(FITNESS_TERM_IDS.map((t) => [t, 0])) as Record<(typeof FITNESS_TERM_IDS)[number], number>;
    return genomes.map((g) => {
      let f = 0;
      for (const v of g) f -= (v - 0.05) * (v - 0.05);
      const terminated = g[0]! < 0;
      return { fitness: f, terms, steps: terminated ? 30 : 60, terminated, ...(options.recordClip ? { clip: walkerClip(6) } : {}) };
    });
  }
  async close() {}
}

/** The run worker, in-process: messages cross asynchronously, as with postMessage. */
function inProcess(pool: FakePool): ConnectRunPort {
  return (onMessage) => {
    const engine = new RunEngine(
      () => pool as unknown as EvaluationPool,
      (message) => setTimeout(() => onMessage(message), 0),
    );
    return { post: (message) => setTimeout(() => engine.handle(message), 0), terminate: () => undefined };
  };
}

const config = parseExperimentConfig({ population: 6, generations: 3, network: { hidden: [4] }, episodeSeconds: 1 });

function until(runner: StudioRunner, test: (s: RunSnapshot) => boolean): Promise<RunSnapshot> {
  return new Promise((resolve) => {
    if (test(runner.getSnapshot())) return resolve(runner.getSnapshot());
    const off = runner.subscribe(() => {
      if (test(runner.getSnapshot())) {
        off();
        resolve(runner.getSnapshot());
      }
    });
  });
}

async function reference(c: ExperimentConfig, pool: FakePool) {
  const run = ExperimentRun.create(c);
  while (!run.done) run.tell(await pool.evaluate(run.ask()));
  return run;
}

const stored = () => JSON.parse(localStorage.getItem('crowdanim.studio.run')!);

describe('StudioRunner with its run engine', () => {
  it("runs every generation on the pool like core's own loop and stores the checkpoint", async () => {
    const pool = new FakePool();
    const runner = new StudioRunner(inProcess(pool));
    runner.start(config);
    expect(runner.getSnapshot().status).toBe('running');
    const done = await until(runner, (s) => s.status === 'finished');
    expect(done.generation).toBe(3);
    expect(done.rates).toHaveLength(3);
    expect(done.population).toHaveLength(6);
    expect(done.workers).toBe(2);
    expect(pool.configured?.population).toBe(6);

    const ref = await reference(config, pool);
    expect(done.history).toEqual(ref.history);
    expect(done.best?.genome).toBe(ref.best?.genome);
    expect(stored().checkpoint.generation).toBe(3);
    expect(stored().checkpoint.history).toEqual(ref.history);
    expect(stored().ui.status).toBe('finished');
    await until(runner, (s) => s.bestClip !== null && s.bestClipGenome === s.best?.genome);
  });

  it("reports how the best's episode went (its length, whether it fell) and keeps it across a reload", async () => {
    const pool = new FakePool();
    const runner = new StudioRunner(inProcess(pool));
    runner.start({ ...config, generations: 4 });
    const done = await until(runner, (s) => s.status === 'finished');
    const [episode] = await pool.evaluate([decodeGenome(done.best!.genome)]);
    expect(done.bestEpisode).toEqual({ genome: done.best!.genome, seconds: episode!.steps * PHYSICS.timeStep, terminated: episode!.terminated });
    expect(stored().ui.bestEpisode).toEqual(done.bestEpisode);
    runner.dispose();

    const reloaded = new StudioRunner(inProcess(new FakePool()));
    reloaded.restore();
    expect(reloaded.getSnapshot().bestEpisode).toEqual(done.bestEpisode);
    // One that does not belong to the stored best, or is malformed, is not believed.
    localStorage.setItem('crowdanim.studio.run', JSON.stringify({ ...stored(), ui: { ...stored().ui, bestEpisode: { ...done.bestEpisode, genome: 'other' } } }));
    reloaded.restore();
    expect(reloaded.getSnapshot().bestEpisode).toBeNull();
    localStorage.setItem('crowdanim.studio.run', JSON.stringify({ ...stored(), ui: { ...stored().ui, bestEpisode: { ...done.bestEpisode, seconds: 'ten' } } }));
    reloaded.restore();
    expect(reloaded.getSnapshot().bestEpisode).toBeNull();
  });

  it('pauses, resumes and stops', async () => {
    const pool = new FakePool();
    const runner = new StudioRunner(inProcess(pool));
    runner.start({ ...config, generations: 50 });
    await until(runner, (s) => s.generation >= 1);
    runner.pause();
    expect(runner.getSnapshot().status).toBe('paused');
    expect(stored().ui.status).toBe('paused');
    await new Promise((r) => setTimeout(r, 20));
    const held = runner.getSnapshot().generation;
    await new Promise((r) => setTimeout(r, 40));
    expect(runner.getSnapshot().generation).toBe(held);
    runner.resume();
    await until(runner, (s) => s.generation >= held + 2);
    runner.stop();
    expect(runner.getSnapshot().status).toBe('stopped');
    const stopped = runner.getSnapshot().generation;
    await new Promise((r) => setTimeout(r, 40));
    expect(runner.getSnapshot().generation).toBe(stopped);
    // A new run can start after a stop.
    runner.start(config);
    const done = await until(runner, (s) => s.status === 'finished');
    expect(done.history).toHaveLength(3);
  });

  it('restores a run from local storage as paused, and Resume takes it to the same end', async () => {
    const pool = new FakePool();
    const first = new StudioRunner(inProcess(pool));
    const long = { ...config, generations: 5 };
    first.start(long);
    await until(first, (s) => s.generation >= 2);
    first.pause();
    // The checkpoint of the last generation follows its report.
    await new Promise((r) => setTimeout(r, 20));
    expect(stored().checkpoint.generation).toBe(first.getSnapshot().generation);
    first.dispose();
    // A reload: a new runner reads the stored checkpoint.
    const second = new StudioRunner(inProcess(new FakePool()));
    second.restore();
    const restored = second.getSnapshot();
    expect(restored.status).toBe('paused');
    expect(restored.live).toBe(false);
    expect(restored.resumable).toBe(true);
    expect(restored.generation).toBeGreaterThanOrEqual(2);
    expect(restored.history).toHaveLength(restored.generation);
    expect(restored.bestEpisode).toEqual(first.getSnapshot().bestEpisode);
    expect(restored.bestEpisode?.genome).toBe(restored.best?.genome);
    second.resume();
    const done = await until(second, (s) => s.status === 'finished' || s.status === 'failed');
    expect(done.error).toBeNull();
    expect(done.history).toEqual((await reference(long, new FakePool())).history);
  });

  it("with scenarios, replays the best in each scenario (in the run worker) and reports and keeps its result per scenario", async () => {
    const pool = new FakePool();
    const runner = new StudioRunner(inProcess(pool));
    const withScenarios = parseExperimentConfig({
      ...config,
      scenarios: [{ terrain: { kind: 'stairs' } }, { terrain: { kind: 'flat' }, pushes: [{ time: 0.5, body: 'torso', impulse: { x: 20 } }] }],
    });
    runner.start(withScenarios);
    const done = await until(runner, (s) => s.status === 'finished' && s.bestScenarios?.genome === s.best?.genome);
    const genome = done.best!.genome;
    // Exactly what core's episode (as the server re-simulates) makes of the best, scenario by scenario.
    const episode = runEpisode(withScenarios, decodeGenome(genome));
    expect(done.bestScenarios).toEqual({ genome, scenarios: JSON.parse(JSON.stringify(episode.scenarios)) });
    expect(done.bestClipGenome).toBe(genome);
    // The clip is the first scenario's, with its world.
    const clip = decodeClip(done.bestClip!);
    expect(clip.version).toBe(2);
    expect(clip.world?.terrain).toBe('stairs');
    expect(done.bestClip).toEqual(episode.clip);

    expect(stored().ui.bestScenarios).toEqual(done.bestScenarios);
    runner.dispose();
    const reloaded = new StudioRunner(inProcess(new FakePool()));
    reloaded.restore();
    expect(reloaded.getSnapshot().bestScenarios).toEqual(done.bestScenarios);
    // Results of another genome than the stored clip's, or malformed ones, are not believed.
    localStorage.setItem('crowdanim.studio.run', JSON.stringify({ ...stored(), ui: { ...stored().ui, bestScenarios: { ...done.bestScenarios, genome: 'other' } } }));
    reloaded.restore();
    expect(reloaded.getSnapshot().bestScenarios).toBeNull();
    localStorage.setItem('crowdanim.studio.run', JSON.stringify({ ...stored(), ui: { ...stored().ui, bestScenarios: { genome, scenarios: [{ fitness: 'high' }] } } }));
    reloaded.restore();
    expect(reloaded.getSnapshot().bestScenarios).toBeNull();
  });

  it('without scenarios, the best clip still comes from the pool and carries no per-scenario results', async () => {
    const pool = new FakePool();
    const runner = new StudioRunner(inProcess(pool));
    runner.start(config);
    const done = await until(runner, (s) => s.status === 'finished' && s.bestClipGenome === s.best?.genome);
    expect(done.bestScenarios).toBeNull();
    expect(decodeClip(done.bestClip!).world).toBeUndefined();
  });
});
