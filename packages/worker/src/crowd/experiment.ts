/**
 * `pnpm experiment:crowd-loop`: does the crowd make motions more natural?
 *
 * Starts its own simulated-crowd server on a temporary database (the only
 * place simulated raters exist), with an admin token (a critic needs 16
 * labelled solutions of 3 votes: with 8, a first critic's 5-fold AUC of
 * 1.000 on 8 solutions kept every later one out under the server's
 * replacement rule), then for each seed
 * runs, with equal evaluation budgets, on the project's default config
 * (version 2: gait observation, servo, sep-CMA-ES, 21:8:4; 6400 evaluations per arm):
 *   A  fitness only: one run of rounds x generations-per-round;
 *   B  the crowd loop (runCrowdLoop, `pnpm crowd:loop`'s library): rounds of
 *      optimise -> publish the best -> the simulated crowd rates (the
 *      afterPublish hook) -> the server retrains its critic (the admin
 *      action) -> optimise again with the naturalness term, seeded from the
 *      crowd's best of this loop's publications and the round's best.
 * Round 0 of B runs A's seed without a critic, so B and A share their first round.
 * The hidden naturalness of a final best is the judge's probability of a
 * "yes" (noise-free); the critic never sees the judge, only votes.
 *
 * Options: --judge FILE, --noise P (0.2), --votes MODE[,MODE...] (binary;
 * binary | pairwise | mixed: the crowd answers single tasks, pair tasks, or
 * both at the server's default CROWDANIM_PAIR_SHARE; a number is the
 * older form of --target-votes), --ratings N[,N...] (each mode's budget of
 * ratings over all seeds; default target x publish x rounds x seeds),
 * --target-votes N (10), --tau T (1, the pair answers' temperature),
 * --config-version V (default the newest; 2 leaves the crowd more to fix),
 * --naturalness-full-at M (the critic's score counts in full from M metres
 * on, in proportion below; default: whatever the distance), --seeds N (3),
 * --workers N, --generations N (per arm), --population N, --rounds N,
 * --publish N (8), --weight W (core's DEFAULT_NATURALNESS_WEIGHT), --critic-from-round R (1),
 * --keep (leave the temporary database).
 * Ends with the documented key lines active_votes_saved,
 * active_accuracy_minus_fewest, judge_auc_ceiling,
 * critic_auc_unseen_vs_judge, naturalness_ratio, naturalness_gain,
 * distance_ratio, ratings_used, critic_auc and distance_b_m.
 *
 * Its figures vary from run to run (the server breaks assignment ties at
 * random, so who rates what differs); docs/crowd-loop.md has runs.
 */
import { randomBytes } from 'node:crypto';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import {
  bytesToBase64,
  CriticScorer,
  DEFAULT_NATURALNESS_WEIGHT,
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
import { parseCriticModel } from '../cli/critic-source.js';
import { newestCritic, publishSolutions, serverClient } from '../cli/server-api.js';
import { judge as defaultJudge } from './default-judge.js';
import { newCrowdLoop, runCrowdLoop } from './loop.js';
import { startCrowdServer, type CrowdServer } from './server-process.js';
import { loadJudge, simulateCrowd, type Judge } from './simulate.js';

function hiddenNaturalness(judge: Judge, config: ExperimentConfig, genome: string): { naturalness: number; distance: number } {
  const episode = runEpisode(config, decodeGenome(genome));
  return { naturalness: judge(decodeClip(episode.clip), skeletonSpecOf(config)), distance: episode.terms.distance };
}

const mean = (xs: number[]) => xs.reduce((s, x) => s + x, 0) / xs.length;
const median = (xs: number[]) => {
  const sorted = [...xs].sort((a, b) => a - b);
  const mid = Math.floor(sorted.length / 2);
  return sorted.length % 2 === 1 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
};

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
  const api = serverClient(base);
  const solutions: PublishedSolution[] = [];
  for await (const item of api.eachSolution({ sort: 'recent', flagged: true })) {
    const detail = await api.solution(item.id);
    const config = parseExperimentConfig(detail.config);
    const genome = bytesToBase64(await api.genome(item.id));
    const clip = decodeClip(await api.clip(item.id));
    solutions.push({ config, genome, fitness: detail.fitness, good: item.good, judged: judge(clip, skeletonSpecOf(config)) });
  }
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
  for (const policy of ['fewest', 'active'] as const) {
    const server = await startCrowdServer({ db: join(dir, `${policy}.db`), votes, assignment: policy });
    try {
      const published = await publishSolutions(
        server.url,
        solutions.map((s) => ({ config: s.config, solution: { genome: s.genome, fitness: s.fitness, terms: {} as BestSolution['terms'], generation: 0 } })),
        { simulated: true },
      );
      const report = await simulateCrowd({ server: server.url, raters: votes + 2, noise, judge, seed: 4242 });
      let correct = 0;
      let counted = 0;
      for (const [i, outcome] of published.entries()) {
        if (!outcome.accepted) continue;
        const detail = await serverClient(server.url).solution(outcome.id!);
        counted++;
        if ((detail.good ?? false) === solutions[i]!.judged >= 0.5) correct++;
      }
      outcomes.push({ policy, votes: report.votes, accuracy: correct / Math.max(1, counted) });
    } finally {
      await server.stop();
    }
  }
  return outcomes;
}

