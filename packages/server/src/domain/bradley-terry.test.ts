import { createRng } from '@crowdanim/core/sim';
import { describe, expect, it } from 'vitest';
import { fitBradleyTerry, type PairVote } from './bradley-terry.js';

/** Votes on random pairs of items with true scores `truth`, each voter right with the model's probability. */
function simulate(truth: number[], count: number, seed: number, ties = 0): PairVote[] {
  const rng = createRng('seeded', seed);
  const votes: PairVote[] = [];
  while (votes.length < count) {
    const left = Math.floor(rng.next() * truth.length);
    const right = Math.floor(rng.next() * truth.length);
    if (left === right) continue;
    if (rng.next() < ties) {
      votes.push({ left, right, choice: 'tie' });
      continue;
    }
    const p = 1 / (1 + Math.exp(-(truth[left]! - truth[right]!)));
    votes.push({ left, right, choice: rng.next() < p ? 'left' : 'right' });
  }
  return votes;
}

/** Spearman's rank correlation. */
function rankCorrelation(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const ranks = (values: ArrayLike<number>) => {
    const order = Array.from(values, (v, i) => [v, i] as const).sort((x, y) => x[0] - y[0]);
    const out = new Array<number>(values.length);
    order.forEach(([, i], rank) => (out[i] = rank));
    return out;
  };
  const ra = ranks(a);
  const rb = ranks(b);
  const n = ra.length;
  const d2 = ra.reduce((sum, r, i) => sum + (r - rb[i]!) ** 2, 0);
  return 1 - (6 * d2) / (n * (n * n - 1));
}

describe('fitBradleyTerry', () => {
  it('recovers the order of 30 items from 1,500 noisy pair votes', () => {
    const truth = Array.from({ length: 30 }, (_, i) => (i - 15) / 6);
    const fit = fitBradleyTerry(truth.length, simulate(truth, 1500, 3));
    expect(rankCorrelation(fit.scores, truth)).toBeGreaterThan(0.9);
    // Scores are on the truth's scale, shrunk a little toward 0 by the prior.
    const spread = Math.max(...fit.scores) - Math.min(...fit.scores);
    expect(spread).toBeGreaterThan(3);
    expect(spread).toBeLessThan(6);
  });

  it('keeps an item that won every comparison finite, and is more certain with more comparisons', () => {
    const votes: PairVote[] = [];
    for (let k = 0; k < 20; k++) votes.push({ left: 0, right: 1 + (k % 3), choice: 'left' });
    votes.push({ left: 3, right: 4, choice: 'left' });
    const fit = fitBradleyTerry(6, votes);
    expect(Number.isFinite(fit.scores[0]!)).toBe(true);
    expect(fit.scores[0]).toBeGreaterThan(fit.scores[3]!);
    expect(fit.uncertainty[0]).toBeLessThan(fit.uncertainty[4]!);
    // Never compared: the prior's mean and standard deviation.
    expect(fit.scores[5]).toBe(0);
    expect(fit.uncertainty[5]).toBeCloseTo(2, 12);
    expect(Array.from(fit.comparisons)).toEqual([20, 7, 7, 7, 1, 0]);
  });

  it('treats "can\'t tell" as half a win each way, symmetrically', () => {
    const fit = fitBradleyTerry(2, [
      { left: 0, right: 1, choice: 'tie' },
      { left: 1, right: 0, choice: 'tie' },
      { left: 0, right: 1, choice: 'left' },
      { left: 0, right: 1, choice: 'right' },
    ]);
    expect(fit.scores[0]).toBeCloseTo(0, 9);
    expect(fit.scores[1]).toBeCloseTo(0, 9);
    const one = fitBradleyTerry(2, [{ left: 0, right: 1, choice: 'left' }]);
    const mirrored = fitBradleyTerry(2, [{ left: 1, right: 0, choice: 'right' }]);
    expect(Array.from(one.scores)).toEqual(Array.from(mirrored.scores));
    expect(one.scores[0]).toBeCloseTo(-one.scores[1]!, 8);
  });

  it('gives the same fit whatever the order of the votes', () => {
    const truth = [1, 0.5, 0, -0.5, -1, 2];
    const votes = simulate(truth, 300, 9, 0.1);
    const reversed = fitBradleyTerry(truth.length, [...votes].reverse());
    const forward = fitBradleyTerry(truth.length, votes);
    for (let i = 0; i < truth.length; i++) expect(reversed.scores[i]).toBeCloseTo(forward.scores[i]!, 7);
  });

  it('refuses a vote on an unknown item or an item against itself', () => {
    expect(() => fitBradleyTerry(2, [{ left: 0, right: 2, choice: 'left' }])).toThrow(RangeError);
    expect(() => fitBradleyTerry(2, [{ left: 1, right: 1, choice: 'left' }])).toThrow(/items 1 and 1/);
  });
});
