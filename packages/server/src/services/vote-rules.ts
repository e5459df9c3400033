import { aggregate, type Aggregate } from '../domain/aggregate.js';
import { voteStanding, type VoteStanding } from '../domain/wilson.js';
import { conflict, forbidden, notFound } from '../errors.js';
import type { TaskForVote, TaskRow } from '../repositories/tasks.js';

/**
 * Whether a vote on a task may be recorded: only by the rater it was issued
 * to, only once, only before its lease expires (the same rules on both engines).
 */
export function assertVotable(task: TaskForVote | undefined, raterId: string, taskId: number, now: number): asserts task is TaskForVote {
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

export const alreadyRated = (solutionId: number) => conflict('already_rated', `this rater has already rated solution ${solutionId}`);

/** What a vote changes on its solution, from the row it read (locked, or in the writer's transaction). */
export interface VoteEffect {
  /** The solution is gold now: the vote scores the rater and stays out of the average. */
  goldVote: boolean;
  /** The task held a lease count on the solution (it was not a gold check). */
  leaseHeld: boolean;
  voteSum: number;
  voteCount: number;
  standing: VoteStanding;
  /** What the answer shows: a gold check answers like any task, with the tally of the votes on that solution. */
  shown: Aggregate;
}

export function voteEffect(task: TaskForVote, value: 0 | 1): VoteEffect {
  // Whether the vote counts follows the solution's gold status now; the lease count follows the task.
  const goldVote = task.solution_gold !== null;
  const voteSum = task.vote_sum + (goldVote ? 0 : value);
  const voteCount = task.vote_count + (goldVote ? 0 : 1);
  return {
    goldVote,
    leaseHeld: task.gold === 0,
    voteSum,
    voteCount,
    standing: voteStanding(voteSum, voteCount),
    shown: goldVote ? aggregate(task.gold_sum + value, task.gold_count + 1) : aggregate(voteSum, voteCount),
  };
}
