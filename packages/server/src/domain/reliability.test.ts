import { createSeededRng, type Rng } from '@crowdanim/core/sim';
import { describe, expect, it } from 'vitest';
import { fitReliability, type ReliabilityVote } from './reliability.js';

type Behaviour = { kind: 'honest'; accuracy: number } | { kind: 'random' } | { kind: 'always-yes' };

interface Crowd {
  truth: (0 | 1)[];
  behaviours: Behaviour[];
  votes: ReliabilityVote[];
  gold: Map<number, 0 | 1>;
}

/** Items of a known class, each rated by `perItem` distinct raters drawn at random. */
function simulate(rng: Rng, behaviours: Behaviour[], items: number, perItem: number, goldItems: number): Crowd {
  const truth = Array.from({ length: items }, () => (rng.next() < 0.5 ? 1 : 0) as 0 | 1);
  const votes: ReliabilityVote[] = [];
  for (let item = 0; item < items; item++) {
    const chosen = new Set<number>();
    // Every rater sees each gold item, as gold checks are mixed into everyone's tasks.
    const wanted = item < goldItems ? behaviours.length : perItem;
    while (chosen.size < wanted) chosen.add(Math.floor(rng.next() * behaviours.length));
    for (const rater of chosen) {
      const b = behaviours[rater]!;
      const value: 0 | 1 =
        b.kind === 'honest' ? (rng.next() < b.accuracy ? truth[item]! : ((1 - truth[item]!) as 0 | 1)) : b.kind === 'random' ? (rng.next() < 0.5 ? 1 : 0) : 1;
      votes.push({ rater, item, value });
    }
  }
  const gold = new Map<number, 0 | 1>();
  for (let item = 0; item < goldItems; item++) gold.set(item, truth[item]!);
  return { truth, behaviours, votes, gold };
}

function accuracy(estimate: (item: number) => number, crowd: Crowd, from: number): number {
  let right = 0;
  for (let item = from; item < crowd.truth.length; item++) if ((estimate(item) >= 0.5 ? 1 : 0) === crowd.truth[item]) right++;
  return right / (crowd.truth.length - from);
}

function plainAverage(crowd: Crowd): (item: number) => number {
  const sum = new Float64Array(crowd.truth.length);
  const count = new Float64Array(crowd.truth.length);
  for (const v of crowd.votes) {
    sum[v.item]! += v.value;
    count[v.item]!++;
  }
  return (item) => sum[item]! / count[item]!;
}

const mixed: Behaviour[] = [
  ...Array.from({ length: 8 }, (_, i): Behaviour => ({ kind: 'honest', accuracy: 0.75 + 0.025 * i })),
  ...Array.from({ length: 4 }, (): Behaviour => ({ kind: 'random' })),
  ...Array.from({ length: 4 }, (): Behaviour => ({ kind: 'always-yes' })),
];

describe('Dawid–Skene (two coins per rater)', () => {
  it('recovers the true class better than the plain average when spammers and always-yes raters vote', () => {
    const rows: string[] = [];
    let plainTotal = 0;
    let weightedTotal = 0;
    for (const seed of [1, 2, 3]) {
      const crowd = simulate(createSeededRng(seed), mixed, 300, 7, 12);
      const fit = fitReliability({ raters: mixed.length, items: crowd.truth.length, votes: crowd.votes, gold: crowd.gold });
      const plain = accuracy(plainAverage(crowd), crowd, 12);
      const weighted = accuracy((item) => fit.posterior[item]!, crowd, 12);
      plainTotal += plain;
      weightedTotal += weighted;
      rows.push(`seed ${seed}: plain average ${plain.toFixed(3)}, weighted ${weighted.toFixed(3)} (${fit.iterations} EM iterations)`);
      expect(weighted).toBeGreaterThan(plain + 0.05);

      // The model finds who is who: every honest rater above every spammer and always-yes rater.
      const honest = fit.raters.filter((_, j) => mixed[j]!.kind === 'honest');
      const others = fit.raters.filter((_, j) => mixed[j]!.kind !== 'honest');
      expect(Math.min(...honest.map((r) => r.reliability))).toBeGreaterThan(Math.max(...others.map((r) => r.reliability)));
      // A spammer can look better than chance on ~130 votes; nearly all are caught.
      expect(others.filter((r) => r.downWeighted).length).toBeGreaterThanOrEqual(7);
      expect(honest.every((r) => !r.downWeighted)).toBe(true);
    }
    console.log(
      `class accuracy on 288 non-gold solutions, 7 votes each, 8 honest raters (0.75-0.93), 4 random, 4 always-yes:\n  ${rows.join('\n  ')}\n  mean: plain ${(plainTotal / 3).toFixed(3)}, weighted ${(weightedTotal / 3).toFixed(3)}`,
    );
  });

  it('without gold and with honest raters only agrees with the plain average on clear cases', () => {
    const honestOnly: Behaviour[] = Array.from({ length: 10 }, (): Behaviour => ({ kind: 'honest', accuracy: 0.85 }));
    const crowd = simulate(createSeededRng(7), honestOnly, 200, 9, 0);
    const fit = fitReliability({ raters: honestOnly.length, items: 200, votes: crowd.votes });
    const plain = plainAverage(crowd);
    for (let item = 0; item < 200; item++) {
      if (plain(item) >= 0.7) expect(fit.posterior[item]).toBeGreaterThan(0.5);
      if (plain(item) <= 0.3) expect(fit.posterior[item]).toBeLessThan(0.5);
    }
    expect(fit.raters.every((r) => Math.abs(r.reliability - 0.85) < 0.1)).toBe(true);
  });

  it('down-weights a rater who fails the gold checks, and gives a banned rater no weight, keeping the votes', () => {
    // Items 0-3 are gold (good); rater 0 answers them wrong, rater 1 right.
    const votes: ReliabilityVote[] = [];
    for (let item = 0; item < 4; item++) {
      votes.push({ rater: 0, item, value: 0 }, { rater: 1, item, value: 1 });
    }
    votes.push({ rater: 0, item: 4, value: 1 }, { rater: 2, item: 4, value: 1 });
    const gold = new Map<number, 0 | 1>([[0, 1], [1, 1], [2, 1], [3, 1]]);
    const fit = fitReliability({ raters: 3, items: 5, votes, gold, banned: new Set([2]) });
    expect(fit.raters[0]).toMatchObject({ goldVotes: 4, goldAccuracy: 0, downWeighted: true, weight: 0.1 });
    expect(fit.raters[1]).toMatchObject({ goldVotes: 4, goldAccuracy: 1, downWeighted: false, weight: 1 });
    expect(fit.raters[2]).toMatchObject({ votes: 1, weight: 0, downWeighted: true });
    // Gold items keep their known class; the item without trusted votes stays near the prior.
    expect(Array.from(fit.posterior.slice(0, 4))).toEqual([1, 1, 1, 1]);
    expect(fit.posterior[4]).toBeGreaterThan(0.5);
  });

  it('is deterministic and leaves an item without votes undefined (NaN)', () => {
    const crowd = simulate(createSeededRng(3), mixed, 50, 5, 4);
    const input = { raters: mixed.length, items: 51, votes: crowd.votes, gold: crowd.gold };
    const a = fitReliability(input);
    const b = fitReliability(input);
    expect(Array.from(a.posterior)).toEqual(Array.from(b.posterior));
    expect(Number.isNaN(a.posterior[50]!)).toBe(true);
  });
});
