/**
 * `pnpm seed:demo`: the gallery's demo content, made by this batch tool.
 * Runs a batch for each entry of DEMO_RUNS (every built-in skeleton and two
 * of core's skeleton templates, several presets and both optimisers; config
 * version 3 but for the paper's setting) on worker threads and
 *
 *   - by default rewrites packages/server/demo/solutions.json, the set a
 *     fresh server database starts with (the server re-simulates each one
 *     when it loads them), or
 *   - with --publish URL posts each run's best to a running server.
 *
 * Options: --out FILE (another demo file), --publish URL, --workers N,
 * --only TEXT (run only the entries whose name contains TEXT; the others are
 * kept as they are in the file, which must hold them).
 * Exit codes: 0 success, 2 bad arguments, 1 failure.
 */
import { readFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import {
  createRng,
  decodeClip,
  decodeGenome,
  describeGait,
  encodeGenome,
  ExperimentRun,
  parseExperimentConfig,
  randomGenome,
  resolveExperiment,
  NATURAL_WALK,
  runEpisode,
  skeletonIdOf,
  skeletonSpecOf,
  skeletonTemplates,
  type GaitReport,
  type Genome,
  type NetworkLayout,
} from '@crowdanim/core/sim';
import { createNodePool } from '../node/node-pool.js';
import { driveRun } from '../run-driver.js';
import { writeJsonAtomic } from './files.js';
import { publishSolutions } from './server-api.js';

export const SEED_COMMAND = 'pnpm seed:demo';
/** Keep in step with packages/server/src/demo/schema.ts, which validates the file when the server loads it. */
export const DEMO_SET_VERSION = 1;
const DEFAULT_OUT = new URL('../../../server/demo/solutions.json', import.meta.url).pathname;
/** Short runs for poses and jumps; gaits get the budget they need to walk (a few thousand evaluations). */
const SHORT = { population: 16, generations: 10, episodeSeconds: 8 } as const;
/** Config version 3's own budget: the studio's Start. */
const GAIT = { population: 32, generations: 188, episodeSeconds: 10 } as const;

/** A gold check's known class (packages/server/src/demo/schema.ts); the server marks these on load. */
type GoldLabel = 'good' | 'poor';

/** What a demo solution promises; the demo set's test re-simulates each one and holds it to this. */
export interface DemoClaim {
  /** Forward distance of the pelvis (m) at least. */
  minDistance: number;
  /** The episode ran its whole length without a fall. */
  noFall: boolean;
  /** No body but the feet touches the ground (core's gait report). */
  onFeet?: boolean;
  /** The pelvis's mean height over its standing height, at least (core's gait report). */
  minPelvisHeight?: number;
}

/** Walks 10 m in 10 s without a fall, on its feet, without a crouch. */
const WALKS: DemoClaim = { minDistance: 10, noFall: true, onFeet: true, minPelvisHeight: NATURAL_WALK.minPelvisHeight };
const MOVES_ON: DemoClaim = { minDistance: 5, noFall: true, onFeet: true, minPelvisHeight: NATURAL_WALK.minPelvisHeight };

/** Whether an episode keeps its claim, and if not what it misses. */
export function claimProblems(claim: DemoClaim, episode: { terms: { distance: number }; terminated: boolean }, gait: GaitReport): string[] {
  const problems: string[] = [];
  if (episode.terms.distance < claim.minDistance) problems.push(`${episode.terms.distance.toFixed(2)} m, short of ${claim.minDistance} m`);
  if (claim.noFall && episode.terminated) problems.push('it fell');
  if (claim.onFeet && gait.nonFootContacts.length > 0) problems.push(`${gait.nonFootContacts.map((c) => c.body).join(', ')} touched the ground`);
  if (claim.minPelvisHeight !== undefined && gait.pelvisHeight.mean < claim.minPelvisHeight) problems.push(`the pelvis averaged ${gait.pelvisHeight.mean.toFixed(2)} of its standing height`);
  return problems;
}

export const DEMO_RUNS: { name: string; config: Record<string, unknown>; gold?: GoldLabel; claim?: DemoClaim }[] = [
  { name: 'walker walks, sep-CMA-ES seed 1', config: { ...GAIT, skeleton: 'walker', seed: 1 }, claim: WALKS },
  { name: 'walker walks, sep-CMA-ES seed 5', config: { ...GAIT, skeleton: 'walker', seed: 5 }, claim: WALKS },
  { name: 'walker walks, 1 Hz clock, seed 3', config: { ...GAIT, skeleton: 'walker', control: { clockHz: 1 }, seed: 3 }, claim: WALKS },
  { name: 'walker walks, seed 9', config: { ...GAIT, skeleton: 'walker', seed: 9 }, claim: WALKS },
  {
    name: 'walker climbs stairs, seed 3',
    config: { ...GAIT, skeleton: 'walker', seed: 3, scenarios: [{ name: 'stairs up', terrain: { kind: 'stairs', start: 1.5, stepHeight: 0.05, stepDepth: 0.6, count: 12 } }] },
    claim: WALKS,
  },
  {
    // Judged by its worse episode: it must walk on whether or not it is shoved.
    name: 'walker recovers from pushes, seed 1',
    config: {
      ...GAIT,
      skeleton: 'walker',
      seed: 1,
      fitness: { acrossScenarios: 'worst' },
      scenarios: [
        { name: 'shoved', pushes: [{ time: 3, body: 'torso', impulse: { x: 25 } }, { time: 6, body: 'torso', impulse: { x: -25 } }] },
        { name: 'flat' },
      ],
    },
    claim: WALKS,
  },
  // Characters nobody tuned for (core's skeleton templates), with the same defaults.
  { name: 'quadruped walks, seed 1', config: { ...GAIT, skeleton: skeletonTemplates['quadruped-v1'], seed: 1 }, claim: MOVES_ON },
  { name: 'bird walks, seed 2', config: { ...GAIT, skeleton: skeletonTemplates['bird-v1'], seed: 2 }, claim: MOVES_ON },
  { name: 'footed biped walks, seed 1', config: { ...GAIT, skeleton: skeletonTemplates['footed_biped-v1'], seed: 1 }, claim: MOVES_ON },
  { name: 'walker, the paper\'s setting, DE seed 1', config: { ...SHORT, version: 1, skeleton: 'walker', seed: 1 } },
  { name: 'walker, stand, sep-CMA-ES seed 3', config: { ...SHORT, skeleton: 'walker', fitness: { preset: 'stand' }, seed: 3 }, gold: 'good' },
  { name: 'walker, jump, sep-CMA-ES seed 4', config: { ...SHORT, skeleton: 'walker', fitness: { preset: 'jump' }, seed: 4 } },
  { name: 'hopper hops, sep-CMA-ES seed 1', config: { ...GAIT, skeleton: 'hopper', seed: 1 }, claim: MOVES_ON },
  { name: 'hopper, jump, sep-CMA-ES seed 2', config: { ...SHORT, skeleton: 'hopper', fitness: { preset: 'jump' }, seed: 2 } },
  { name: 'hopper, stand, GA seed 3', config: { ...SHORT, skeleton: 'hopper', fitness: { preset: 'stand' }, optimizer: { id: 'ga' }, seed: 3 } },
  { name: 'dinosaur walks, seed 2', config: { ...GAIT, skeleton: 'dinosaur', seed: 2 }, claim: WALKS },
  { name: 'dinosaur, stand, sep-CMA-ES seed 2', config: { ...SHORT, skeleton: 'dinosaur', fitness: { preset: 'stand' }, seed: 2 }, gold: 'good' },
  { name: 'dinosaur, jump, sep-CMA-ES seed 3', config: { ...SHORT, skeleton: 'dinosaur', fitness: { preset: 'jump' }, seed: 3 } },
];

/**
 * Obviously poor motions, made without optimisation, for gold checks: a
 * walker without a controller (it collapses in a heap) and a hopper whose
 * random controller is scaled up until it flails.
 */
export const DEMO_FIXED: { name: string; config: Record<string, unknown>; gold: GoldLabel; genome: (layout: NetworkLayout) => Genome }[] = [
  {
    name: 'walker, no controller (collapses)',
    config: { version: 1, skeleton: 'walker', fitness: { preset: 'walk' }, episodeSeconds: SHORT.episodeSeconds, seed: 1 },
    gold: 'poor',
    genome: (layout) => new Float32Array(layout.genomeLength),
  },
  {
    name: 'hopper, random controller x8 (flails)',
    config: { version: 1, skeleton: 'hopper', fitness: { preset: 'walk', terminate: false }, episodeSeconds: SHORT.episodeSeconds, seed: 1 },
    gold: 'poor',
    genome: (layout) => randomGenome(layout, createRng('seeded', 8)).map((w) => w * 8),
  },
];

async function main(argv: string[]): Promise<number> {
  let values: { out?: string; publish?: string; workers?: string; only?: string };
  try {
    ({ values } = parseArgs({ args: argv, options: { out: { type: 'string' }, publish: { type: 'string' }, workers: { type: 'string' }, only: { type: 'string' } }, strict: true }));
  } catch (error) {
    console.error(`seed:demo: ${(error as Error).message}`);
    return 2;
  }
  const workers = values.workers === undefined ? availableParallelism() : Number(values.workers);
  if (!Number.isInteger(workers) || workers < 1) {
    console.error(`seed:demo: --workers must be a positive integer, got "${values.workers}"`);
    return 2;
  }
  const out = resolve(process.env.INIT_CWD ?? process.cwd(), values.out ?? DEFAULT_OUT);
  const only = values.only;
  if (only !== undefined && !DEMO_RUNS.some((r) => r.name.includes(only))) {
    console.error(`seed:demo: --only "${only}" names no demo run (runs: ${DEMO_RUNS.map((r) => r.name).join('; ')})`);
    return 2;
  }
  if (only !== undefined && values.publish !== undefined) {
    console.error('seed:demo: --only rewrites part of a demo file; it cannot be combined with --publish');
    return 2;
  }
  // With --only, the entries not run come from the file as it is.
  const kept = new Map<string, unknown>();
  if (only !== undefined) {
    const existing = JSON.parse(readFileSync(out, 'utf8')) as { solutions?: { name: string }[] };
    for (const solution of existing.solutions ?? []) kept.set(solution.name, solution);
    const missing = DEMO_RUNS.filter((r) => !r.name.includes(only) && !kept.has(r.name)).map((r) => r.name);
    if (missing.length > 0) {
      console.error(`seed:demo: --only keeps the other runs from ${out}, but it lacks: ${missing.join('; ')}; run without --only`);
      return 2;
    }
  }
  const pool = createNodePool({ workers });
  const solutions = [];
  const runs: ExperimentRun[] = [];
  const unmet: string[] = [];
  try {
    for (const { name, config, claim } of DEMO_RUNS) {
      if (only !== undefined && !name.includes(only)) {
        solutions.push(kept.get(name));
        continue;
      }
      const started = performance.now();
      const run = ExperimentRun.create(config);
      await driveRun(run, pool);
      const best = run.best!;
      runs.push(run);
      const gold = DEMO_RUNS.find((r) => r.name === name)?.gold;
      solutions.push({
        name,
        skeleton: skeletonIdOf(run.config),
        config: run.config,
        genome: best.genome,
        fitness: best.fitness,
        generation: best.generation,
        ...(gold ? { gold } : {}),
        ...(claim ? { claim } : {}),
      });
      const episode = runEpisode(run.config, decodeGenome(best.genome));
      const gait = describeGait(decodeClip(episode.clip), skeletonSpecOf(run.config), { terms: episode.terms });
      const missed = claim === undefined ? [] : claimProblems(claim, episode, gait);
      console.log(
        `${name.padEnd(40)} fitness ${best.fitness.toFixed(4).padStart(9)}  ${episode.terms.distance.toFixed(2)} m${episode.terminated ? ', fell' : ''}  generation ${best.generation}  ${((performance.now() - started) / 1000).toFixed(1)} s${missed.length === 0 ? '' : `  CLAIM NOT MET: ${missed.join('; ')}`}`,
      );
      if (missed.length > 0) unmet.push(name);
    }
  } finally {
    await pool.close();
  }
  if (values.publish !== undefined) {
    const outcomes = await publishSolutions(values.publish, runs.map((run) => ({ config: run.config, solution: run.best! })));
    outcomes.forEach((o, i) => console.log(`${DEMO_RUNS[i]!.name}: ${o.accepted ? `published as solution ${o.id}` : `rejected: ${o.error}`}`));
    return outcomes.every((o) => o.accepted) ? 0 : 1;
  }
  for (const fixed of DEMO_FIXED) {
    const config = parseExperimentConfig(fixed.config);
    const genome = fixed.genome(resolveExperiment(config).layout);
    const { fitness } = runEpisode(config, genome);
    solutions.push({ name: fixed.name, skeleton: skeletonIdOf(config), config, genome: encodeGenome(genome), fitness, generation: 0, gold: fixed.gold });
    console.log(`${fixed.name.padEnd(28)} fitness ${fitness.toFixed(4).padStart(9)}  gold: ${fixed.gold}`);
  }
  if (unmet.length > 0) {
    console.error(`seed:demo: these runs did not make what they claim, so nothing was written: ${unmet.join('; ')}`);
    return 1;
  }
  writeJsonAtomic(out, { version: DEMO_SET_VERSION, command: SEED_COMMAND, solutions });
  console.log(`${solutions.length} demo solutions written to ${out}`);
  return 0;
}

main(process.argv.slice(2)).then(
  (code) => process.exit(code),
  (error: unknown) => {
    console.error(`seed:demo: ${(error as Error).message}`);
    process.exit(1);
  },
);
