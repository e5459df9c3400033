/**
 * Worker-pool speed and how fast the default config finds a gait.
 *
 * 1. Evaluations per second of one walker generation (P = 64, 600 steps,
 *    no early termination) on 1 and on 2 worker threads, median of 3. The
 *    workload is the paper's network (config version 1, 21:30:30:30:4), so
 *    the figure stays comparable with earlier measurements.
 * 2. Evaluations until the default config (`{}`: config version 3) first
 *    produces a 10 s walker episode without a fall that covers 10 m, for 5
 *    seeds, each capped at 20,000 evaluations (a capped seed counts as
 *    20,000), counted candidate by candidate; with the wall time on 2
 *    workers beside it. BENCH_CAP_SECONDS (default 600) also stops a seed
 *    by wall time, which then counts as capped: the evaluation counts are the
 *    figures that matter, since this machine's speed varies by 2x.
 * 3. The best non-falling 10 s distance of the hopper and of the dinosaur
 *    after 5,000 evaluations of the default config, median of 3 seeds.
 *
 * 4. Natural gaits (bench/natural.ts): the defaults' best on walker seeds
 *    1–10 read by core's gait report (`natural_seeds_of_10`,
 *    `upright_natural_seeds_of_10`), and the skeleton templates after 5,000
 *    evaluations (`new_layouts_natural`). BENCH_NATURAL=0 leaves this out.
 *
 * 1b. The same generation through the BullMQ queue on a Redis of its own,
 *    two `worker:serve` processes of one thread each (bench/queue.bench.ts),
 *    and the shard round trip's overhead.
 *
 * Prints tables, then the benchmark keys (docs/benchmarks.md) as `key: value` lines.
 */
import { parseExperimentConfig, randomGenome, resolveExperiment, createRng } from '@crowdanim/core/sim';
import { createNodePool } from '../src/node/node-pool.js';
import { queueFigures } from './queue.bench.js';
import { newLayouts, naturalSeeds } from './natural.js';
import { CAP_SECONDS, search, type Search } from './search.js';

const POPULATION = 64;
const REPEATS = 3;
const SEEDS = [1, 2, 3, 4, 5];
const EVALUATION_CAP = 20_000;
const TARGET_METRES = 10;
const DISTANCE_BUDGET = 5_000;
const DISTANCE_SEEDS = [1, 2, 3];
const NATURAL_SEEDS = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;

