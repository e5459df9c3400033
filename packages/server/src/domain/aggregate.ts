/** The crowd's verdict on a solution, as the API reports it. */
export interface Aggregate {
  /** Mean vote in [0, 1]; null before the first vote. */
  average: number | null;
  votes: number;
  /** average >= 0.5; null before the first vote (no class yet). */
  good: boolean | null;
}

export const GOOD_THRESHOLD = 0.5;

export function aggregate(voteSum: number, voteCount: number): Aggregate {
  if (voteCount <= 0) return { average: null, votes: 0, good: null };
  const average = voteSum / voteCount;
  return { average, votes: voteCount, good: average >= GOOD_THRESHOLD };
}
