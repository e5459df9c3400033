import { randomInt } from 'node:crypto';
import type { Repositories } from '../repositories/index.js';
import { assignmentPolicies, type AssignmentPolicyId } from './assignment.js';

export interface Task {
  taskId: number;
  solutionId: number;
  /** Milliseconds since the epoch. */
  expiresAt: number;
}

export interface TaskSettings {
  targetVotes: number;
  leaseMs: number;
  assignment: AssignmentPolicyId;
}

/** A fresh random tie-break key (31 bits). */
export const drawShuffle = (): number => randomInt(0, 2 ** 31 - 1);

export class TaskService {
  private readonly assignTx;
  /**
   * No open lease expires before this time (ms), so sweeping for expired
   * leases can wait until then. -Infinity: not known yet. It may be too
   * early (a used lease still counts), never too late.
   */
  private sweepAfter = -Infinity;

  constructor(
    private readonly repos: Repositories,
    private readonly settings: TaskSettings,
    private readonly now: () => number,
  ) {
    const policy = assignmentPolicies[settings.assignment];
    const { tasks, solutions } = repos;
    const sweep = (now: number) => {
      if (now < this.sweepAfter) return;
      for (const solutionId of tasks.releaseExpired(now)) solutions.releaseLease(solutionId);
      this.sweepAfter = tasks.nextExpiry() ?? Infinity;
    };
    this.assignTx = repos.db.transaction((raterId: string, now: number): Task | undefined => {
      sweep(now);
      const open = tasks.openForRater(raterId, now);
      if (open) return { taskId: open.id, solutionId: open.solution_id, expiresAt: open.expires_at };
      const solutionId = policy(solutions, raterId, settings.targetVotes);
      if (solutionId === undefined) return undefined;
      const expiresAt = now + settings.leaseMs;
      const taskId = tasks.insert(raterId, solutionId, now, expiresAt);
      solutions.lease(solutionId, drawShuffle());
      if (expiresAt < this.sweepAfter) this.sweepAfter = expiresAt;
      return { taskId, solutionId, expiresAt };
    });
  }

  /**
   * The rater's open task, or a new lease on the next solution the policy
   * picks; undefined when nothing is left for this rater. Expired leases are
   * handed back first, in the same transaction.
   */
  assign(raterId: string): Task | undefined {
    try {
      return this.assignTx.immediate(raterId, this.now());
    } catch (error) {
      this.sweepAfter = -Infinity; // the sweep may have been rolled back
      throw error;
    }
  }
}
