/**
 * Are the default config's gaits natural? Runs the defaults to their end
 * (config version 3: 188 generations of 32, 6,016 evaluations, as the
 * studio's Start does) and reads the best's gait report (core's
 * describeGait) against core's NATURAL_WALK criteria.
 *
 * - `natural_seeds_of_10`: walker-v1, seeds 1–10: a best that covers 10 m in
 *   10 s with no fall, nothing but the feet on the ground, the pelvis at
 *   ≥ 0.8 of its standing height on average and the legs taking turns.
 * - `upright_natural_seeds_of_10`: the same seeds that also keep the torso
 *   steady (NATURAL_WALK's torso limits), which the four criteria
 *   leave out and a person does not.
 * - `new_layouts_natural`: of the skeleton templates (layouts nothing was
 *   tuned for), how many move ≥ 5 m without a fall within 5,000 evaluations
 *   of the defaults on their median seed of 1–3 (the hopper's and dinosaur's
 *   rule: the best distance of an episode without a fall);
 *   `new_layouts_natural_runs` counts the runs of them whose best (by
 *   fitness) is also a natural walk at 0.5 m/s.
 */
import { decodeClip, decodeGenome, describeGait, naturalWalkProblems, parseExperimentConfig, runEpisode, skeletonSpecOf, skeletonTemplates, type GaitReport } from '@crowdanim/core/sim';
import { search } from './search.js';

export interface NaturalSeed {
  seed: number;
  distance: number;
  fell: boolean;
  report: GaitReport;
  /** The four criteria and 10 m. */
  problems: string[];
  /** Those and the torso's. */
  uprightProblems: string[];
}

/** The best of a whole default run of `config`, with its gait report, and the best distance any episode of the run covered without a fall. */
export async function defaultRunBest(
  config: Record<string, unknown>,
  evaluations?: number,
): Promise<{ distance: number; fell: boolean; report: GaitReport; bestStanding: number }> {
  const defaults = parseExperimentConfig(config);
  const { run, best: bestStanding } = await search(config, evaluations ?? defaults.generations * defaults.population, Infinity, false);
  const best = run.best!;
  const episode = runEpisode(run.config, decodeGenome(best.genome));
  const report = describeGait(decodeClip(episode.clip), skeletonSpecOf(run.config), { terms: episode.terms });
  return { distance: episode.terms.distance, fell: episode.terminated, report, bestStanding };
}

export async function naturalSeeds(seeds: readonly number[]): Promise<NaturalSeed[]> {
  const out: NaturalSeed[] = [];
  for (const seed of seeds) {
    const { distance, fell, report } = await defaultRunBest({ seed });
    out.push({
      seed,
      distance,
      fell,
      report,
      problems: naturalWalkProblems(report, { torso: false }, fell),
      uprightProblems: naturalWalkProblems(report, {}, fell),
    });
  }
  return out;
}

export interface LayoutRun {
  skeleton: string;
  seed: number;
  /** The run's best (by fitness): its distance, whether it fell, what keeps it from a natural walk (at 0.5 m/s). */
  distance: number;
  fell: boolean;
  problems: string[];
  /** The best distance any episode covered without a fall: the hopper's and dinosaur's rule. */
  bestStanding: number;
}

export async function newLayouts(seeds: readonly number[], evaluations: number): Promise<LayoutRun[]> {
  const out: LayoutRun[] = [];
  for (const [id, spec] of Object.entries(skeletonTemplates)) {
    for (const seed of seeds) {
      const { distance, fell, report, bestStanding } = await defaultRunBest({ skeleton: spec, seed }, evaluations);
      out.push({ skeleton: id, seed, distance, fell, problems: naturalWalkProblems(report, { minSpeed: 0.5 }, fell), bestStanding });
    }
  }
  return out;
}
