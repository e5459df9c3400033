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

export function GlitchBadge({ flags, flagged }: { flags: number; flagged: boolean }) {
  if (flags === 0) return null;
  return (
    <span className={`badge badge-glitch${flagged ? ' badge-flagged' : ''}`} title="raters who flagged this motion as a physics glitch">
      {flagged ? 'flagged as glitch' : plural(flags, 'glitch flag')}
    </span>
  );
}
