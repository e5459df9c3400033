import type { PairChoice, PairVoteResult, SingleVoteResult } from '@crowdanim/core/api';
import type { GroupCommitStats } from '../../db/group-commit.js';
import type { AssignmentPolicyId } from './rules.js';

/** A single vote's answer. */
export type VoteResult = SingleVoteResult;
export type { PairChoice, PairVoteResult };

export interface Task {
  taskId: number;
  solutionId: number;
  /** Milliseconds since the epoch. */
  expiresAt: number;
  /** A pair task's right-hand solution (solutionId is the left one); absent on a single task. */
  otherSolutionId?: number;
}

export interface RatingLoopSettings {
  /** Votes per solution, counting open leases: no solution is leased past it. */
  targetVotes: number;
  /** How long a task's lease lasts (ms). */
  leaseMs: number;
  assignment: AssignmentPolicyId;
  /** Share of tasks that are gold checks, in [0, 1] (only while the rater has real work left). */
  goldRate: number;
  /** On a simulated-crowd server every vote is a simulated one. */
  simulation: boolean;
  /** Share of new tasks that are pairs, for clients that can show them, in [0, 1] (CROWDANIM_PAIR_SHARE). */
  pairShare: number;
}

/**
 * Leases a task, or undefined when nothing is left for the rater: one
 * transaction. Plain: the rater's oldest open task, or a new one. `ahead`:
 * the task after it, the rater's second open task on another solution,
 * created when there is none (a rater holds at most two open tasks), so a
 * client can fetch the next clip while the current one is answered.
 * Expired leases are handed back first. `pairs`: the client can show pair
 * tasks, and a share `pairShare` of its new tasks are pairs (pair-rules.ts);
 * without it the rater's open pair tasks are not given either.
 */
export interface TaskAssigner {
  assign(raterId: string, ahead?: boolean, pairs?: boolean): Promise<Task | undefined>;
  /**
   * Hands an unrated task back (the rater left): its lease slot is free at
   * once instead of at expiry. 404 unknown, 403 another rater's, 409
   * task_used once rated; released or expired already: nothing to do.
   */
  release(raterId: string, taskId: number): Promise<void>;
}

/**
 * Records a vote against a task: only by the rater it was issued to, only
 * once, only before its lease expires. `glitch` flags the motion as a
 * physics exploit. A vote on a gold solution scores the rater and stays
 * out of the average. The rating, the task's state and the solution's
 * aggregates change in one transaction, or not at all; the promise
 * settles once the change is durable.
 */
export interface VoteRecorder {
  vote(raterId: string, taskId: number, value: 0 | 1, glitch?: boolean): Promise<VoteResult>;
  /**
   * Records a pair vote, with the same checks; on a gold pair it scores the
   * rater and leaves the tallies alone. Answers both sides' tallies.
   */
  votePair(raterId: string, taskId: number, choice: PairChoice): Promise<PairVoteResult>;
}

/** The rating loop's writes: whether any is still under way, and how many commits they took. */
export interface LoopWrites {
  idle(): Promise<void>;
  readonly stats: GroupCommitStats;
}

/** One engine's rating loop. */
export interface RatingLoop {
  tasks: TaskAssigner;
  ratings: VoteRecorder;
  writes: LoopWrites;
}
