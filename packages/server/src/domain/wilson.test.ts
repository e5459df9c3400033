import { describe, expect, it } from 'vitest';
import { voteStanding, wilsonInterval } from './wilson.js';
import { aggregate } from './aggregate.js';

describe('wilsonInterval', () => {
  it('spans everything without votes', () => {
    expect(wilsonInterval(0, 0)).toEqual({ lower: 0, upper: 1 });
  });

  it('matches published values', () => {
    // 1 of 1: [0.2065, 1]; 10 of 10: [0.7225, 1]; 5 of 10: [0.2366, 0.7634].
    expect(wilsonInterval(1, 1).lower).toBeCloseTo(0.2065, 4);
    expect(wilsonInterval(10, 10).lower).toBeCloseTo(0.7225, 4);
    const half = wilsonInterval(5, 10);
    expect(half.lower).toBeCloseTo(0.2366, 4);
    expect(half.upper).toBeCloseTo(0.7634, 4);
  });

  it('ranks many good votes above one good vote', () => {
    expect(wilsonInterval(9, 10).lower).toBeGreaterThan(wilsonInterval(1, 1).lower);
    expect(wilsonInterval(3, 3).lower).toBeGreaterThan(wilsonInterval(1, 1).lower);
  });
});

describe('voteStanding', () => {
  it('settles only after five votes whose interval excludes 0.5', () => {
    expect(voteStanding(4, 4)).toMatchObject({ uncertain: false, settled: false });
    expect(voteStanding(5, 5)).toMatchObject({ uncertain: false, settled: true });
    expect(voteStanding(0, 5)).toMatchObject({ uncertain: false, settled: true });
    expect(voteStanding(3, 5)).toMatchObject({ uncertain: true, settled: false });
    expect(voteStanding(0, 0)).toMatchObject({ uncertain: true, settled: false, wilsonLower: 0 });
  });
});

describe('aggregate', () => {
  it('is null before the first vote and good at 0.5', () => {
    expect(aggregate(0, 0)).toEqual({ average: null, votes: 0, good: null });
    expect(aggregate(1, 2)).toEqual({ average: 0.5, votes: 2, good: true });
    expect(aggregate(1, 3)).toEqual({ average: 1 / 3, votes: 3, good: false });
  });
});
