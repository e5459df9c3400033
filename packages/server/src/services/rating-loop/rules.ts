/**
 * The rating loop's rules, once for both engines: who may get which
 * solution, how many leases a solution takes, when a task is a gold check,
 * what a vote changes, and when expired leases are handed back. The
 * engines (sqlite.ts, postgres.ts) hold only their SQL and transactions.
 */
import { randomInt } from 'node:crypto';
import { aggregate, type Aggregate } from '../../domain/aggregate.js';
import { voteStanding, type VoteStanding } from '../../domain/wilson.js';
import { conflict, forbidden, notFound } from '../../errors.js';
import type { TaskForVote, TaskRow } from './rows.js';

export const ASSIGNMENT_POLICIES = ['fewest', 'active'] as const;
export type AssignmentPolicyId = (typeof ASSIGNMENT_POLICIES)[number];

/**
 * One queue a policy draws from: every solution below the target
 * (`fewest`), or the unsettled ones that are (`uncertain: true`) or are not
 * uncertain.
 */
export type AssignmentQueue = { kind: 'fewest' } | { kind: 'active'; uncertain: boolean };

/**
 * The queues of each policy, tried in order until one has a solution for
 * the rater. In every queue the lowest load (votes + open leases) comes
 * first; ties start at a random point of the shuffle order and wrap around.
 * - `fewest`: the fewest votes plus open leases first.
 * - `active`: spends votes where the class is still open. Solutions whose
 *   95% Wilson interval contains 0.5 come first (the critic's least sure
 *   first among equal loads); a solution with at least 5 votes whose
 *   interval excludes 0.5 is settled and gets no more tasks; those with
 *   fewer votes whose interval already excludes 0.5 come last.
 */
export const POLICY_QUEUES: Record<AssignmentPolicyId, readonly AssignmentQueue[]> = {
  fewest: [{ kind: 'fewest' }],
  active: [
    { kind: 'active', uncertain: true },
    { kind: 'active', uncertain: false },
  ],
};

/**
 * Which solutions a rater may be given as a single task, as an SQL
 * condition on a row of `solutions` (both engines' dialects read it): never
 * hidden, never the rater's own, never one the rater rated, never `except`
 * or `except2` (the solutions of the rater's other open task; 0: none), so
 * a task fetched ahead never shows the same solution. `rater`, `except` and
 * `except2` are the placeholders to use.
 */
export const eligibleSql = (rater: string, except: string, except2: string): string =>
  `${pairEligibleSql(rater, except, except2)}
  AND NOT EXISTS (SELECT 1 FROM ratings r WHERE r.rater_id = ${rater} AND r.solution_id = solutions.id)`;

/** The same for a side of a pair: a solution the rater rated alone may still be compared (a rater never gets the same two twice, pair-rules.ts). */
export const pairEligibleSql = (rater: string, except: string, except2: string): string =>
  `hidden = 0 AND (contributor_id IS NULL OR contributor_id <> ${rater}) AND id <> ${except} AND id <> ${except2}`;

/** A rater holds at most this many open tasks: the one shown and the one fetched ahead. */
export const MAX_OPEN_TASKS = 2;

/**
 * What the rater's open tasks (oldest first, at most `openLimit(ahead)`)
 * answer: the task to give again, or, when a new one is needed, the
 * solutions it must not be on (those of the open task; 0: none).
 */
export function openTaskToGive<T extends { solution_id: number; other_solution_id: number | null }>(
  open: readonly T[],
  ahead: boolean,
): { given: T } | { given: undefined; except: number; except2: number } {
  const given = open[ahead ? 1 : 0];
  return given ? { given } : { given: undefined, except: open[0]?.solution_id ?? 0, except2: open[0]?.other_solution_id ?? 0 };
}

/** How many open tasks a lease reads: the first, or with `ahead` the first two. */
export const openLimit = (ahead: boolean): 1 | 2 => (ahead ? MAX_OPEN_TASKS : 1);

/** Uniform in [0, 1) from the system's CSPRNG: raters must not predict gold checks. */
export const uniform = (): number => randomInt(0, 2 ** 47) / 2 ** 47;

/** A fresh random tie-break key (31 bits), drawn at every lease and as a queue's starting point. */
export const drawShuffle = (): number => randomInt(0, 2 ** 31 - 1);

