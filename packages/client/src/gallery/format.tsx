import type { ComparisonScore } from '../api/types';
import { plural } from '../text/plural';

/** Shared wording of ratings (the e2e tests read these texts). */
export const formatAverage = (average: number | null): string => (average === null ? 'no votes' : average.toFixed(2));
export const formatVotes = (votes: number): string => plural(votes, 'vote');
export const badgeOf = (good: boolean | null): 'good' | 'poor' | 'unrated' => (good === null ? 'unrated' : good ? 'good' : 'poor');
export const formatFitness = (fitness: number): string =>
  Math.abs(fitness) >= 1000 || (fitness !== 0 && Math.abs(fitness) < 0.001) ? fitness.toExponential(3) : fitness.toFixed(3);

export function Badge({ good }: { good: boolean | null }) {
  const badge = badgeOf(good);
  return <span className={`badge badge-${badge}`}>{badge}</span>;
}

/** The reliability-weighted estimate, as a percentage chance of "good". */
export const formatWeighted = (weighted: number | null): string => (weighted === null ? 'not fitted yet' : `${Math.round(weighted * 100)}% good`);

/** "+0.42 ± 0.31": the Bradley–Terry score from pair votes (log-odds, 0 = the skeleton's average) and its standard error. */
export function formatComparison(comparison: ComparisonScore): string {
  const size = Math.abs(comparison.score).toFixed(2);
  // No "-0.00": a score that rounds to zero has no sign.
  const sign = size === '0.00' ? '' : comparison.score > 0 ? '+' : '-';
  return `${sign}${size} ± ${comparison.sd.toFixed(2)}`;
}

/** "3 wins, 1 loss, 2 ties": a solution's pair comparisons ("can't tell" is a tie). */
export const formatTally = (tally: { wins: number; losses: number; ties: number }): string =>
  `${plural(tally.wins, 'win')}, ${plural(tally.losses, 'loss', 'losses')}, ${plural(tally.ties, 'tie')}`;

export function GlitchBadge({ flags, flagged }: { flags: number; flagged: boolean }) {
  if (flags === 0) return null;
  return (
    <span className={`badge badge-glitch${flagged ? ' badge-flagged' : ''}`} title="raters who flagged this motion as a physics glitch">
      {flagged ? 'flagged as glitch' : plural(flags, 'glitch flag')}
    </span>
  );
}
