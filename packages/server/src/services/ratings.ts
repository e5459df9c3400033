import { SqliteError } from 'better-sqlite3';
import type { GroupCommit } from '../db/group-commit.js';
import type { Repositories } from '../repositories/index.js';
import { alreadyRated, assertVotable, voteEffect } from './vote-rules.js';

import type { VoteResult } from '@crowdanim/core/schema';

export type { VoteResult };

/** The SQLite engine's votes: a unit of the group commit on the synchronous repositories (PostgreSQL: repositories/pg/rating-loop.ts). */
export class RatingService {
  private readonly voteUnit;

  constructor(
    private readonly repos: Repositories,
    private readonly now: () => number,
    private readonly writes: GroupCommit,
    /** On a simulated-crowd server every vote is a simulated one. */
    simulation = false,
    /** Called inside each vote's transaction (the reliability fit marks itself stale). */
    private readonly onVote: () => void = () => {},
  ) {
    const { tasks, ratings, solutions } = repos;
    this.voteUnit = (raterId: string, taskId: number, value: 0 | 1, glitch: boolean, now: number): VoteResult => {
      const task = tasks.forVote(taskId);
      assertVotable(task, raterId, taskId, now);
      const { goldVote, leaseHeld, voteSum, voteCount, standing, shown } = voteEffect(task, value);
      try {
        ratings.insert({ raterId, solutionId: task.solution_id, taskId, value, createdAt: now, simulated: simulation, gold: goldVote, glitch });
      } catch (error) {
        if (error instanceof SqliteError && error.code === 'SQLITE_CONSTRAINT_UNIQUE') {
          throw alreadyRated(task.solution_id);
        }
        throw error;
      }
      if (!tasks.markUsed(taskId)) throw new Error(`task ${taskId} changed state during the vote`);
      const glitchFlag = glitch ? 1 : 0;
      if (!goldVote && leaseHeld) {
        const flagsChanged = standing.uncertain !== (task.uncertain === 1) || standing.settled !== (task.settled === 1);
        solutions.recordVote(task.solution_id, voteSum, voteCount, standing, flagsChanged, glitchFlag);
      } else {
        solutions.recordVoteGeneral(task.solution_id, { counted: goldVote ? 0 : 1, value, lease: leaseHeld ? 1 : 0, glitch: glitchFlag }, standing);
      }
      this.onVote();
      return { solutionId: task.solution_id, ...shown };
    };
  }

  /**
   * Records a vote against a task: only by the rater it was issued to, only
   * once, only before its lease expires. `glitch` flags the motion as a
   * physics exploit. A vote on a gold solution scores the rater and stays
   * out of the average. The rating, the task's state and the
   * solution's aggregates change in one transaction (a group commit's: the
   * promise settles once it is durable), or not at all.
   */
  vote(raterId: string, taskId: number, value: 0 | 1, glitch = false): Promise<VoteResult> {
    return this.writes.run(() => this.voteUnit(raterId, taskId, value, glitch, this.now()));
  }
}