/**
 * Whether a new task is a gold check (a random gold solution the rater has
 * not rated, indistinguishable in the answer): a share `goldRate` of the
 * tasks, drawn only while the rater has real work left.
 */
export const drawsGold = (goldRate: number): boolean => goldRate > 0 && uniform() < goldRate;

/**
 * Whether a vote on a task may be recorded: only by the rater it was issued
 * to, only once, only before its lease expires.
 */
export function assertVotable<T extends TaskRow>(task: T | undefined, raterId: string, taskId: number, now: number): asserts task is T {
  if (!task) throw notFound(`no task ${taskId}`);
  if (task.rater_id !== raterId) throw forbidden(`task ${taskId} was issued to another rater`);
  if (task.used === 1) throw conflict('task_used', `task ${taskId} has already been rated`);
  if (task.released === 1 || task.expires_at <= now) {
    throw conflict('task_expired', `the lease of task ${taskId} expired at ${new Date(task.expires_at).toISOString()}; ask for a new task`);
  }
}

/**
 * Whether a task may be handed back unrated: by the rater it was issued to,
 * unless it was rated. True when it holds a lease to hand back now; false
 * when it was released or expired already (handing back twice is no error).
 */
export function assertReleasable(task: TaskRow | undefined, raterId: string, taskId: number): boolean {
  if (!task) throw notFound(`no task ${taskId}`);
  if (task.rater_id !== raterId) throw forbidden(`task ${taskId} was issued to another rater`);
  if (task.used === 1) throw conflict('task_used', `task ${taskId} has already been rated`);
  return task.released === 0;
}

/** Whether handing `task` back frees a lease count on its solution (gold checks hold none). */
export const releaseFreesLease = (task: Pick<TaskRow, 'gold'>): boolean => task.gold === 0;

export const alreadyRated = (solutionId: number) => conflict('already_rated', `this rater has already rated solution ${solutionId}`);

/** What a vote changes on its solution, from the row it read (locked, or in the writer's transaction). */
export interface VoteEffect {
  /** The solution is gold now: the vote scores the rater and stays out of the average. */
  goldVote: boolean;
  /** The task held a lease count on the solution (it was not a gold check). */
  leaseHeld: boolean;
  /** 1 when the vote counts in the average, else 0. */
  counted: 0 | 1;
  voteSum: number;
  voteCount: number;
  standing: VoteStanding;
  /** The active policy's flags changed (an index write on SQLite). */
  flagsChanged: boolean;
  /** What the answer shows: a gold check answers like any task, with the tally of the votes on that solution. */
  shown: Aggregate;
}

export function voteEffect(task: TaskForVote, value: 0 | 1): VoteEffect {
  // Whether the vote counts follows the solution's gold status now; the lease count follows the task.
  const goldVote = task.solution_gold !== null;
  const voteSum = task.vote_sum + (goldVote ? 0 : value);
  const voteCount = task.vote_count + (goldVote ? 0 : 1);
  const standing = voteStanding(voteSum, voteCount);
  return {
    goldVote,
    leaseHeld: task.gold === 0,
    counted: goldVote ? 0 : 1,
    voteSum,
    voteCount,
    standing,
    flagsChanged: standing.uncertain !== (task.uncertain === 1) || standing.settled !== (task.settled === 1),
    shown: goldVote ? aggregate(task.gold_sum + value, task.gold_count + 1) : aggregate(voteSum, voteCount),
  };
}

/**
 * When expired leases need handing back: no open lease expires before
 * `after` (ms), so a sweep can wait until then. It may be too early (a used
 * lease still counts), never too late. Every lease lasts the same time, so
 * the bound holds for every instance on one database.
 */
export class SweepSchedule {
  private after = -Infinity;

  /** Whether a sweep is due at `now`. */
  due(now: number): boolean {
    return now >= this.after;
  }

  /** A lease was made that expires at `expiresAt`. */
  leased(expiresAt: number): void {
    if (expiresAt < this.after) this.after = expiresAt;
  }

  /** A sweep ran; `next` is the earliest expiry of the open leases left (undefined: none); `latest` caps it. */
  swept(next: number | undefined, latest = Infinity): void {
    this.after = Math.min(next ?? Infinity, latest);
  }

  /** What the schedule knew is lost (a sweep rolled back): sweep at the next chance. */
  forget(): void {
    this.after = -Infinity;
  }
}
