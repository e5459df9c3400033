/**
 * `pnpm experiment:crowd-loop`: does the crowd make motions more natural?
 *
 * Starts its own server on a temporary database (the only place simulated
 * raters exist), then for each seed runs, with equal evaluation budgets,
 *   A  fitness only: the walker, `walk` preset, one run;
 *   B  rounds of optimise -> publish the best -> the simulated crowd rates
 *      -> the critic retrains on every rating so far (pnpm critic:train) ->
 *      optimise again with the naturalness term, seeded from the last
 *      round's best.
 * The hidden naturalness of a final best is the judge's probability of a
 * "yes" (noise-free); the critic never sees the judge, only votes.
 *
 * Options: --judge FILE, --noise P (0.2), --votes N (10), --seeds N (3),
 * --workers N, --generations N (per arm), --population N, --rounds N,
 * --keep (leave the temporary database, e.g. to study critics on it).
 * Ends with the documented key lines naturalness_ratio, naturalness_gain,
 * distance_ratio, ratings_used, critic_auc (the critic's 5-fold held-out
 * AUC against the crowd's classes), after active_votes_saved,
 * active_accuracy_minus_fewest, judge_auc_ceiling (the judge's own AUC
 * against those classes: what label noise leaves) and
 * critic_auc_unseen_vs_judge (the final critic on never-rated solutions
 * against the judge's class).
 *
 * Its figures vary from run to run (the server breaks assignment ties at
 * random, so who rates what differs); docs/crowd-loop.md has runs.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { createServer, type AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { fileURLToPath } from 'node:url';
import {
  CriticScorer,
  decodeClip,
  decodeGenome,
  ExperimentRun,
  framesOf,
  motionFeatures,
  parseExperimentConfig,
  rocAuc,
  runEpisode,
  skeletonSpecOf,
  type BestSolution,
  type CriticModel,
  type ExperimentConfig,
} from '@crowdanim/core/sim';
import { createNodePool } from '../node/node-pool.js';
import { driveRun } from '../run-driver.js';
import { publishSolutions } from '../cli/server-api.js';
import { judge as defaultJudge } from './default-judge.js';
import { loadJudge, simulateCrowd, type Judge } from './simulate.js';

const ROOT = fileURLToPath(new URL('../../../../', import.meta.url));

export function freePort(): Promise<number> {
  return new Promise((resolve) => {
    const server = createServer();
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address() as AddressInfo;
      server.close(() => resolve(port));
    });
  });
}

export async function startServer(db: string, port: number, votes: number, assignment: string): Promise<ChildProcess> {
  const child = spawn(process.execPath, ['--import', 'tsx', 'src/main.ts'], {
    cwd: join(ROOT, 'packages/server'),
    env: {
      ...process.env,
      PORT: String(port),
      HOST: '127.0.0.1',
      CROWDANIM_DB: db,
      CROWDANIM_TARGET_VOTES: String(votes),
      CROWDANIM_ASSIGNMENT: assignment,
      CROWDANIM_SIMULATION: '1',
      CROWDANIM_DEMO: '0',
      // A script is the crowd here: no rate limits.
      CROWDANIM_RATE_IP: '0',
      CROWDANIM_RATE_RATER: '0',
      CROWDANIM_RATE_RATER_CREATION: '0',
      CROWDANIM_RATE_UPLOAD: '0',
      CROWDANIM_RESIM_QUEUE: '1000',
      CROWDANIM_LOG_LEVEL: 'warn',
    },
    stdio: ['ignore', 'ignore', 'inherit'],
  });
  for (let attempt = 0; attempt < 600; attempt++) {
    try {
      if ((await fetch(`http://127.0.0.1:${port}/api/health`)).ok) return child;
    } catch {
      // not listening yet
    }
    if (child.exitCode !== null) throw new Error(`the server exited with code ${child.exitCode}`);
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error('the server did not answer /api/health within 60 s');
}

function trainCritic(db: string, seed: number): Promise<void> {
  return new Promise((resolve, reject) => {
    const child = spawn('pnpm', ['--silent', 'critic:train', '--db', db, '--seed', String(seed)], { cwd: ROOT, stdio: ['ignore', 'ignore', 'inherit'] });
    child.on('close', (code) => (code === 0 ? resolve() : reject(new Error(`critic:train exited with ${code}`))));
  });
}

interface CriticInfo {
  model: CriticModel;
  metrics: { auc: number | null; accuracy: number };
  ratings: number;
}

async function currentCritic(base: string): Promise<CriticInfo> {
  const response = await fetch(`${base}/api/critic`);
  if (!response.ok) throw new Error(`GET /api/critic: HTTP ${response.status}`);
  return (await response.json()) as CriticInfo;
}

function hiddenNaturalness(judge: Judge, config: ExperimentConfig, best: BestSolution): { naturalness: number; distance: number } {
  const episode = runEpisode(config, decodeGenome(best.genome));
  return { naturalness: judge(decodeClip(episode.clip), skeletonSpecOf(config)), distance: episode.terms.distance };
}

const mean = (xs: number[]) => xs.reduce((s, x) => s + x, 0) / xs.length;

/** A solution the crowd never rated (a run's hall of fame minus what was published). */
interface UnseenSolution {
  config: ExperimentConfig;
  genome: string;
}

