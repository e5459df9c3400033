/**
 * `pnpm --filter @crowdanim/worker bench:ablation`: what each natural prior
 * of config version 3 buys and costs. Runs the defaults, then the defaults
 * with one prior off at a time, to their end (188 generations of 32), on
 * walker-v1's seeds 1–10 and on every skeleton template (seed 1), and prints
 * per run the distance, the evaluations until the first 10 m episode
 * without a fall, and the best's gait report (core's describeGait), then a
 * summary row per variant. docs/gaits.md has a run of it.
 *
 * ABLATION_VARIANTS=defaults,no-torso limits the variants; ABLATION_SEEDS=1,2
 * the walker's seeds; ABLATION_TEMPLATES=0 leaves the templates out.
 */
import { decodeClip, decodeGenome, describeGait, naturalWalkProblems, parseExperimentConfig, runEpisode, skeletonSpecOf, skeletonTemplates } from '@crowdanim/core/sim';
import { search } from './search.js';

/** Each variant: the config fields it sets on top of the defaults (`{}`). */
export const ABLATION_VARIANTS: Record<string, { label: string; config: Record<string, unknown> }> = {
  defaults: { label: 'the defaults (config version 3)', config: {} },
  'no-effort': { label: 'effort off (energy 0)', config: { fitness: { weights: { energy: 0 } } } },
  'no-torso': { label: 'torso stabilisation off (tilt 0, pelvisSpin 0)', config: { fitness: { weights: { tilt: 0, pelvisSpin: 0 } } } },
  'no-crouch': { label: 'pelvis height off (crouch 0)', config: { fitness: { weights: { crouch: 0 } } } },
  'no-pace': { label: 'pace band off (offPace 0)', config: { fitness: { weights: { offPace: 0 } } } },
  'no-symmetry': { label: 'symmetry off (no symmetric network, asymmetry 0)', config: { network: { symmetric: false }, fitness: { weights: { asymmetry: 0 } } } },
  'soft-symmetry': { label: 'symmetry as a prior only (no symmetric network, asymmetry kept)', config: { network: { symmetric: false } } },
  'no-flight': { label: 'flight off (flight 0)', config: { fitness: { weights: { flight: 0 } } } },
  'no-contact': { label: 'non-foot contact off (nonFootContact 0, no ending on contact)', config: { fitness: { weights: { nonFootContact: 0 }, terminateOnContact: false } } },
  'fixed-clock': { label: 'the clock fixed at clockHz (not adaptive)', config: { control: { clock: 'fixed' } } },
  'version-2': { label: 'config version 2 (distance, no priors), for reference', config: { version: 2 } },
};

const merge = (base: Record<string, unknown>, extra: Record<string, unknown>): Record<string, unknown> => {
  const out: Record<string, unknown> = { ...base };
  for (const [key, value] of Object.entries(extra)) {
    const inner = out[key];
    out[key] = value && typeof value === 'object' && !Array.isArray(value) && inner && typeof inner === 'object' ? merge(inner as Record<string, unknown>, value as Record<string, unknown>) : value;
  }
  return out;
};

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;
const f2 = (x: number | null) => (x === null ? '–' : x.toFixed(2));

const variants = (process.env.ABLATION_VARIANTS ?? Object.keys(ABLATION_VARIANTS).join(',')).split(',');
const seeds = (process.env.ABLATION_SEEDS ?? '1,2,3,4,5,6,7,8,9,10').split(',').map(Number);
const subjects: { name: string; skeleton?: unknown; seeds: number[]; minSpeed: number }[] = [{ name: 'walker-v1', seeds, minSpeed: 1 }];
if (process.env.ABLATION_TEMPLATES !== '0') for (const [id, spec] of Object.entries(skeletonTemplates)) subjects.push({ name: id, skeleton: spec, seeds: [1], minSpeed: 0.5 });

console.log('| variant | skeleton | seed | distance (m) | evaluations to 10 m | pelvis height | tilt (rad) | phase | cadence (steps/s) | CoT | natural (4 criteria) | upright too | what is missing |');
console.log('| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | --- | --- |');
const summary: string[] = [];
for (const variant of variants) {
  const definition = ABLATION_VARIANTS[variant];
  if (!definition) throw new Error(`unknown variant "${variant}" (known: ${Object.keys(ABLATION_VARIANTS).join(', ')})`);
  for (const subject of subjects) {
    const rows: { natural: boolean; upright: boolean; reach: number; distance: number }[] = [];
    for (const seed of subject.seeds) {
      const config = merge({ seed, ...(subject.skeleton ? { skeleton: subject.skeleton } : {}) }, definition.config);
      const parsed = parseExperimentConfig(config);
      const outcome = await search(config, parsed.generations * parsed.population, 10, false);
      const best = outcome.run.best!;
      const episode = runEpisode(outcome.run.config, decodeGenome(best.genome));
      const report = describeGait(decodeClip(episode.clip), skeletonSpecOf(outcome.run.config), { terms: episode.terms });
      const four = naturalWalkProblems(report, { torso: false, minSpeed: subject.minSpeed }, episode.terminated);
      const all = naturalWalkProblems(report, { minSpeed: subject.minSpeed }, episode.terminated);
      rows.push({ natural: four.length === 0, upright: all.length === 0, reach: outcome.capped ? Infinity : outcome.evaluations, distance: episode.terms.distance });
      console.log(
        `| ${variant} | ${subject.name} | ${seed} | ${episode.terms.distance.toFixed(2)}${episode.terminated ? ' (fell)' : ''} | ${outcome.capped ? '–' : outcome.evaluations} | ${f2(report.pelvisHeight.mean)} | ${f2(report.tilt.mean)} ± ${f2(report.tilt.spread)} | ${f2(report.phase)} | ${f2(report.cadence)} | ${f2(report.costOfTransport)} | ${four.length === 0 ? 'yes' : 'no'} | ${all.length === 0 ? 'yes' : 'no'} | ${all.join('; ') || '–'} |`,
      );
    }
    if (subject.seeds.length > 1) {
      const reach = median(rows.map((r) => r.reach));
      summary.push(
        `| ${variant} | ${subject.name} | ${rows.filter((r) => r.natural).length} of ${rows.length} | ${rows.filter((r) => r.upright).length} of ${rows.length} | ${Number.isFinite(reach) ? reach : '> budget'} | ${median(rows.map((r) => r.distance)).toFixed(2)} |`,
      );
    }
  }
}
console.log('\n| variant | skeleton | natural (4 criteria) | upright too | median evaluations to 10 m | median distance (m) |');
console.log('| --- | --- | --- | --- | ---: | ---: |');
for (const line of summary) console.log(line);
