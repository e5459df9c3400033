import { describe, expect, it } from 'vitest';
import { assertKind, belief, choosePartner, drawsPair, pairInformation, pairOutcome, placeSides, PRIOR_SD, sameLineage, type PairCandidate } from './pair-rules.js';
import type { TaskRow } from './rows.js';

const candidate = (fields: Partial<PairCandidate> & { id: number }): PairCandidate => ({ parent_id: null, pair_load: 0, bt_score: null, bt_sd: null, critic_score: null, ...fields });
const task = (other: number | null): TaskRow => ({ id: 5, rater_id: 'r', solution_id: 1, issued_at: 0, expires_at: 1, used: 0, released: 0, gold: 0, other_solution_id: other });

describe('pair rules', () => {
  it('draws pairs at the share, only for clients that can show them', () => {
    expect(Array.from({ length: 100 }, () => drawsPair(1, false)).some(Boolean)).toBe(false);
    expect(Array.from({ length: 100 }, () => drawsPair(0, true)).some(Boolean)).toBe(false);
    expect(Array.from({ length: 100 }, () => drawsPair(1, true)).every(Boolean)).toBe(true);
    const share = Array.from({ length: 4000 }, () => drawsPair(0.3, true)).filter(Boolean).length / 4000;
    expect(share).toBeGreaterThan(0.25);
    expect(share).toBeLessThan(0.35);
  });

  it('believes the fitted score, else the critic on the log-odds scale, else the prior', () => {
    expect(belief(candidate({ id: 1, bt_score: 1.5, bt_sd: 0.5 }))).toEqual({ mean: 1.5, variance: 0.25 });
    expect(belief(candidate({ id: 1, critic_score: 0.5 }))).toEqual({ mean: 0, variance: PRIOR_SD ** 2 });
    expect(belief(candidate({ id: 1, critic_score: 0.9 })).mean).toBeCloseTo(Math.log(9), 10);
    expect(belief(candidate({ id: 1 }))).toEqual({ mean: 0, variance: PRIOR_SD ** 2 });
  });

  it('prefers partners close in score and uncertain, and others than its own lineage', () => {
    const a = candidate({ id: 1, bt_score: 0, bt_sd: 0.3 });
    const close = candidate({ id: 2, bt_score: 0.2, bt_sd: 0.3 });
    const far = candidate({ id: 3, bt_score: 4, bt_sd: 0.3 });
    const unsure = candidate({ id: 4, bt_score: 0.2, bt_sd: 1.5 });
    expect(pairInformation(a, close)).toBeGreaterThan(pairInformation(a, far));
    expect(pairInformation(a, unsure)).toBeGreaterThan(pairInformation(a, close));
    expect(choosePartner(a, [far, close, a])).toBe(close);
    const child = candidate({ id: 5, parent_id: 1, bt_score: 0.2, bt_sd: 0.3 });
    const sibling = candidate({ id: 6, parent_id: 9 });
    expect(sameLineage(a, child)).toBe(true);
    expect(sameLineage(candidate({ id: 7, parent_id: 9 }), sibling)).toBe(true);
    expect(sameLineage(a, close)).toBe(false);
    expect(pairInformation(a, child)).toBeCloseTo(pairInformation(a, close) / 2, 12);
    expect(choosePartner(a, [a])).toBeUndefined();
  });

  it('places the two sides in a random order', () => {
    const lefts = Array.from({ length: 400 }, () => placeSides(1, 2).left).filter((l) => l === 1).length;
    expect(lefts).toBeGreaterThan(150);
    expect(lefts).toBeLessThan(250);
  });

  it('refuses the other kind of vote with wrong_task_kind', () => {
    expect(() => assertKind(task(2), 'single')).toThrow(/pair task/);
    expect(() => assertKind(task(null), 'pair')).toThrow(/single task/);
    expect(() => assertKind(task(2), 'pair')).not.toThrow();
    expect(() => assertKind(task(null), 'single')).not.toThrow();
  });

  it('counts a choice as a win and a loss, a tie on both sides', () => {
    expect(pairOutcome('left')).toEqual({ left: { wins: 1, losses: 0, ties: 0 }, right: { wins: 0, losses: 1, ties: 0 } });
    expect(pairOutcome('right')).toEqual({ left: { wins: 0, losses: 1, ties: 0 }, right: { wins: 1, losses: 0, ties: 0 } });
    expect(pairOutcome('tie')).toEqual({ left: { wins: 0, losses: 0, ties: 1 }, right: { wins: 0, losses: 0, ties: 1 } });
  });
});