/**
 * What the judge and the critic say about solutions the crowd never rated:
 * the AUC of the final critic's score against the judge's own class
 * (probability >= 0.5). The experiment may read the judge; the critic never
 * does: it was trained on votes only.
 */
function unseenAuc(judge: Judge, critic: CriticModel, solutions: readonly UnseenSolution[]): { auc: number; count: number; good: number } {
  const scorer = new CriticScorer(critic);
  const scores: number[] = [];
  const truth: boolean[] = [];
  for (const { config, genome } of solutions) {
    const clip = decodeClip(runEpisode(config, decodeGenome(genome)).clip);
    const spec = skeletonSpecOf(config);
    scores.push(scorer.score(motionFeatures(framesOf(clip), spec, config.episodeSeconds)));
    truth.push(judge(clip, spec) >= 0.5);
  }
  return { auc: rocAuc(scores, truth), count: truth.length, good: truth.filter(Boolean).length };
}

/** A solution on the loop's server, with what the judge makes of its stored clip. */
interface PublishedSolution {
  config: ExperimentConfig;
  genome: string;
  fitness: number;
  /** The crowd's class; null before any vote. */
  good: boolean | null;
  /** The judge's noise-free probability of a "yes". */
  judged: number;
}

/** Every solution on the server, newest first, glitch-flagged ones included. */
async function publishedSolutions(base: string, judge: Judge): Promise<PublishedSolution[]> {
  const solutions: PublishedSolution[] = [];
  let cursor: string | null = null;
  do {
    const page = (await (await fetch(`${base}/api/solutions?sort=recent&limit=100&flagged=include${cursor ? `&cursor=${encodeURIComponent(cursor)}` : ''}`)).json()) as {
      items: { id: number; good: boolean | null }[];
      nextCursor: string | null;
    };
    for (const item of page.items) {
      const detail = (await (await fetch(`${base}/api/solutions/${item.id}`)).json()) as { config: unknown; fitness: number };
      const config = parseExperimentConfig(detail.config);
      const genome = Buffer.from(await (await fetch(`${base}/api/solutions/${item.id}/genome`)).arrayBuffer()).toString('base64');
      const clip = decodeClip(new Uint8Array(await (await fetch(`${base}/api/solutions/${item.id}/clip`)).arrayBuffer()));
      solutions.push({ config, genome, fitness: detail.fitness, good: item.good, judged: judge(clip, skeletonSpecOf(config)) });
    }
    cursor = page.nextCursor;
  } while (cursor !== null);
  return solutions;
}

/**
 * The best AUC a critic can expect against the crowd's classes: the judge's
 * own noise-free probability as the score, against the class of the
 * average vote of every rated solution. Label noise and solutions whose
 * probability sits near 0.5 keep it below 1.
 */
function judgeCeiling(solutions: readonly PublishedSolution[]): number {
  const rated = solutions.filter((s) => s.good !== null);
  return rocAuc(
    rated.map((s) => s.judged),
    rated.map((s) => s.good === true),
  );
}

interface PolicyOutcome {
  policy: string;
  votes: number;
  accuracy: number;
}

/**
 * The same solutions rated by the same simulated crowd on two fresh servers,
 * one per assignment policy: the votes each spends until nothing is left,
 * and how often its class (average >= 0.5) matches the judge's truth.
 */
