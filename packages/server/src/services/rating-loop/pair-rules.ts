/**
 * The rules of pair tasks ("which of these two looks more natural?"), once
 * for both engines: when a new task is a pair, which partner a solution
 * gets, what a pair vote changes. Leases, expiry, fetching ahead and
 * release are those of single tasks (rules.ts); a pair's lease counts in
 * `pair_leases` and `pair_load` of both solutions, never in a single
 * task's `load`.
 */
import type { PairChoice } from '@crowdanim/core/api';
import { conflict } from '../../errors.js';
import { uniform } from './rules.js';
import type { TaskRow } from './rows.js';

/**
 * Whether a new task is a pair: a share `pairShare` of the new tasks of a
 * client that can show pairs (the rest are single tasks, which also remain
 * the fallback when no pair is left for the rater).
 */
export const drawsPair = (pairShare: number, pairsAccepted: boolean): boolean => pairsAccepted && pairShare > 0 && (pairShare >= 1 || uniform() < pairShare);

/** A solution as the partner choice sees it. */
export interface PairCandidate {
  id: number;
  parent_id: number | null;
  pair_load: number;
  /** The Bradley–Terry fit's score and standard error; null before its first pair vote. */
  bt_score: number | null;
  bt_sd: number | null;
  /** The newest critic's predicted share of "natural" votes (null without a critic). */
  critic_score: number | null;
}

/** The fit's prior (domain/bradley-terry.ts: variance 4): what an uncompared solution's score is believed to be. */
export const PRIOR_SD = 2;

/** A solution's current belief: its fitted score, else the critic's prediction on the same log-odds scale, with the prior's spread. */
export function belief(c: PairCandidate): { mean: number; variance: number } {
  if (c.bt_score !== null && c.bt_sd !== null) return { mean: c.bt_score, variance: c.bt_sd * c.bt_sd };
  if (c.critic_score !== null) {
    const p = Math.min(0.98, Math.max(0.02, c.critic_score));
    return { mean: Math.log(p / (1 - p)), variance: PRIOR_SD * PRIOR_SD };
  }
  return { mean: 0, variance: PRIOR_SD * PRIOR_SD };
}

/** A parent and its child, or two children of one parent: the same lineage, whose comparison says least about the search. */
export const sameLineage = (a: PairCandidate, b: PairCandidate): boolean =>
  b.parent_id === a.id || a.parent_id === b.id || (a.parent_id !== null && a.parent_id === b.parent_id);

/**
 * How much a comparison of `a` and `b` is expected to teach: p(1 − p),
 * the Fisher information of one Bradley–Terry comparison at the current
 * beliefs (largest for two solutions close in score), times the variance of
 * their difference (largest for uncertain ones), halved within a lineage.
 */
export function pairInformation(a: PairCandidate, b: PairCandidate): number {
  const ba = belief(a);
  const bb = belief(b);
  const p = 1 / (1 + Math.exp(bb.mean - ba.mean));
  return p * (1 - p) * (ba.variance + bb.variance) * (sameLineage(a, b) ? 0.5 : 1);
}

/**
 * The partner of `a` among `candidates` (the same skeleton, eligible, not
 * compared with `a` by this rater): the most informative, ties (within
 * 1%) broken at random so that raters do not all get the same pair.
 */
export function choosePartner(a: PairCandidate, candidates: readonly PairCandidate[]): PairCandidate | undefined {
  let best: PairCandidate | undefined;
  let bestValue = -Infinity;
  for (const c of candidates) {
    if (c.id === a.id) continue;
    const value = pairInformation(a, c) * (1 + 0.01 * uniform());
    if (value > bestValue) {
      best = c;
      bestValue = value;
    }
  }
  return best;
}

/** Left and right in a random order: a side must not give away which solution is which. */
export function placeSides(a: number, b: number): { left: number; right: number } {
  return uniform() < 0.5 ? { left: a, right: b } : { left: b, right: a };
}

/** A single vote on a pair task, or a pair vote on a single task: 409, nothing stored. */
export function assertKind(task: TaskRow, kind: 'single' | 'pair'): void {
  const isPair = task.other_solution_id !== null;
  if (isPair && kind === 'single') {
    throw conflict('wrong_task_kind', `task ${task.id} is a pair task: answer it with { "choice": "left" | "right" | "tie" }, not a value`);
  }
  if (!isPair && kind === 'pair') {
    throw conflict('wrong_task_kind', `task ${task.id} is a single task: answer it with { "value": 0 | 1 }, not a choice`);
  }
}

/** What a pair vote adds to each side's tallies. */
export function pairOutcome(choice: PairChoice): { left: TallyDelta; right: TallyDelta } {
  if (choice === 'left') return { left: { wins: 1, losses: 0, ties: 0 }, right: { wins: 0, losses: 1, ties: 0 } };
  if (choice === 'right') return { left: { wins: 0, losses: 1, ties: 0 }, right: { wins: 1, losses: 0, ties: 0 } };
  return { left: { wins: 0, losses: 0, ties: 1 }, right: { wins: 0, losses: 0, ties: 1 } };
}

export interface TallyDelta {
  wins: 0 | 1;
  losses: 0 | 1;
  ties: 0 | 1;
}

/** How many partners a pick reads (the lowest pair loads of the skeleton): enough choice, a bounded read. */
export const PARTNER_CANDIDATES = 48;
/** How many first solutions a pick tries before it gives up on a pair (each may lack a partner the rater has not seen with it). */
export const FIRST_CANDIDATES = 4;
