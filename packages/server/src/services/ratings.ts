import { SqliteError } from 'better-sqlite3';
import { aggregate, type Aggregate } from '../domain/aggregate.js';
import { voteStanding } from '../domain/wilson.js';
import { conflict, forbidden, notFound } from '../errors.js';
import type { Repositories } from '../repositories/index.js';

import type { VoteResult } from '@crowdanim/core/schema';

export type { VoteResult };

export class RatingService {
  private readonly voteTx;

  constructor(
    private readonly repos: Repositories,
    private readonly now: () => number,
    /** On a simulated-crowd server every vote is a simulated one. */
    simulation = false,
  ) {
    const { tasks, ratings, solutions } = repos;
    this.voteTx = repos.db.transaction((raterId: string, taskId: number, value: 0 | 1, now: number): VoteResult => {
      const task = tasks.forVote(taskId);
      if (!task) throw notFound(`no task ${taskId}`);
      if (task.rater_id !== raterId) throw forbidden(`task ${taskId} was issued to another rater`);
      if (task.used === 1) throw conflict('task_used', `task ${taskId} has already been rated`);
      if (task.released === 1 || task.expires_at <= now) {
        throw conflict('task_expired', `the lease of task ${taskId} expired at ${new Date(task.expires_at).toISOString()}; ask for a new task`);
      }
      try {
        ratings.insert(raterId, task.solution_id, taskId, value, now, simulation);
      } catch (error) {
        if (error instanceof SqliteError && error.code === 'SQLITE_CONSTRAINT_UNIQUE') {
          throw conflict('already_rated', `this rater has already rated solution ${task.solution_id}`);
        }
        throw error;
      }
      if (!tasks.markUsed(taskId)) throw new Error(`task ${taskId} changed state during the vote`);
      const voteSum = task.vote_sum + value;
      const voteCount = task.vote_count + 1;
      const standing = voteStanding(voteSum, voteCount);
      const flagsChanged = standing.uncertain !== (task.uncertain === 1) || standing.settled !== (task.settled === 1);
      solutions.recordVote(task.solution_id, voteSum, voteCount, standing, flagsChanged);
      return { solutionId: task.solution_id, ...aggregate(voteSum, voteCount) };
    });
  }

  /**
   * Records a vote against a task: only by the rater it was issued to, only
   * once, only before its lease expires. The rating, the task's state and the
   * solution's aggregates change in one transaction, or not at all.
   */
  vote(raterId: string, taskId: number, value: 0 | 1): VoteResult {
    return this.voteTx.immediate(raterId, taskId, value, this.now());
  }
}
