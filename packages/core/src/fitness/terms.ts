/**
 * Fitness terms: pure functions of the statistics an episode accumulates.
 * A fitness is a weighted sum of terms; presets pick the weights, a config can
 * change any of them. Every term is computed for every episode, so a
 * solution's stored terms say how it scored on all of them.
 */

/** What an episode accumulates step by step (see episode/episode.ts). */
export interface EpisodeStats {
  /** Physics steps simulated (fewer than planned when the episode terminated). */
  steps: number;
  /** Simulated time (s). */
  seconds: number;
  /** Whether the pelvis dropped below its threshold and ended the episode. */
  terminated: boolean;
  pelvisStartX: number;
  pelvisEndX: number;
  pelvisStartY: number;
  pelvisMaxY: number;
  /** Sum over steps of cos(pelvis angle relative to spawn). */
  uprightSum: number;
  /** Highest rise of any foot's centre above its spawn height (m). */
  footMaxRise: number;
  /** Sum over steps and joints of (torque / max torque)². */
  effortSum: number;
  /** Steps after which the pelvis was at or above the skeleton's pelvisMinHeight. */
  standingSteps: number;
  /** Physics step (s). */
  dt: number;
  /** The naturalness critic's score of the episode's motion in [0, 1]; 0 when the config carries no critic. */
  naturalness: number;
}

/** A term's value for an episode. */
export type TermFunction = (stats: EpisodeStats) => number;

export interface FitnessTermDefinition {
  readonly id: string;
  readonly unit: string;
  readonly description: string;
  readonly compute: TermFunction;
}

const meanPerStep = (sum: number, stats: EpisodeStats) => (stats.steps === 0 ? 0 : sum / stats.steps);

export const fitnessTerms = {
  distance: {
    id: 'distance',
    unit: 'm',
    description: 'forward (+x) travel of the pelvis centre from spawn to the end of the episode',
    compute: (s) => s.pelvisEndX - s.pelvisStartX,
  },
  uprightness: {
    id: 'uprightness',
    unit: '[-1, 1]',
    description: 'mean over steps of cos(pelvis angle from its spawn orientation): 1 upright, -1 upside down',
    compute: (s) => meanPerStep(s.uprightSum, s),
  },
  footHeight: {
    id: 'footHeight',
    unit: 'm',
    description: 'the highest any foot centre rose above its spawn height',
    compute: (s) => s.footMaxRise,
  },
  energy: {
    id: 'energy',
    unit: '[0, joints]',
    description: 'mean over steps of the sum over joints of (torque / max torque)²; weight it negatively',
    compute: (s) => meanPerStep(s.effortSum, s),
  },
  jumpHeight: {
    id: 'jumpHeight',
    unit: 'm',
    description: 'the highest the pelvis centre rose above its spawn height',
    compute: (s) => s.pelvisMaxY - s.pelvisStartY,
  },
  timeStanding: {
    id: 'timeStanding',
    unit: 's',
    description: 'simulated time with the pelvis at or above the skeleton\'s pelvisMinHeight',
    compute: (s) => s.standingSteps * s.dt,
  },
  naturalness: {
    id: 'naturalness',
    unit: '[0, 1]',
    description: 'the naturalness critic\'s score of the motion (needs fitness.critic, a model trained on the crowd\'s ratings)',
    compute: (s) => s.naturalness,
  },
  fell: {
    id: 'fell',
    unit: '0 or 1',
    description: '1 when the episode ended by a fall (the pelvis dropped below its threshold), else 0; weight it negatively',
    compute: (s) => (s.terminated ? 1 : 0),
  },
} as const satisfies Record<string, FitnessTermDefinition>;

/**
 * The weight the studio's "Naturalness from the crowd", `pnpm batch --critic`
 * and `pnpm crowd:loop` give the naturalness term unless told. The term is
 * the critic's score in [0, 1] beside `distance` in metres, 10-16 m for the
 * default config's walks, and a critic's scores of walkers span about
 * 0.3-0.7, so the weight has to be several metres for the crowd to change
 * the gait much: at 0.5 (the default until 2026-12-17) the final walkers
 * were 0.93-1.65 times as natural to the hidden steady judge over five runs
 * (0.995 in 200 generations), at 4 1.03 times; at 7 1.66-1.72 times while
 * the median walk stayed above 10 m; at 12 twice, but walks shrank below
 * 10 m (docs/crowd-loop.md, 2026-12-17).
 */
export const DEFAULT_NATURALNESS_WEIGHT = 7;

export type FitnessTermId = keyof typeof fitnessTerms;
export const FITNESS_TERM_IDS = Object.keys(fitnessTerms) as FitnessTermId[];
export type FitnessTerms = Record<FitnessTermId, number>;

export function computeTerms(stats: EpisodeStats): FitnessTerms {
  const terms = {} as FitnessTerms;
  for (const id of FITNESS_TERM_IDS) terms[id] = fitnessTerms[id].compute(stats);
  return terms;
}

/** The weighted sum, in the fixed order of FITNESS_TERM_IDS (floating-point addition is not associative). */
export function combineTerms(terms: FitnessTerms, weights: Partial<Record<FitnessTermId, number>>): number {
  let fitness = 0;
  for (const id of FITNESS_TERM_IDS) {
    const w = weights[id];
    if (w !== undefined && w !== 0) fitness += w * terms[id];
  }
  return fitness;
}