async function evaluationsPerSecond(workers: number): Promise<number> {
  const config = parseExperimentConfig({ version: 1, population: POPULATION, episodeSeconds: 10, fitness: { terminate: false } });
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

const one = await evaluationsPerSecond(1);
const two = await evaluationsPerSecond(2);
console.log(`walker generation: P = ${POPULATION}, 600 steps, median of ${REPEATS}`);
console.log('| workers | evaluations/s |');
console.log('| ---: | ---: |');
console.log(`| 1 | ${one.toFixed(1)} |`);
console.log(`| 2 | ${two.toFixed(1)} |`);
// The same generation through the BullMQ queue: two worker:serve processes of one thread (bench/queue.bench.ts).
const queue = await queueFigures();
console.log(`| queue, 2 worker:serve of 1 thread | ${queue.evaluationsPerSecond.toFixed(1)} (2 local threads alternately: ${queue.localEvaluationsPerSecond.toFixed(1)}) |`);

const outcomes: Search[] = [];
console.log(`\nevaluations until the default config first walks ${TARGET_METRES} m in a 10 s episode without falling (2 workers, cap ${EVALUATION_CAP} evaluations or ${CAP_SECONDS} s)`);
console.log('| seed | evaluations | seconds | best non-falling distance (m) |');
console.log('| ---: | ---: | ---: | ---: |');
for (const seed of SEEDS) {
  const outcome = await search({ seed }, EVALUATION_CAP, TARGET_METRES);
  outcomes.push(outcome);
  console.log(`| ${seed} | ${outcome.capped ? `${EVALUATION_CAP} (capped)` : outcome.evaluations} | ${outcome.seconds.toFixed(1)} | ${outcome.best.toFixed(2)} |`);
}
const capped = outcomes.filter((o) => o.capped).length;
if (capped > 0) console.log(`${capped} of ${SEEDS.length} seeds were capped and count as ${EVALUATION_CAP} evaluations`);

const distances: Record<string, number[]> = {};
console.log(`\nbest non-falling 10 s distance after ${DISTANCE_BUDGET} evaluations of the default config (2 workers)`);
console.log('| skeleton | seed | distance (m) | seconds |');
console.log('| --- | ---: | ---: | ---: |');
for (const skeleton of ['hopper', 'dinosaur']) {
  distances[skeleton] = [];
  for (const seed of DISTANCE_SEEDS) {
    const outcome = await search({ skeleton, seed }, DISTANCE_BUDGET, Infinity);
    distances[skeleton]!.push(outcome.best);
    console.log(`| ${skeleton} | ${seed} | ${outcome.best.toFixed(2)} | ${outcome.seconds.toFixed(1)} |`);
  }
}

const withNatural = process.env.BENCH_NATURAL !== '0';
const natural = withNatural ? await naturalSeeds(NATURAL_SEEDS) : [];
const layouts = withNatural ? await newLayouts(DISTANCE_SEEDS, DISTANCE_BUDGET) : [];
if (withNatural) {
  console.log('\nthe defaults\' best on walker-v1, by seed (core\'s gait report; NATURAL_WALK criteria)');
  console.log('| seed | distance (m) | pelvis height | phase | tilt (rad) | non-foot contact (s) | natural | also upright | what is missing |');
  console.log('| ---: | ---: | ---: | ---: | ---: | ---: | --- | --- | --- |');
  for (const n of natural) {
    const r = n.report;
    console.log(
      `| ${n.seed} | ${n.distance.toFixed(2)}${n.fell ? ' (fell)' : ''} | ${r.pelvisHeight.mean.toFixed(2)} | ${r.phase === null ? '–' : r.phase.toFixed(2)} | ${r.tilt.mean.toFixed(2)} ± ${r.tilt.spread.toFixed(2)} | ${r.nonFootContactSeconds.toFixed(2)} | ${n.problems.length === 0 ? 'yes' : 'no'} | ${n.uprightProblems.length === 0 ? 'yes' : 'no'} | ${n.uprightProblems.join('; ') || '–'} |`,
    );
  }
  console.log(`\nskeleton templates after ${DISTANCE_BUDGET} evaluations of the defaults`);
  console.log('| skeleton | seed | best standing distance (m) | the best\'s distance (m) | fell | what the best misses for a natural walk (0.5 m/s) |');
  console.log('| --- | ---: | ---: | ---: | --- | --- |');
  for (const l of layouts) console.log(`| ${l.skeleton} | ${l.seed} | ${l.bestStanding.toFixed(2)} | ${l.distance.toFixed(2)} | ${l.fell ? 'yes' : 'no'} | ${l.problems.join('; ') || '–'} |`);
}

console.log(`eval_per_s_1_worker: ${one.toFixed(2)}`);
console.log(`eval_per_s_2_workers: ${two.toFixed(2)}`);
console.log(`ratio_2_workers: ${(two / one).toFixed(3)}`);
console.log(`queue_eval_per_s_2_workers: ${queue.evaluationsPerSecond.toFixed(2)}`);
console.log(`queue_ratio_2_workers: ${(queue.evaluationsPerSecond / queue.localEvaluationsPerSecond).toFixed(3)}`);
console.log(`queue_shard_round_trip_overhead_ms: ${queue.roundTripOverheadMs.toFixed(2)}`);
console.log(`evaluations_to_10m_median: ${median(outcomes.map((o) => (o.capped ? EVALUATION_CAP : o.evaluations)))}`);
console.log(`seconds_to_10m_median: ${median(outcomes.map((o) => o.seconds)).toFixed(1)}`);
console.log(`hopper_distance_5k: ${median(distances.hopper!).toFixed(2)}`);
console.log(`dinosaur_distance_5k: ${median(distances.dinosaur!).toFixed(2)}`);
if (withNatural) {
  console.log(`natural_seeds_of_10: ${natural.filter((n) => n.problems.length === 0).length}`);
  console.log(`upright_natural_seeds_of_10: ${natural.filter((n) => n.uprightProblems.length === 0).length}`);
  // A layout moves when its median seed covers 5 m without a fall (the hopper's and dinosaur's rule).
  const skeletons = [...new Set(layouts.map((l) => l.skeleton))];
  const moving = skeletons.filter((id) => median(layouts.filter((l) => l.skeleton === id).map((l) => l.bestStanding)) >= 5);
  console.log(`new_layouts_natural: ${moving.length}`);
  console.log(`new_layouts_count: ${skeletons.length}`);
  console.log(`new_layouts_natural_runs: ${layouts.filter((l) => l.problems.length === 0).length}`);
}
