import { randomInt } from 'node:crypto';
import type { GroupCommit } from '../db/group-commit.js';
import type { Repositories } from '../repositories/index.js';
import { assignmentPolicies, type AssignmentPolicyId } from './assignment.js';
import { assertReleasable } from './vote-rules.js';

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
  /** Share of tasks that are gold checks, in [0, 1] (only while the rater has real work left). */
  goldRate: number;
}

/** Uniform in [0, 1) from the system's CSPRNG: raters must not predict gold checks. */
export const uniform = (): number => randomInt(0, 2 ** 47) / 2 ** 47;

/** A fresh random tie-break key (31 bits). */
export const drawShuffle = (): number => randomInt(0, 2 ** 31 - 1);

/** The SQLite engine's task leases: a unit of the group commit on the synchronous repositories (PostgreSQL: repositories/pg/rating-loop.ts). */
export class TaskService {
  private readonly assignUnit;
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
    private readonly writes: GroupCommit,
  ) {
    const policy = assignmentPolicies[settings.assignment];
    const { tasks, solutions } = repos;
    solutions.useActiveQueue(settings.assignment === 'active');
    // A sweep that was rolled back must run again, from the next unit on.
    writes.onRollback(() => (this.sweepAfter = -Infinity));
    const sweep = (now: number) => {
      if (now < this.sweepAfter) return;
      for (const solutionId of tasks.releaseExpired(now)) solutions.releaseLease(solutionId);
      this.sweepAfter = tasks.nextExpiry() ?? Infinity;
    };
    this.assignUnit = (raterId: string, now: number, ahead: boolean): Task | undefined => {
      sweep(now);
      const open = tasks.openForRater(raterId, now, ahead ? 2 : 1);
      const given = open[ahead ? 1 : 0];
      if (given) return { taskId: given.id, solutionId: given.solution_id, expiresAt: given.expires_at };
      const except = open[0]?.solution_id ?? 0;
      const solutionId = policy(solutions, raterId, settings.targetVotes, except);
      if (solutionId === undefined) return undefined;
      const expiresAt = now + settings.leaseMs;
      if (settings.goldRate > 0 && uniform() < settings.goldRate) {
        const goldId = solutions.pickGold(raterId, except);
        if (goldId !== undefined) {
          const taskId = tasks.insert(raterId, goldId, now, expiresAt, true);
          if (expiresAt < this.sweepAfter) this.sweepAfter = expiresAt;
          return { taskId, solutionId: goldId, expiresAt };
        }
      }
      const taskId = tasks.insert(raterId, solutionId, now, expiresAt);
      solutions.lease(solutionId, drawShuffle());
      if (expiresAt < this.sweepAfter) this.sweepAfter = expiresAt;
      return { taskId, solutionId, expiresAt };
    };
  }

  /**
   * The rater's open task, or a new lease on the next solution the policy
   * picks; undefined when nothing is left for this rater. `ahead`: the
   * rater's second open task (TaskAssigner), on another solution. While there is,
   * a share `goldRate` of new tasks are gold checks instead (a random gold
   * solution the rater has not rated), indistinguishable in the answer. Expired leases are
   * handed back first, in the same transaction (a group commit's: the
   * promise settles once it is durable).
   */
  assign(raterId: string, ahead = false): Promise<Task | undefined> {
    return this.writes.run(() => this.assignUnit(raterId, this.now(), ahead));
  }

  /** See TaskAssigner.release. A task released early is no longer open, so the expiry sweep leaves it alone. */
  release(raterId: string, taskId: number): Promise<void> {
    const { tasks, solutions } = this.repos;
    return this.writes.run(() => {
      const task = tasks.get(taskId);
      if (assertReleasable(task, raterId, taskId) && tasks.release(taskId) && task?.gold === 0) solutions.releaseLease(task.solution_id);
    });
  }
}