async function comparePolicies(solutions: readonly PublishedSolution[], judge: Judge, noise: number, votes: number, dir: string): Promise<PolicyOutcome[]> {
  const outcomes: PolicyOutcome[] = [];
  for (const policy of ['fewest', 'active']) {
    const port = await freePort();
    const server = await startServer(join(dir, `${policy}.db`), port, votes, policy);
    const url = `http://127.0.0.1:${port}`;
    try {
      const published = await publishSolutions(
        url,
        solutions.map((s) => ({ config: s.config, solution: { genome: s.genome, fitness: s.fitness, terms: {} as BestSolution['terms'], generation: 0 } })),
        { simulated: true },
      );
      const report = await simulateCrowd({ server: url, raters: votes + 2, noise, judge, seed: 4242 });
      let correct = 0;
      let counted = 0;
      for (const [i, outcome] of published.entries()) {
        if (!outcome.accepted) continue;
        const detail = (await (await fetch(`${url}/api/solutions/${outcome.id}`)).json()) as { good: boolean | null };
        counted++;
        if ((detail.good ?? false) === solutions[i]!.judged >= 0.5) correct++;
      }
      outcomes.push({ policy, votes: report.votes, accuracy: correct / Math.max(1, counted) });
    } finally {
      server.kill('SIGTERM');
    }
  }
  return outcomes;
}

