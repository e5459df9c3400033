import { describe, expect, it } from 'vitest';
import { ApiError } from '../../errors.js';
import type { TaskForVote } from './rows.js';
import { assertReleasable, assertVotable, drawsGold, eligibleSql, openTaskToGive, POLICY_QUEUES, releaseFreesLease, SweepSchedule, voteEffect } from './rules.js';

const NOW = 1_000_000;
const task = (fields: Partial<TaskForVote> = {}): TaskForVote => ({
  id: 7,
  rater_id: 'r1',
  solution_id: 3,
  issued_at: NOW - 1000,
  expires_at: NOW + 1000,
  used: 0,
  released: 0,
  gold: 0,
  other_solution_id: null,
  vote_sum: 2,
  vote_count: 3,
  uncertain: 1,
  settled: 0,
  solution_gold: null,
  gold_sum: 0,
  gold_count: 0,
  ...fields,
});

const refusal = (work: () => unknown): { status: number; code: string } => {
  try {
    work();
  } catch (error) {
    if (error instanceof ApiError) return { status: error.status, code: error.code };
    throw error;
  }
  throw new Error('expected a refusal');
};

describe('the rating loop’s rules, without a database', () => {
  it('lets only the task’s rater vote, once, before the lease expires', () => {
    expect(() => assertVotable(task(), 'r1', 7, NOW)).not.toThrow();
    expect(refusal(() => assertVotable(undefined, 'r1', 7, NOW))).toEqual({ status: 404, code: 'not_found' });
    expect(refusal(() => assertVotable(task(), 'r2', 7, NOW))).toEqual({ status: 403, code: 'forbidden' });
    expect(refusal(() => assertVotable(task({ used: 1 }), 'r1', 7, NOW))).toEqual({ status: 409, code: 'task_used' });
    expect(refusal(() => assertVotable(task({ released: 1 }), 'r1', 7, NOW))).toEqual({ status: 409, code: 'task_expired' });
    expect(refusal(() => assertVotable(task({ expires_at: NOW }), 'r1', 7, NOW))).toEqual({ status: 409, code: 'task_expired' });
  });

  it('hands a task back once; twice or after expiry is no error, after a vote it is', () => {
    expect(assertReleasable(task(), 'r1', 7)).toBe(true);
    expect(assertReleasable(task({ released: 1 }), 'r1', 7)).toBe(false);
    expect(refusal(() => assertReleasable(task({ used: 1 }), 'r1', 7))).toEqual({ status: 409, code: 'task_used' });
    expect(refusal(() => assertReleasable(task(), 'r2', 7))).toEqual({ status: 403, code: 'forbidden' });
    expect(releaseFreesLease(task())).toBe(true);
    expect(releaseFreesLease(task({ gold: 1 }))).toBe(false);
  });

  it('counts a vote on a leased solution and turns the lease into it', () => {
    const effect = voteEffect(task(), 1);
    expect(effect).toMatchObject({ goldVote: false, leaseHeld: true, counted: 1, voteSum: 3, voteCount: 4 });
    expect(effect.shown).toMatchObject({ votes: 4 });
  });

  it('keeps a vote on a gold solution out of the average and answers with the gold tally', () => {
    const effect = voteEffect(task({ gold: 1, solution_gold: 1, gold_sum: 4, gold_count: 5 }), 0);
    expect(effect).toMatchObject({ goldVote: true, leaseHeld: false, counted: 0, voteSum: 2, voteCount: 3 });
    expect(effect.shown).toMatchObject({ votes: 6 });
  });

  it('marks the active queue’s flags changed only when the standing moves', () => {
    // Five yes votes of five: settled and no longer uncertain.
    expect(voteEffect(task({ vote_sum: 4, vote_count: 4, uncertain: 1, settled: 0 }), 1).flagsChanged).toBe(true);
    // One yes of three: still uncertain, not settled.
    expect(voteEffect(task({ vote_sum: 1, vote_count: 2, uncertain: 1, settled: 0 }), 0).flagsChanged).toBe(false);
  });

  it('gives the open task again, or the solutions a new one must avoid', () => {
    const open = [
      { id: 1, solution_id: 10, other_solution_id: null },
      { id: 2, solution_id: 11, other_solution_id: null },
    ];
    expect(openTaskToGive(open, false)).toEqual({ given: open[0] });
    expect(openTaskToGive(open, true)).toEqual({ given: open[1] });
    expect(openTaskToGive(open.slice(0, 1), true)).toEqual({ given: undefined, except: 10, except2: 0 });
    expect(openTaskToGive([], false)).toEqual({ given: undefined, except: 0, except2: 0 });
    // An open pair: the task fetched ahead avoids both of its solutions.
    expect(openTaskToGive([{ id: 3, solution_id: 12, other_solution_id: 13 }], true)).toEqual({ given: undefined, except: 12, except2: 13 });
  });

  it('draws gold checks at the configured share, never at 0', () => {
    expect(Array.from({ length: 200 }, () => drawsGold(0)).some(Boolean)).toBe(false);
    expect(Array.from({ length: 200 }, () => drawsGold(1)).every(Boolean)).toBe(true);
    const share = Array.from({ length: 4000 }, () => drawsGold(0.25)).filter(Boolean).length / 4000;
    expect(share).toBeGreaterThan(0.2);
    expect(share).toBeLessThan(0.3);
  });

  it('tries the active policy’s uncertain queue before the rest, fewest in one queue', () => {
    expect(POLICY_QUEUES.fewest).toEqual([{ kind: 'fewest' }]);
    expect(POLICY_QUEUES.active).toEqual([
      { kind: 'active', uncertain: true },
      { kind: 'active', uncertain: false },
    ]);
  });

  it('writes eligibility with the placeholders each engine uses', () => {
    const sql = eligibleSql('$1', '$2', '$3');
    expect(sql).toContain('hidden = 0');
    expect(sql).toContain('contributor_id <> $1');
    expect(sql).toContain('id <> $2');
    expect(sql).toContain('id <> $3');
    expect(sql).toContain('r.rater_id = $1');
    expect(eligibleSql('@rater', '@except', '@except2')).not.toContain('$');
  });

  it('sweeps when a lease may have expired, and not before', () => {
    const schedule = new SweepSchedule();
    expect(schedule.due(0)).toBe(true);
    schedule.swept(undefined);
    expect(schedule.due(NOW)).toBe(false);
    schedule.leased(NOW + 500);
    expect(schedule.due(NOW + 499)).toBe(false);
    expect(schedule.due(NOW + 500)).toBe(true);
    schedule.swept(NOW + 800, NOW + 700);
    expect(schedule.due(NOW + 699)).toBe(false);
    expect(schedule.due(NOW + 700)).toBe(true);
    schedule.leased(NOW + 900);
    expect(schedule.due(NOW + 700)).toBe(true);
    schedule.forget();
    expect(schedule.due(-1)).toBe(true);
  });
});
