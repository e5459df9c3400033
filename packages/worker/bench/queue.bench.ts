/**
 * Evaluation through the BullMQ queue against local threads (issue 20).
 *
 * The pool benchmark's workload (one walker generation, P = 64, 600 steps,
 * no early termination, the paper's 21:30:30:30:4 network), median of 3:
 * on 2 local worker threads, and through a real Redis (started here on a
 * temporary port) served by two `worker:serve` processes of one thread
 * each, the two measured alternately so both see the same machine load. Then the shard round trip's overhead: one-genome shards sent one at
 * a time, the time from adding the job to reading its result minus the
 * worker's own evaluation time, median of 20.
 *
 * `pnpm --filter @crowdanim/worker bench:queue` prints these alone;
 * bench/pool.bench.ts prints queue_eval_per_s_2_workers beside
 * eval_per_s_2_workers.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { createRng, parseExperimentConfig, randomGenome, resolveExperiment, type ExperimentConfig, type Genome } from '@crowdanim/core/sim';
import { createNodePool } from '../src/node/node-pool.js';
import { QueuePool } from '../src/queue/queue-pool.js';
import { startRedis } from '../src/queue/redis-server.js';

const POPULATION = 64;
const REPEATS = 3;
const ROUND_TRIPS = 20;
const SERVE = new URL('../src/cli/worker-serve.ts', import.meta.url).pathname;
const PACKAGE_DIR = new URL('..', import.meta.url).pathname;

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;

export function workload(): { config: ExperimentConfig; genomes: Genome[] } {
  const config = parseExperimentConfig({ version: 1, population: POPULATION, episodeSeconds: 10, fitness: { terminate: false } });
  const experiment = resolveExperiment(config);
  const rng = createRng('seeded', 77);
  return { config, genomes: Array.from({ length: POPULATION }, () => randomGenome(experiment.layout, rng)) };
}

function startServe(url: string): { child: ChildProcess; ready: Promise<void> } {
  const child = spawn(process.execPath, ['--import', 'tsx', SERVE, '--queue', url, '--concurrency', '1'], { cwd: PACKAGE_DIR, stdio: ['ignore', 'ignore', 'pipe'] });
  let output = '';
  const ready = new Promise<void>((resolve, reject) => {
    child.stderr!.on('data', (chunk: Buffer) => {
      output += chunk.toString();
      if (/serving queue/.test(output)) resolve();
    });
    child.on('exit', (code) => reject(new Error(`worker:serve exited with ${code}: ${output}`)));
  });
  return { child, ready };
}

export interface QueueFigures {
  evaluationsPerSecond: number;
  /** 2 local threads, measured alternately with the queue so both see the same machine load. */
  localEvaluationsPerSecond: number;
  /** Median of (round trip − the worker's evaluation time) for one-genome shards, ms. */
  roundTripOverheadMs: number;
}

/** Two worker:serve processes of one thread each on a Redis of its own. */
export async function queueFigures(): Promise<QueueFigures> {
  const { config, genomes } = workload();
  const redis = await startRedis();
  const serves = [startServe(redis.url), startServe(redis.url)];
  let pool: QueuePool | undefined;
  const local = createNodePool({ workers: 2 });
  try {
    await Promise.all(serves.map((s) => s.ready));
    pool = await QueuePool.connect({ url: redis.url });
    pool.configure(config);
    local.configure(config);
    // Load and warm every worker.
    await pool.evaluate(genomes.slice(0, 16));
    await local.evaluate(genomes.slice(0, 2));
    const rates: number[] = [];
    const localRates: number[] = [];
    const rate = async (evaluator: QueuePool | typeof local, into: number[]) => {
      const start = performance.now();
      await evaluator.evaluate(genomes);
      into.push(POPULATION / ((performance.now() - start) / 1000));
    };
    for (let r = 0; r < REPEATS; r++) {
      await rate(local, localRates);
      await rate(pool, rates);
    }
    const overheads: number[] = [];
    for (let i = 0; i < ROUND_TRIPS; i++) {
      await pool.evaluate([genomes[i]!]);
      const [timing] = pool.lastTimings;
      overheads.push(timing!.roundTripMs - timing!.evaluationMs);
    }
    return { evaluationsPerSecond: median(rates), localEvaluationsPerSecond: median(localRates), roundTripOverheadMs: median(overheads) };
  } finally {
    await pool?.close();
    await local.close();
    await Promise.all(
      serves.map(
        (s) =>
          new Promise<void>((resolve) => {
            if (s.child.exitCode !== null) return resolve();
            s.child.once('exit', () => resolve());
            s.child.kill('SIGTERM');
          }),
      ),
    );
    await redis.stop();
  }
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const queue = await queueFigures();
  const local = queue.localEvaluationsPerSecond;
  console.log(`walker generation: P = ${POPULATION}, 600 steps, median of ${REPEATS}, local and queue alternately; queue: 2 worker:serve processes of 1 thread, 8 genomes a job`);
  console.log('| evaluation | evaluations/s |');
  console.log('| --- | ---: |');
  console.log(`| 2 local threads | ${local.toFixed(1)} |`);
  console.log(`| queue, 2 workers | ${queue.evaluationsPerSecond.toFixed(1)} |`);
  console.log(`eval_per_s_2_workers: ${local.toFixed(2)}`);
  console.log(`queue_eval_per_s_2_workers: ${queue.evaluationsPerSecond.toFixed(2)}`);
  console.log(`queue_ratio_2_workers: ${(queue.evaluationsPerSecond / local).toFixed(3)}`);
  console.log(`queue_shard_round_trip_overhead_ms: ${queue.roundTripOverheadMs.toFixed(2)}`);
}