async function main(argv: string[]): Promise<number> {
  const { values } = parseArgs({
    args: argv,
    options: {
      judge: { type: 'string' },
      noise: { type: 'string', default: '0.2' },
      votes: { type: 'string', default: '10' },
      seeds: { type: 'string', default: '3' },
      workers: { type: 'string', default: '2' },
      generations: { type: 'string', default: '48' },
      population: { type: 'string', default: '32' },
      rounds: { type: 'string', default: '4' },
      publish: { type: 'string', default: '8' },
      // 0.5: as natural as 1 within the runs' spread, with more of A's distance kept (docs/crowd-loop.md).
      weight: { type: 'string', default: '0.5' },
      keep: { type: 'boolean', default: false },
    },
    strict: true,
  });
  const judge = values.judge ? await loadJudge(values.judge) : defaultJudge;
  const noise = Number(values.noise);
  const votes = Number(values.votes);
  const seeds = Number(values.seeds);
  const generations = Number(values.generations);
  const population = Number(values.population);
  const rounds = Number(values.rounds);
  const perRound = Math.floor(generations / rounds);
  const publishCount = Number(values.publish);
  const weight = Number(values.weight);
  const base = { skeleton: 'walker-v1', observation: 'extended', network: { hidden: [16] }, population, episodeSeconds: 6, optimizer: { id: 'ga', params: { mutationRate: 0.1, mutationSigma: 0.3 } } };

  const dir = mkdtempSync(join(tmpdir(), 'crowdanim-loop-'));
  const db = join(dir, 'loop.db');
  const port = await freePort();
  const server = await startServer(db, port, votes, 'fewest');
  const url = `http://127.0.0.1:${port}`;
  const pool = createNodePool({ workers: Number(values.workers) });
  const started = performance.now();
  const rows: { seed: number; arm: 'A' | 'B'; naturalness: number; distance: number }[] = [];
  const unseen: UnseenSolution[] = [];
  // Genomes the crowd saw: a round seeds the next with its best, published ones included, so they come back.
  const published = new Set<string>();
  const distinctFame = (run: ExperimentRun) => run.hallOfFame.filter((s, i, all) => all.findIndex((o) => o.fitness === s.fitness) === i);
  let lastAuc = NaN;
  try {
    console.log(`budget: ${population * perRound * rounds} evaluations per arm and seed (population ${population} x ${perRound * rounds} generations); B in ${rounds} rounds of ${perRound}`);
    for (let seed = 1; seed <= seeds; seed++) {
      const a = ExperimentRun.create({ ...base, generations: perRound * rounds, seed });
      await driveRun(a, pool);
      rows.push({ seed, arm: 'A', ...hiddenNaturalness(judge, a.config, a.best!) });
      for (const solution of distinctFame(a)) unseen.push({ config: a.config, genome: solution.genome });

      let seedsForNext: string[] = [];
      let last: ExperimentRun | undefined;
      for (let round = 0; round < rounds; round++) {
        const critic = round === 0 ? undefined : await currentCritic(url).catch(() => undefined);
        const fitness = critic ? { preset: 'walk', weights: { naturalness: weight }, critic: critic.model } : { preset: 'walk' };
        const run = ExperimentRun.create({ ...base, fitness, generations: perRound, seed: seed * 100 + round, initialPopulation: seedsForNext });
        await driveRun(run, pool);
        const fame = distinctFame(run);
        const distinct = fame.slice(0, publishCount);
        for (const solution of fame.slice(publishCount)) unseen.push({ config: run.config, genome: solution.genome });
        for (const solution of distinct) published.add(solution.genome);
        await publishSolutions(url, distinct.map((solution) => ({ config: run.config, solution })), { simulated: true });
        await simulateCrowd({ server: url, raters: votes + 2, noise, judge, seed: seed * 1000 + round });
        const rated = ((await (await fetch(`${url}/api/stats`)).json()) as { solutions: number }).solutions;
        // The critic needs a few rated solutions before it can learn anything.
        if (rated >= 8) {
          await trainCritic(db, seed * 10 + round);
          lastAuc = (await currentCritic(url)).metrics.auc ?? NaN;
        }
        seedsForNext = run.hallOfFame.slice(0, Math.floor(population / 2)).map((s) => s.genome);
        last = run;
        console.log(`seed ${seed} round ${round}: best ${run.best!.fitness.toFixed(3)}, critic AUC ${lastAuc.toFixed(3)}, ${((performance.now() - started) / 1000).toFixed(0)} s`);
      }
      rows.push({ seed, arm: 'B', ...hiddenNaturalness(judge, parseExperimentConfig(last!.config), last!.best!) });
    }
    const stats = (await (await fetch(`${url}/api/stats`)).json()) as Record<string, number>;
    const ratings = stats.simulatedRatings ?? stats.ratings ?? NaN;
    const arm = (which: 'A' | 'B') => rows.filter((r) => r.arm === which);
    console.log('\n| seed | arm | hidden naturalness | distance (m) |');
    console.log('| ---: | --- | ---: | ---: |');
    for (const r of rows) console.log(`| ${r.seed} | ${r.arm} | ${r.naturalness.toFixed(3)} | ${r.distance.toFixed(3)} |`);
    const nA = mean(arm('A').map((r) => r.naturalness));
    const nB = mean(arm('B').map((r) => r.naturalness));
    const dA = mean(arm('A').map((r) => r.distance));
    const dB = mean(arm('B').map((r) => r.distance));
    console.log(`\nmean hidden naturalness A ${nA.toFixed(3)}, B ${nB.toFixed(3)}; mean distance A ${dA.toFixed(3)} m, B ${dB.toFixed(3)} m; ${ratings} ratings; final critic AUC ${lastAuc.toFixed(3)}; ${((performance.now() - started) / 60000).toFixed(1)} min`);
    const onServer = await publishedSolutions(url, judge);
    const ceiling = judgeCeiling(onServer);
    const neverRated = unseen.filter((s, i) => !published.has(s.genome) && unseen.findIndex((o) => o.genome === s.genome) === i);
    const held = unseenAuc(judge, (await currentCritic(url)).model, neverRated);
    console.log(
      `critic AUC on held-out rated solutions (5-fold, against the crowd's classes) ${lastAuc.toFixed(3)}; the judge's own AUC against those classes ${ceiling.toFixed(3)} (the ceiling label noise leaves); ` +
        `final critic on ${held.count} never-rated solutions (${held.good} good by the judge) against the judge's class ${held.auc.toFixed(3)}`,
    );
    // The newest 100, as the policies' servers rate them from scratch.
    const policies = await comparePolicies(onServer.slice(0, 100), judge, noise, votes, dir);
    console.log('\n| policy | votes until done | class accuracy vs the judge |');
    console.log('| --- | ---: | ---: |');
    for (const p of policies) console.log(`| ${p.policy} | ${p.votes} | ${p.accuracy.toFixed(3)} |`);
    const [fewest, active] = policies;
    console.log(`active_votes_saved: ${fewest!.votes - active!.votes}`);
    console.log(`active_accuracy_minus_fewest: ${(active!.accuracy - fewest!.accuracy).toFixed(3)}`);
    console.log(`judge_auc_ceiling: ${ceiling.toFixed(3)}`);
    console.log(`critic_auc_unseen_vs_judge: ${held.auc.toFixed(3)}`);
    console.log(`naturalness_ratio: ${(nB / nA).toFixed(3)}`);
    console.log(`naturalness_gain: ${(nB - nA).toFixed(3)}`);
    console.log(`distance_ratio: ${(dB / dA).toFixed(3)}`);
    console.log(`ratings_used: ${ratings}`);
    console.log(`critic_auc: ${lastAuc.toFixed(3)}`);

    return 0;
  } finally {
    await pool.close();
    server.kill('SIGTERM');
    if (values.keep) console.log(`kept the loop's database: ${db}`);
    else rmSync(dir, { recursive: true, force: true });
  }
}

if (import.meta.url === `file://${process.argv[1]}`) main(process.argv.slice(2)).then(
  (code) => process.exit(code),
  (error: unknown) => {
    console.error(`experiment: ${(error as Error).message}`);
    process.exit(1);
  },
);