const VOTE_MODES = ['binary', 'pairwise', 'mixed'] as const;
type VoteMode = (typeof VOTE_MODES)[number];

/** One arm B: how its crowd votes and how many ratings it may spend over all seeds. */
interface ArmB {
  mode: VoteMode;
  budget: number;
  /** Its name in the tables: B alone, or with its mode and budget when there are several. */
  name: string;
}

interface ArmOutcome {
  arm: ArmB;
  url: string;
  ratings: number;
  critic: Awaited<ReturnType<typeof newestCritic>>;
}

/** A bad option: its message, and exit 2. */
class ExperimentUsageError extends Error {}

function numberOption(flag: string, text: string, accept: (value: number) => boolean, what: string): number {
  const value = Number(text);
  if (text.trim() === '' || !Number.isFinite(value) || !accept(value)) throw new ExperimentUsageError(`--${flag} must be ${what}, got "${text}"`);
  return value;
}

function wholeOption(flag: string, text: string, min: number): number {
  if (!/^\d+$/.test(text.trim()) || Number(text) < min) throw new ExperimentUsageError(`--${flag} must be a whole number of at least ${min}, got "${text}"`);
  return Number(text);
}

async function main(argv: string[]): Promise<number> {
  const { values } = parseArgs({
    args: argv,
    options: {
      judge: { type: 'string' },
      noise: { type: 'string', default: '0.2' },
      votes: { type: 'string', default: 'binary' },
      ratings: { type: 'string' },
      'target-votes': { type: 'string', default: '10' },
      tau: { type: 'string', default: '1' },
      'config-version': { type: 'string' },
      'naturalness-full-at': { type: 'string' },
      seeds: { type: 'string', default: '3' },
      workers: { type: 'string', default: '2' },
      generations: { type: 'string', default: '200' },
      population: { type: 'string', default: '32' },
      rounds: { type: 'string', default: '4' },
      publish: { type: 'string', default: '8' },
      weight: { type: 'string', default: String(DEFAULT_NATURALNESS_WEIGHT) },
      'critic-from-round': { type: 'string', default: '1' },
      keep: { type: 'boolean', default: false },
    },
    strict: true,
  });
  const noise = numberOption('noise', values.noise, (p) => p >= 0 && p <= 0.5, 'a share from 0 to 0.5');
  // `--votes N` (a number) is the older spelling of --target-votes.
  const votesIsCount = /^\d+$/.test(values.votes.trim());
  const votes = wholeOption(votesIsCount ? 'votes' : 'target-votes', votesIsCount ? values.votes : values['target-votes'], 1);
  const modes = (votesIsCount ? 'binary' : values.votes).split(',').map((m) => m.trim());
  for (const mode of modes) {
    if (!VOTE_MODES.includes(mode as VoteMode)) throw new ExperimentUsageError(`--votes must be binary, pairwise or mixed (or a comma list of them), got "${mode}"`);
  }
  const tau = numberOption('tau', values.tau, (t) => t > 0, 'a number above 0');
  const naturalnessFullAt =
    values['naturalness-full-at'] === undefined ? undefined : numberOption('naturalness-full-at', values['naturalness-full-at'], (m) => m > 0, 'a distance in metres above 0');
  const seeds = wholeOption('seeds', values.seeds, 1);
  const generations = wholeOption('generations', values.generations, 1);
  const population = wholeOption('population', values.population, 4);
  const rounds = wholeOption('rounds', values.rounds, 1);
  const perRound = Math.floor(generations / rounds);
  if (perRound < 1) throw new ExperimentUsageError(`--generations ${generations} gives fewer than one generation to each of ${rounds} rounds`);
  const publishCount = wholeOption('publish', values.publish, 1);
  const weight = numberOption('weight', values.weight, (w) => w > 0, 'a number above 0');
  const criticFromRound = wholeOption('critic-from-round', values['critic-from-round'], 0);
  const workers = wholeOption('workers', values.workers, 1);
  const defaultBudget = votes * publishCount * rounds * seeds;
  const budgets = (values.ratings ?? String(defaultBudget)).split(',').map((b) => wholeOption('ratings', b, rounds * seeds));
  // One arm B per mode and budget, each on its own server, side by side in one table: as many budgets as modes pair up
  // (--votes mixed,pairwise,binary --ratings 960,320,960), otherwise every mode runs at every budget.
  const combos: [string, number][] = budgets.length === modes.length && modes.length > 1 ? modes.map((m, i) => [m, budgets[i]!]) : modes.flatMap((m) => budgets.map((b) => [m, b] as [string, number]));
  const arms: ArmB[] = combos.map(([mode, budget]) => ({ mode: mode as VoteMode, budget, name: combos.length === 1 ? 'B' : `B ${mode} ${budget}` }));
  const judge = values.judge ? await loadJudge(values.judge) : defaultJudge;
  // The project's default config (the newest version unless --config-version says otherwise).
  // --config-version 2: the defaults before the natural-walk priors, which leave the crowd more to fix.
  const configVersion = values['config-version'] === undefined ? undefined : wholeOption('config-version', values['config-version'], 1);
  const base = parseExperimentConfig(configVersion === undefined ? { population } : { version: configVersion, population });

  const dir = mkdtempSync(join(tmpdir(), 'crowdanim-loop-'));
  const adminToken = randomBytes(24).toString('hex');
  const pool = createNodePool({ workers });
  const started = performance.now();
  const rows: { seed: number; arm: string; naturalness: number; distance: number }[] = [];
  const unseen: UnseenSolution[] = [];
  // Genomes the crowd saw: a round seeds the next with its best, published ones included, so they come back.
  const published = new Set<string>();
  const distinctFame = <T extends { fitness: number }>(fame: readonly T[]) => fame.filter((s, i, all) => all.findIndex((o) => o.fitness === s.fitness) === i);
  const elapsed = () => `${((performance.now() - started) / 1000).toFixed(0)} s`;
  const servers: CrowdServer[] = [];
  const outcomes: ArmOutcome[] = [];
  try {
    console.log(
      `budget: ${population * perRound * rounds} evaluations per arm and seed (population ${population} x ${perRound * rounds} generations); B in ${rounds} rounds of ${perRound}, ` +
        `publishing ${publishCount} a round for up to ${votes} votes each, naturalness weight ${weight}; arms B: ${arms.map((a) => `${a.mode} at ${a.budget} ratings`).join(', ')}`,
    );
    for (let seed = 1; seed <= seeds; seed++) {
      const a = ExperimentRun.create({ ...base, generations: perRound * rounds, seed });
      await driveRun(a, pool);
      rows.push({ seed, arm: 'A', ...hiddenNaturalness(judge, a.config, a.best!.genome) });
      for (const solution of distinctFame(a.hallOfFame)) unseen.push({ config: a.config, genome: solution.genome });
      console.log(`seed ${seed} A: best ${a.best!.fitness.toFixed(3)}, distance ${a.best!.terms.distance.toFixed(2)} m, ${elapsed()}`);
    }
    for (const [index, arm] of arms.entries()) {
      // The loop asks for a retraining after each round's votes; the server's own threshold is off so that it trains at those points only.
      const server = await startCrowdServer({
        db: join(dir, `loop-${index}.db`),
        votes,
        env: {
          CROWDANIM_ADMIN_TOKEN: adminToken,
          CROWDANIM_CRITIC_RETRAIN_RATINGS: '0',
          CROWDANIM_CRITIC_MIN_SOLUTIONS: '16',
          CROWDANIM_CRITIC_MIN_VOTES: String(Math.min(3, votes)),
          ...(arm.mode === 'binary' ? { CROWDANIM_PAIR_SHARE: '0' } : arm.mode === 'pairwise' ? { CROWDANIM_PAIR_SHARE: '1' } : {}),
        },
      });
      servers.push(server);
      const url = server.url;
      // The budget is spread evenly over the seeds' rounds.
      const perCrowd = Math.floor(arm.budget / (seeds * rounds));
      // Every rating the crowd gave, single votes and pair votes alike (the server's stats count single ratings only).
      let crowdVotes = 0;
      for (let seed = 1; seed <= seeds; seed++) {
        const loop = newCrowdLoop(
          {
            server: url,
            rounds,
            generations: perRound,
            publishTop: publishCount,
            votes,
            // The crowd has answered before the wait (afterPublish): the wait only lets the comparison scores refresh (every 2 s).
            waitMinutes: arm.mode === 'binary' ? 10 : 0.05,
            seed,
            naturalnessWeight: weight,
            crowdSeeds: Math.floor(population / 4),
            carry: Math.floor(population / 4),
            // Each seed's loop builds on its own crowd's verdicts, so the seeds stay independent.
            crowdScope: 'loop',
            seedSort: arm.mode === 'pairwise' ? 'comparison' : 'rating',
            ...(naturalnessFullAt !== undefined ? { naturalnessFullAt } : {}),
            pollSeconds: 0.2,
            // The newest critic whatever its AUC, the loop's default (docs/crowd-loop.md has runs that left critics below 0.5 out).
            minCriticAuc: 0,
            // Round 0 is A's first round, on fitness alone, even when an earlier seed left a critic: from random genomes a
            // strongly weighted naturalness term found standing still before a gait (docs/crowd-loop.md).
            criticFromRound,
          },
          base,
        );
        const { state } = await runCrowdLoop(
          loop,
          { checkpoint: join(dir, `loop-${index}-${seed}.json`), adminToken, pool },
          {
            afterPublish: async (round) => {
              const report = await simulateCrowd({
                server: url,
                raters: votes + 2,
                noise,
                judge,
                seed: seed * 1000 + round,
                maxVotes: perCrowd,
                pairs: arm.mode !== 'binary',
                tau,
              });
              crowdVotes += report.votes;
            },
            onRoundEnd: (round) => {
              const critic = round.criticAfter ? `critic-${round.criticAfter.criticId} AUC ${round.criticAfter.auc?.toFixed(3) ?? 'n/a'}` : 'no critic';
              console.log(
                `${arm.name} seed ${seed} round ${round.round}: best ${round.best.fitness.toFixed(3)}, distance ${round.distance.toFixed(2)} m, critic score ${round.naturalness?.toFixed(3) ?? 'n/a'}, ` +
                  `${round.votes.received} votes, ${critic} (${round.training?.outcome ?? 'no training'}), ${elapsed()}`,
              );
            },
          },
        );
        for (const round of state.rounds) {
          for (const p of round.published) published.add(p.genome);
          for (const solution of distinctFame(round.hallOfFame)) unseen.push({ config: round.config, genome: solution.genome });
        }
        const last = state.rounds.at(-1)!;
        rows.push({ seed, arm: arm.name, ...hiddenNaturalness(judge, last.config, last.best.genome) });
      }
      const critic = await newestCritic(url);
      outcomes.push({ arm, url, ratings: crowdVotes, critic });
    }

    const armRows = (which: string) => rows.filter((r) => r.arm === which);
    console.log('\n| seed | arm | naturalness | distance |');
    console.log('| ---: | --- | ---: | ---: |');
    for (const r of rows) console.log(`| ${r.seed} | ${r.arm} | ${r.naturalness.toFixed(3)} | ${r.distance.toFixed(3)} |`);
    const nA = mean(armRows('A').map((r) => r.naturalness));
    const dA = mean(armRows('A').map((r) => r.distance));
    console.log('\n| arm | votes | ratings | mean naturalness | gain over A | natural and walking | final critic AUC (5-fold) |');
    console.log('| --- | --- | ---: | ---: | ---: | ---: | ---: |');
    const summaries = outcomes.map(({ arm, ratings, critic }) => {
      const b = armRows(arm.name);
      const nB = mean(b.map((r) => r.naturalness));
      const walking = b.filter((r) => r.naturalness >= 0.5 && r.distance >= 10).length;
      console.log(`| ${arm.name} | ${arm.mode} | ${ratings} | ${nB.toFixed(3)} | ${(nB - nA).toFixed(3)} | ${walking} of ${b.length} | ${critic?.metrics.auc?.toFixed(3) ?? 'n/a'} |`);
      return { arm, nB, dB: mean(b.map((r) => r.distance)), walking, ratings, critic };
    });
    console.log(`\nmean hidden naturalness A ${nA.toFixed(3)}; mean distance A ${dA.toFixed(3)} m; ${((performance.now() - started) / 60000).toFixed(1)} min`);

    // The first arm's server answers the critic and policy questions, as before there were several arms.
    const primary = summaries[0]!;
    const primaryUrl = outcomes[0]!.url;
    const critic = primary.critic;
    const criticAuc = critic?.metrics.auc ?? NaN;
    const onServer = await publishedSolutions(primaryUrl, judge);
    const ceiling = judgeCeiling(onServer);
    const neverRated = unseen.filter((s, i) => !published.has(s.genome) && unseen.findIndex((o) => o.genome === s.genome) === i);
    const held = critic ? unseenAuc(judge, parseCriticModel(critic.model, 'the final critic'), neverRated) : { auc: NaN, count: 0, good: 0 };
    console.log(
      `${primary.arm.name}: critic AUC on held-out rated solutions (5-fold, against the crowd's classes) ${criticAuc.toFixed(3)}; the judge's own AUC against those classes ${ceiling.toFixed(3)} (the ceiling label noise leaves); ` +
        `final critic on ${held.count} never-rated solutions (${held.good} good by the judge) against the judge's class ${held.auc.toFixed(3)}`,
    );
    for (const other of outcomes.slice(1)) {
      if (!other.critic) continue;
      const auc = unseenAuc(judge, parseCriticModel(other.critic.model, 'the final critic'), neverRated).auc;
      console.log(`${other.arm.name}: final critic on the never-rated solutions against the judge's class ${auc.toFixed(3)}`);
    }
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
    console.log(`naturalness_ratio: ${(primary.nB / nA).toFixed(3)}`);
    console.log(`naturalness_gain: ${(primary.nB - nA).toFixed(3)}`);
    console.log(`distance_ratio: ${(primary.dB / dA).toFixed(3)}`);
    console.log(`ratings_used: ${primary.ratings}`);
    console.log(`critic_auc: ${criticAuc.toFixed(3)}`);
    console.log(`distance_b_m: ${median(armRows(primary.arm.name).map((r) => r.distance)).toFixed(3)}`);
    console.log(`seeds_natural_and_walking: ${primary.walking}`);
    // Every arm's own keys, when there are several: naturalness_gain_pairwise_320 and so on.
    if (summaries.length > 1) {
      for (const s of summaries) {
        const key = `${s.arm.mode}_${s.arm.budget}`;
        console.log(`naturalness_gain_${key}: ${(s.nB - nA).toFixed(3)}`);
        console.log(`seeds_natural_and_walking_${key}: ${s.walking}`);
        console.log(`ratings_used_${key}: ${s.ratings}`);
      }
    }
    return 0;
  } finally {
    await pool.close();
    for (const server of servers) await server.stop();
    if (values.keep) console.log(`kept the loops' databases in ${dir}`);
    else rmSync(dir, { recursive: true, force: true });
  }
}

if (import.meta.url === `file://${process.argv[1]}`) {
  main(process.argv.slice(2)).then(
    (code) => process.exit(code),
    (error: unknown) => {
      if (error instanceof ExperimentUsageError || (error instanceof TypeError && 'code' in error && String(error.code).startsWith('ERR_PARSE_ARGS'))) {
        console.error(`experiment:crowd-loop: ${error.message}`);
        process.exit(2);
      }
      console.error(`experiment: ${(error as Error).stack ?? String(error)}`);
      process.exit(1);
    },
  );
}
