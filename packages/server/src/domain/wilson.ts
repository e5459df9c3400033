/**
 * The Wilson score interval of a proportion (E. B. Wilson, "Probable
 * inference, the law of succession, and statistical inference", JASA 1927):
 * for `positive` successes out of `total` trials at the normal quantile z,
 *
 *   centre  = (p + z²/2n) / (1 + z²/n)
 *   half    = z * sqrt(p(1-p)/n + z²/4n²) / (1 + z²/n)
 *
 * Its lower bound ranks by rating fairly to solutions with few votes: one
 * vote of 1 scores 0.21, ten votes of 1 score 0.72. No votes give [0, 1].
 */
export const Z_95 = 1.959963984540054;

export interface Interval {
  lower: number;
  upper: number;
}

export function wilsonInterval(positive: number, total: number, z: number = Z_95): Interval {
  if (total <= 0) return { lower: 0, upper: 1 };
  const p = positive / total;
  const z2 = z * z;
  const denominator = 1 + z2 / total;
  const centre = (p + z2 / (2 * total)) / denominator;
  const half = (z * Math.sqrt((p * (1 - p)) / total + z2 / (4 * total * total))) / denominator;
  return { lower: Math.max(0, centre - half), upper: Math.min(1, centre + half) };
}

/** At least this many votes before policy `active` retires a solution. */
export const SETTLE_MIN_VOTES = 5;

/** What the vote counts say about a solution, as stored next to them. */
export interface VoteStanding {
  wilsonLower: number;
  /** The interval contains 0.5: the class is still open. */
  uncertain: boolean;
  /** Enough votes and the interval excludes 0.5: policy `active` stops asking. */
  settled: boolean;
}

export function voteStanding(sum: number, count: number): VoteStanding {
  const { lower, upper } = wilsonInterval(sum, count);
  const uncertain = lower <= 0.5 && upper >= 0.5;
  return { wilsonLower: lower, uncertain, settled: count >= SETTLE_MIN_VOTES && !uncertain };
}
