/**
 * The optimisers side by side on the default config (only `optimizer.id`
 * changes; each with its own default parameters): evaluations until the
 * first 10 s walker episode without a fall that covers 10 m, and the best
 * such distance within the budget, for seeds 1-5, on 2 workers. Shows why
 * sep-CMA-ES is the default; docs/benchmarks.md has the figures.
 *
 * `pnpm --filter @crowdanim/worker bench:optimizers` (BENCH_BUDGET, default
 * 6000 evaluations per seed). Prints a table, then `key: value` lines.
 */
import { CAP_SECONDS, search } from './search.js';

const BUDGET = Number(process.env.BENCH_BUDGET ?? 6000);
const SEEDS = [1, 2, 3, 4, 5];
const OPTIMIZERS = ['ga', 'de', 'openai-es', 'sep-cma-es'];
const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;

console.log(`default config, ${BUDGET} evaluations per seed (cap ${CAP_SECONDS} s), seeds ${SEEDS.join(', ')}`);
console.log('| optimizer | evaluations to 10 m, per seed | median | best non-falling distance (m), per seed | median |');
console.log('| --- | --- | ---: | --- | ---: |');
const lines: string[] = [];
for (const id of OPTIMIZERS) {
  const outcomes = [];
  // Each seed runs the whole budget: the first walker for the count, the best for the distance.
  for (const seed of SEEDS) outcomes.push(await search({ seed, optimizer: { id } }, BUDGET, 10, false));
  const finals = outcomes.map((o) => o.best);
  const counts = outcomes.map((o) => (o.capped ? BUDGET : o.evaluations));
  console.log(
    `| ${id} | ${outcomes.map((o) => (o.capped ? `>${BUDGET}` : String(o.evaluations))).join(', ')} | ${outcomes.filter((o) => o.capped).length > SEEDS.length / 2 ? `>${BUDGET}` : median(counts)} | ${finals.map((d) => d.toFixed(1)).join(', ')} | ${median(finals).toFixed(2)} |`,
  );
  lines.push(`evaluations_to_10m_median_${id.replace(/-/g, '_')}: ${median(counts)}`, `distance_${BUDGET}_median_${id.replace(/-/g, '_')}: ${median(finals).toFixed(2)}`);
}
for (const line of lines) console.log(line);
