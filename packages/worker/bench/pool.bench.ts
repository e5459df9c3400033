/**
 * Worker-pool speed and time-to-walk.
 *
 * 1. Evaluations per second of one walker generation (P = 64, 600 steps,
 *    no early termination) on 1 and on 2 worker threads, median of 3.
 * 2. Wall time until the walker first reaches 10 m in a 10 s episode in
 *    which the pelvis never dropped below its termination threshold, on 2
 *    workers, for 5 seeds, each capped at 180 s (a capped seed counts as
 *    180 s). Settings: bench/walker-10m.config.json.
 *
 * Prints tables, then the DESIGN.md keys as `key: value` lines.
 */
import { readFileSync } from 'node:fs';
import { ExperimentRun, parseExperimentConfig, randomGenome, resolveExperiment, createRng } from '@crowdanim/core/sim';
import { createNodePool } from '../src/node/node-pool.js';

const POPULATION = 64;
const REPEATS = 3;
const SEEDS = [1, 2, 3, 4, 5];
const CAP_SECONDS = Number(process.env.BENCH_CAP_SECONDS ?? 180);
const TARGET_METRES = 10;

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;

async function evaluationsPerSecond(workers: number): Promise<number> {
  const config = parseExperimentConfig({ population: POPULATION, episodeSeconds: 10, fitness: { terminate: false } });
  const experiment = resolveExperiment(config);
  const rng = createRng('seeded', 77);
  const genomes = Array.from({ length: POPULATION }, () => randomGenome(experiment.layout, rng));
  const pool = createNodePool({ workers });
  try {
    pool.configure(config);
    await pool.evaluate(genomes.slice(0, workers)); // load and warm every worker
    const rates: number[] = [];
    for (let r = 0; r < REPEATS; r++) {
      const start = performance.now();
      await pool.evaluate(genomes);
      rates.push(POPULATION / ((performance.now() - start) / 1000));
    }
    return median(rates);
  } finally {
    await pool.close();
  }
}

async function secondsTo10m(seed: number): Promise<{ seconds: number; capped: boolean; best: number; evaluations: number }> {
  const base = JSON.parse(readFileSync(new URL('./walker-10m.config.json', import.meta.url), 'utf8')) as object;
  const run = ExperimentRun.create({ ...base, seed });
  const pool = createNodePool({ workers: 2 });
  let best = -Infinity;
  try {
    pool.configure(run.config);
    const start = performance.now();
    while ((performance.now() - start) / 1000 < CAP_SECONDS) {
      const results = await pool.evaluate(run.ask());
      run.tell(results);
      for (const r of results) {
        if (!r.terminated && r.terms.distance > best) best = r.terms.distance;
      }
      if (best >= TARGET_METRES) {
        return { seconds: (performance.now() - start) / 1000, capped: false, best, evaluations: run.history.at(-1)!.evaluations };
      }
    }
    return { seconds: CAP_SECONDS, capped: true, best, evaluations: run.history.at(-1)?.evaluations ?? 0 };
  } finally {
    await pool.close();
  }
}

const one = await evaluationsPerSecond(1);
const two = await evaluationsPerSecond(2);
console.log(`walker generation: P = ${POPULATION}, 600 steps, median of ${REPEATS}`);
console.log('| workers | evaluations/s |');
console.log('| ---: | ---: |');
console.log(`| 1 | ${one.toFixed(1)} |`);
console.log(`| 2 | ${two.toFixed(1)} |`);

const outcomes = [];
console.log(`\ntime to ${TARGET_METRES} m in a 10 s episode without falling (2 workers, cap ${CAP_SECONDS} s)`);
console.log('| seed | seconds | best non-falling distance (m) | evaluations |');
console.log('| ---: | ---: | ---: | ---: |');
for (const seed of SEEDS) {
  const outcome = await secondsTo10m(seed);
  outcomes.push(outcome);
  console.log(`| ${seed} | ${outcome.capped ? `${CAP_SECONDS} (capped)` : outcome.seconds.toFixed(1)} | ${outcome.best.toFixed(2)} | ${outcome.evaluations} |`);
}
const capped = outcomes.filter((o) => o.capped).length;
if (capped > 0) console.log(`${capped} of ${SEEDS.length} seeds hit the ${CAP_SECONDS} s cap and count as ${CAP_SECONDS} s`);

console.log(`eval_per_s_1_worker: ${one.toFixed(2)}`);
console.log(`eval_per_s_2_workers: ${two.toFixed(2)}`);
console.log(`ratio_2_workers: ${(two / one).toFixed(3)}`);
console.log(`seconds_to_10m_median: ${median(outcomes.map((o) => o.seconds)).toFixed(1)}`);
