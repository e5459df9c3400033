/**
 * Scores from pairwise votes: the Bradley–Terry model (R. A. Bradley and
 * M. E. Terry, "Rank analysis of incomplete block designs: I. The method
 * of paired comparisons", Biometrika 39, 1952), in its logistic form
 *
 *   P(i is preferred to j) = σ(θ_i − θ_j),   σ(x) = 1 / (1 + e^−x),
 *
 * with a Gaussian prior θ_i ~ N(0, priorVariance) on each score: it makes
 * the fit unique (the model alone fixes only differences), keeps an item
 * that won every comparison at a finite score, and pulls items with few
 * comparisons toward 0 (the average). "Can't tell" counts half a win each
 * way. The maximum a posteriori scores come from Newton steps per item in
 * turn (a Gauss–Seidel sweep, as the MM algorithm of D. R. Hunter, "MM
 * algorithms for generalized Bradley–Terry models", Annals of Statistics
 * 32(1), 2004, but with the prior's curvature in each step), which
 * increase the log posterior at every step and stop when no score moves by
 * `tolerance`. The uncertainty of a score is the Laplace approximation's
 * standard deviation from the diagonal of the curvature:
 * 1 / sqrt(Σ_j n_ij p_ij (1 − p_ij) + 1 / priorVariance).
 */

export interface PairVote {
  /** Index into the items (solutions) of the one shown left. */
  left: number;
  right: number;
  /** Which one the rater found more natural; `tie` for "Can't tell". */
  choice: 'left' | 'right' | 'tie';
}

export interface BradleyTerryOptions {
  /** Prior variance of a score (default 4: two standard deviations span a win probability of 0.02–0.98 against the average). */
  priorVariance?: number;
  /** Stop when no score moves more than this in a sweep (default 1e-9). */
  tolerance?: number;
  /** Sweeps at most (default 500). */
  maxSweeps?: number;
}

export interface BradleyTerryFit {
  /** θ per item: the log-odds of being preferred to an average item. */
  scores: Float64Array;
  /** Its standard deviation (Laplace approximation). */
  uncertainty: Float64Array;
  /** Comparisons each item took part in. */
  comparisons: Uint32Array;
  sweeps: number;
}

const sigmoid = (x: number) => 1 / (1 + Math.exp(-x));

/** The scores of `items` items from `votes` (deterministic: the same votes in any order give the same fit to the tolerance). */
export function fitBradleyTerry(items: number, votes: readonly PairVote[], options: BradleyTerryOptions = {}): BradleyTerryFit {
  const priorPrecision = 1 / (options.priorVariance ?? 4);
  const tolerance = options.tolerance ?? 1e-9;
  const maxSweeps = options.maxSweeps ?? 500;
  // Per item: its opponents, the comparisons with each and the wins (ties as halves) against each.
  const opponents: Map<number, { n: number; wins: number }>[] = Array.from({ length: items }, () => new Map());
  const comparisons = new Uint32Array(items);
  for (const vote of votes) {
    const { left, right } = vote;
    if (!(left >= 0 && left < items && right >= 0 && right < items) || left === right) throw new RangeError(`a pair vote names items ${left} and ${right} of ${items}`);
    const leftWins = vote.choice === 'left' ? 1 : vote.choice === 'tie' ? 0.5 : 0;
    for (const [self, other, wins] of [
      [left, right, leftWins],
      [right, left, 1 - leftWins],
    ] as const) {
      const entry = opponents[self]!.get(other) ?? { n: 0, wins: 0 };
      entry.n += 1;
      entry.wins += wins;
      opponents[self]!.set(other, entry);
      comparisons[self]! += 1;
    }
  }
  const scores = new Float64Array(items);
  let sweeps = 0;
  for (; sweeps < maxSweeps; sweeps++) {
    let largest = 0;
    for (let i = 0; i < items; i++) {
      let gradient = -scores[i]! * priorPrecision;
      let curvature = priorPrecision;
      for (const [j, { n, wins }] of opponents[i]!) {
        const p = sigmoid(scores[i]! - scores[j]!);
        gradient += wins - n * p;
        curvature += n * p * (1 - p);
      }
      const step = gradient / curvature;
      scores[i]! += step;
      largest = Math.max(largest, Math.abs(step));
    }
    if (largest < tolerance) {
      sweeps++;
      break;
    }
  }
  const uncertainty = new Float64Array(items);
  for (let i = 0; i < items; i++) {
    let curvature = priorPrecision;
    for (const [j, { n }] of opponents[i]!) {
      const p = sigmoid(scores[i]! - scores[j]!);
      curvature += n * p * (1 - p);
    }
    uncertainty[i] = 1 / Math.sqrt(curvature);
  }
  return { scores, uncertainty, comparisons, sweeps };
}
