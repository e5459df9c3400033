import { randomInt } from 'node:crypto';
import type { SolutionsRepository } from '../repositories/solutions.js';

export const ASSIGNMENT_POLICIES = ['fewest', 'active'] as const;
export type AssignmentPolicyId = (typeof ASSIGNMENT_POLICIES)[number];

/**
 * Picks the next solution for a rater among those with votes + open leases
 * below the target, never the rater's own, never one the rater rated, never
 * `except` (the solution of the rater's other open task; 0: none).
 */
export type AssignmentPolicy = (solutions: SolutionsRepository, raterId: string, target: number, except: number) => number | undefined;

/** Where the tie-break starts: a random point of the 31-bit shuffle order. */
const from = (): number => randomInt(0, 2 ** 31 - 1);

/**
 * `fewest`: the fewest votes plus open leases first. Ties are broken at
 * random: each solution holds a random key (redrawn at every lease) and the
 * pick is the first key at or after a random point, wrapping around.
 */
const fewest: AssignmentPolicy = (solutions, raterId, target, except) => solutions.pickFewest(raterId, target, from(), except);

/**
 * `active`: spends votes where the class is still open. Solutions whose 95%
 * Wilson interval contains 0.5 come first (fewest votes plus leases first
 * among them); a solution with at least 5 votes whose interval excludes 0.5
 * is settled and gets no more tasks; those with fewer votes whose interval
 * already excludes 0.5 come last.
 */
const active: AssignmentPolicy = (solutions, raterId, target, except) => {
  const start = from();
  return solutions.pickActive(raterId, target, true, start, except) ?? solutions.pickActive(raterId, target, false, start, except);
};

export const assignmentPolicies: Record<AssignmentPolicyId, AssignmentPolicy> = { fewest, active };
