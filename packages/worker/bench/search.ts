import { ExperimentRun } from '@crowdanim/core/sim';
import { createNodePool } from '../src/node/node-pool.js';

/** BENCH_CAP_SECONDS (default 600) stops a search by wall time too; it then counts as capped. */
export const CAP_SECONDS = Number(process.env.BENCH_CAP_SECONDS ?? 600);

export interface Search {
  /** Evaluations until the first non-falling episode at or beyond the target, or the cap. */
  evaluations: number;
  /** No episode reached the target within the cap. */
  capped: boolean;
  /** Wall time until then (s). */
  seconds: number;
  /** Best non-falling distance within the evaluations the search ran. */
  best: number;
  /** The run, after the evaluations it was given (its best is the best by fitness). */
  run: ExperimentRun;
}

/**
 * Runs `config` on 2 workers, candidate by candidate, until `maxEvaluations`
 * are spent, or (with `stopAtTarget`) until an episode reaches `target`
 * metres without a fall.
 */
export async function search(config: object, maxEvaluations: number, target: number, stopAtTarget = true): Promise<Search> {
  const run = ExperimentRun.create({ ...config, generations: 100_000 });
  const pool = createNodePool({ workers: 2 });
  let best = -Infinity;
  let evaluations = 0;
  let reached: { evaluations: number; seconds: number } | undefined;
  try {
    pool.configure(run.config);
    const start = performance.now();
    const elapsed = () => (performance.now() - start) / 1000;
    while (evaluations < maxEvaluations && elapsed() < CAP_SECONDS) {
      const results = await pool.evaluate(run.ask());
      run.tell(results);
      for (const r of results) {
        if (evaluations >= maxEvaluations) break;
        evaluations++;
        if (!r.terminated && r.terms.distance > best) best = r.terms.distance;
        if (reached === undefined && best >= target) reached = { evaluations, seconds: elapsed() };
      }
      if (reached && stopAtTarget) break;
    }
    return reached
      ? { evaluations: reached.evaluations, capped: false, seconds: reached.seconds, best, run }
      : { evaluations: maxEvaluations, capped: true, seconds: elapsed(), best, run };
  } finally {
    await pool.close();
  }
}
