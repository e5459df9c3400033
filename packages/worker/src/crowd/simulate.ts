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
}

export interface CrowdReport {
  votes: number;
  yes: number;
  raters: number;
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
  const report: CrowdReport = { votes: 0, yes: 0, raters: raters.length };
  /** One rater's turn: false when the server has nothing left for it. */
  async function turn(rater: ApiClient): Promise<boolean> {
    const task = await rater.requestTask();
    if (task === null) return false;
    let motion = seen.get(task.solutionId);
    if (!motion) {
      const spec = skeletonSpecOf(parseExperimentConfig((await server.solution(task.solutionId)).config));
      motion = { spec, clip: decodeClip(await server.clip(task.solutionId)) };
      seen.set(task.solutionId, motion);
    }
    const probability = judge(motion.clip, motion.spec);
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
