import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ExperimentRun, runExperiment } from '@crowdanim/core';
import { afterEach, describe, expect, it } from 'vitest';
import { createNodePool } from './node/node-pool.js';
import { EvaluationPool, PoolFailure } from './pool.js';
import { driveRun } from './run-driver.js';

const config = { population: 12, generations: 3, episodeSeconds: 1.5, seed: 9 };
const faulty = new URL('../test/faulty-thread.ts', import.meta.url).href;
const pools: EvaluationPool[] = [];
const track = (pool: EvaluationPool) => (pools.push(pool), pool);

afterEach(async () => {
  await Promise.all(pools.splice(0).map((p) => p.close()));
  delete process.env.CROWDANIM_FAULT;
});

function withFault(fault: string): void {
  const dir = mkdtempSync(join(tmpdir(), 'crowdanim-fault-'));
  process.env.CROWDANIM_FAULT = fault;
  process.env.CROWDANIM_FAULT_MARKER = join(dir, 'marker');
  afterEach(() => rmSync(dir, { recursive: true, force: true }));
}

async function runOnPool(pool: EvaluationPool, input: object = config) {
  const run = ExperimentRun.create(input);
  await driveRun(run, pool);
  return run;
}

describe('evaluation pool (worker_threads)', () => {
  it.each(['sep-cma-es', 'openai-es', 'de'])('%s: the same run, bit for bit, with 1, 2 and 3 workers as core\'s single thread', async (id) => {
    const input = { ...config, optimizer: { id } };
    const reference = runExperiment(input);
    for (const workers of [1, 2, 3]) {
      const run = await runOnPool(track(createNodePool({ workers })), input);
      expect(run.history).toEqual(reference.history);
      expect(run.hallOfFame).toEqual(reference.hallOfFame);
    }
  });

  it('carries each scenario\'s result into the hall of fame, as core\'s single thread does', async () => {
    const input = { ...config, generations: 2, scenarios: [{ terrain: { kind: 'stairs', start: 0.6 } }, { pushes: [{ time: 0.5, body: 'torso', impulse: { x: 20 } }] }] };
    const reference = runExperiment(input);
    const run = await runOnPool(track(createNodePool({ workers: 2 })), input);
    expect(run.hallOfFame).toEqual(reference.hallOfFame);
    expect(run.best!.scenarios).toHaveLength(2);
    expect(run.best!.fitness).toBeCloseTo((run.best!.scenarios![0]!.fitness + run.best!.scenarios![1]!.fitness) / 2, 12);
  });

  it('replaces a worker that crashes mid-generation and ends as an undisturbed run', async () => {
    withFault('crash-once');
    const pool = track(createNodePool({ workers: 2, entry: faulty }));
    const run = await runOnPool(pool);
    expect(pool.restarts).toBe(1);
    expect(run.history).toEqual(runExperiment(config).history);
  });

  it('replaces a worker that hangs and re-runs its shard', async () => {
    withFault('hang-once');
    const pool = track(createNodePool({ workers: 2, entry: faulty, shardTimeoutMs: 3000 }));
    const run = await runOnPool(pool);
    expect(pool.restarts).toBe(1);
    expect(run.hallOfFame).toEqual(runExperiment(config).hallOfFame);
  });

  it('stops with a clear error after repeated failures', async () => {
    withFault('crash-always');
    const pool = track(createNodePool({ workers: 2, entry: faulty, maxAttempts: 3 }));
    await expect(runOnPool(pool)).rejects.toThrow(PoolFailure);
    await expect(runOnPool(pool)).rejects.toThrow(/failed 3 times \(last: worker exited with code 3\); stopping/);
  });

  it('evaluates a queued generation with its own config even after configure() moved on', async () => {
    const pool = track(createNodePool({ workers: 1 }));
    const walker = ExperimentRun.create(config);
    const genomes = walker.ask().slice(0, 2);
    pool.configure(walker.config);
    pool.pause();
    const queued = pool.evaluate(genomes);
    pool.configure(ExperimentRun.create({ ...config, episodeSeconds: 3 }).config);
    pool.resume();
    const reference = track(createNodePool({ workers: 1 }));
    reference.configure(walker.config);
    expect((await queued).map((r) => r.fitness)).toEqual((await reference.evaluate(genomes)).map((r) => r.fitness));
  });

  it('pauses (no shard is handed out), resumes, and cancels', async () => {
    const pool = track(createNodePool({ workers: 2 }));
    const run = ExperimentRun.create(config);
    pool.configure(run.config);
    pool.pause();
    let settled = false;
    const pending = pool.evaluate(run.ask()).then((r) => ((settled = true), r));
    // With the pool paused the evaluation cannot finish; a second, unpaused pool proves the work itself is quick.
    const other = track(createNodePool({ workers: 1 }));
    other.configure(run.config);
    await other.evaluate(run.ask().slice(0, 2));
    expect(settled).toBe(false);
    pool.resume();
    expect((await pending).length).toBe(12);

    const controller = new AbortController();
    const cancelled = driveRun(ExperimentRun.create({ ...config, generations: 50 }), pool, {
      signal: controller.signal,
      onGeneration: (stats) => {
        if (stats.generation === 1) controller.abort();
      },
    });
    await expect(cancelled).rejects.toThrow(/cancelled/);
  });
});
