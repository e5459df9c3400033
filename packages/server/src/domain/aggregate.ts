import type { Aggregate } from '@crowdanim/core/schema';

/** The crowd's verdict on a solution, as the API reports it (shared with the clients through core). */
export type { Aggregate };

export const GOOD_THRESHOLD = 0.5;

export function aggregate(voteSum: number, voteCount: number): Aggregate {
  if (voteCount <= 0) return { average: null, votes: 0, good: null };
  const average = voteSum / voteCount;
  return { average, votes: voteCount, good: average >= GOOD_THRESHOLD };
}
