/**
 * The simulated crowd (tests and experiments only): synthetic raters whose
 * votes follow a hidden naturalness function of the motion (a judge), with
 * label noise, voting through the real HTTP API like people would. The
 * server marks their raters, and so their votes, as simulated (it accepts
 * them only when started with CROWDANIM_SIMULATION=1), and never mixes them
 * into what the gallery shows.
 */
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';
import { createRng, decodeClip, parseExperimentConfig, skeletonSpecOf, type Rng, type SkeletonSpec } from '@crowdanim/core/sim';
import type { ApiClient } from '@crowdanim/core/api';
import { serverClient } from '../cli/server-api.js';
import { judge as defaultJudge, type JudgeClip, type JudgeSkeleton } from './default-judge.js';

export type Judge = (clip: JudgeClip, skeleton: JudgeSkeleton) => number;

export interface CrowdOptions {
  server: string;
  raters: number;
  /** Probability that a vote is flipped (label noise), 0..0.5. */
  noise: number;
  judge?: Judge;
  seed: number;
  /** Stop after this many votes in all (default: until nothing is left to rate). */
  maxVotes?: number;
  /** Ask for pair tasks too (`pairs=1`): the server's CROWDANIM_PAIR_SHARE decides the mix. */
  pairs?: boolean;
  /** The perceptual scale's temperature for pairs (default 1): P(left) = σ((logit j(L) − logit j(R)) / τ). */
  tau?: number;
}

export interface CrowdReport {
  /** Every vote, single and pair. */
  votes: number;
  yes: number;
  /** Pair votes among them. */
  pairVotes: number;
  raters: number;
}

/** Below this difference of the judge's log-odds a simulated rater cannot tell two motions apart. */
export const TIE_LOGIT = 0.05;

const logit = (p: number) => {
  const q = Math.min(1 - 1e-6, Math.max(1e-6, p));
  return Math.log(q / (1 - q));
};

/**
 * A pair answer on a perceptual scale (Thurstone's law of comparative
 * judgement in its logistic form): people can tell the less bad of two bad
 * motions, so the choice follows the difference of the judge's log-odds,
 * not its two yes/no draws. `noise` flips the choice as it flips a vote;
 * motions the judge cannot tell apart are a tie.
 */
export function pairChoice(left: number, right: number, rng: Rng, noise: number, tau = 1): 'left' | 'right' | 'tie' {
  const difference = logit(left) - logit(right);
  if (Math.abs(difference) < TIE_LOGIT) return 'tie';
  let prefersLeft = rng.next() < 1 / (1 + Math.exp(-difference / tau));
  if (rng.next() < noise) prefersLeft = !prefersLeft;
  return prefersLeft ? 'left' : 'right';
}

/** Loads `judge` from an ES module file (a .ts file works under tsx). */
export async function loadJudge(file: string): Promise<Judge> {
  const module = (await import(pathToFileURL(resolve(file)).href)) as { judge?: unknown; default?: { judge?: unknown } };
  const judge = module.judge ?? module.default?.judge;
  if (typeof judge !== 'function') throw new Error(`${file} does not export a function judge(clip, skeleton)`);
  return judge as Judge;
}

/** One simulated crowd's raters and judge: each `turn` asks for a task as one rater and votes on it. */
async function createCrowd(options: CrowdOptions) {
  const judge = options.judge ?? defaultJudge;
  const rng: Rng = createRng('seeded', options.seed);
  const server = serverClient(options.server);
  const raters: ApiClient[] = [];
  for (let i = 0; i < options.raters; i++) raters.push(server.withToken((await server.createRater({ simulated: true })).token));
  const seen = new Map<number, { spec: SkeletonSpec; clip: JudgeClip }>();
  const report: CrowdReport = { votes: 0, yes: 0, pairVotes: 0, raters: raters.length };
  async function judged(solutionId: number): Promise<number> {
    let motion = seen.get(solutionId);
    if (!motion) {
      const spec = skeletonSpecOf(parseExperimentConfig((await server.solution(solutionId)).config));
      motion = { spec, clip: decodeClip(await server.clip(solutionId)) };
      seen.set(solutionId, motion);
    }
    return judge(motion.clip, motion.spec);
  }
  /** One rater's turn: false when the server has nothing left for it. */
  async function turn(rater: ApiClient): Promise<boolean> {
    const task = await rater.requestTask({ pairs: options.pairs ?? false });
    if (task === null) return false;
    if ('kind' in task) {
      const choice = pairChoice(await judged(task.left), await judged(task.right), rng, options.noise, options.tau);
      await rater.rate(task.taskId, { choice });
      report.votes++;
      report.pairVotes++;
      return true;
    }
    const probability = await judged(task.solutionId);
    let yes = rng.next() < probability;
    if (rng.next() < options.noise) yes = !yes;
    await rater.rate(task.taskId, { value: yes ? 1 : 0 });
    report.votes++;
    if (yes) report.yes++;
    return true;
  }
  return { raters, report, turn };
}

/** Rates, rater by rater in turn, until nothing is left to rate (or maxVotes). */
async function rateAll(crowd: Awaited<ReturnType<typeof createCrowd>>, maxVotes: number | undefined): Promise<void> {
  let active = [...crowd.raters];
  while (active.length > 0 && (maxVotes === undefined || crowd.report.votes < maxVotes)) {
    const stillActive: ApiClient[] = [];
    for (const rater of active) {
      if (maxVotes !== undefined && crowd.report.votes >= maxVotes) break;
      if (await crowd.turn(rater)) stillActive.push(rater);
    }
    active = stillActive;
  }
}

export async function simulateCrowd(options: CrowdOptions): Promise<CrowdReport> {
  const crowd = await createCrowd(options);
  await rateAll(crowd, options.maxVotes);
  return crowd.report;
}

/**
 * A crowd that stays: rates everything left, then looks again every
 * `pollMs` for new solutions, until the signal (or maxVotes). For a driver
 * beside `pnpm crowd:loop` on a simulated-crowd server.
 */
export async function followCrowd(options: CrowdOptions & { pollMs?: number }, signal: AbortSignal): Promise<CrowdReport> {
  const crowd = await createCrowd(options);
  while (!signal.aborted && (options.maxVotes === undefined || crowd.report.votes < options.maxVotes)) {
    const before = crowd.report.votes;
    await rateAll(crowd, options.maxVotes);
    if (crowd.report.votes > before) continue;
    await new Promise<void>((resolve) => {
      const timer = setTimeout(done, options.pollMs ?? 1000);
      function done() {
        clearTimeout(timer);
        signal.removeEventListener('abort', done);
        resolve();
      }
      signal.addEventListener('abort', done, { once: true });
    });
  }
  return crowd.report;
}
