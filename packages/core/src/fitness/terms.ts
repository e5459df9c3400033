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
  /** Sum over steps of the squared pelvis angle from its spawn orientation, wrapped to [-π, π] (rad²). */
  tiltSquares: number;
  /** Sum over steps of the squared pelvis angular velocity ((rad/s)²). */
  spinSquares: number;
  /** Sum over steps of max(0, 1 − pelvis height above the ground / its standing height). */
  crouchSum: number;
  /** Steps after which a body other than the feet touched the ground. */
  nonFootContactSteps: number;
  /** Positive mechanical work of the joints: the sum over steps and joints of max(0, torque × joint speed) × dt (J). */
  positiveWork: number;
  /** Sum over steps of the mean squared difference between the controller's answer to the mirrored state and its mirrored action; 0 unless the asymmetry term is weighed. */
  asymmetrySum: number;
  /** Steps after which no foot touched the ground (a skeleton without feet never counts one). */
  flightSteps: number;
  /** The episode's planned length (s), whether or not it ended early. */
  plannedSeconds: number;
  /** The skeleton's Froude walking speed (m/s, gait/body-plan.ts). */
  froudeSpeed: number;
  /** The character's weight, mass × g (N). */
  weight: number;
}

/**
 * The pace band of the `offPace` term, as multiples of the Froude walking
 * speed: a comfortable walk is near 1 (Froude number 0.25); below 0.7 is a
 * dawdle, above 1.2 a walk turns into a jog (people break into a run near
 * 1.4, Froude number 0.5).
 */
export const PACE_BAND = { low: 0.7, high: 1.2 } as const;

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
    description:
      '1 when the episode ended early: the pelvis dropped below its threshold, or (with terminateOnContact) a body other than the feet touched the ground; else 0; weight it negatively',
    compute: (s) => (s.terminated ? 1 : 0),
  },
  tilt: {
    id: 'tilt',
    unit: 'rad²',
    description: 'torso stabilisation: the mean over steps of the squared pelvis angle from its spawn orientation; weight it negatively',
    compute: (s) => meanPerStep(s.tiltSquares, s),
  },
  pelvisSpin: {
    id: 'pelvisSpin',
    unit: '(rad/s)²',
    description: 'torso stabilisation: the mean over steps of the squared pelvis angular velocity (a torso that pitches every step); weight it negatively',
    compute: (s) => meanPerStep(s.spinSquares, s),
  },
  crouch: {
    id: 'crouch',
    unit: '[0, 1]',
    description: 'the mean over steps of how far the pelvis is below its standing height, as a share of it (0 standing tall, 0.5 at half height); weight it negatively',
    compute: (s) => meanPerStep(s.crouchSum, s),
  },
  nonFootContact: {
    id: 'nonFootContact',
    unit: 's',
    description: 'time with a body other than the feet (a knee, a shin of a footed leg, the torso, a tail) on the ground; weight it negatively, or end the episode on it with fitness.terminateOnContact',
    compute: (s) => s.nonFootContactSteps * s.dt,
  },
  costOfTransport: {
    id: 'costOfTransport',
    unit: '1',
    description: 'positive joint work over body weight times distance (distance counted as at least 1 m): the effort a metre costs, whatever the size; weight it negatively',
    compute: (s) => s.positiveWork / (s.weight * Math.max(1, s.pelvisEndX - s.pelvisStartX)),
  },
  offPace: {
    id: 'offPace',
    unit: 'm',
    description: `metres outside the pace band: short of ${PACE_BAND.low} or beyond ${PACE_BAND.high} times the Froude walking speed over the planned episode (an early end counts as standing still after it); weight it negatively`,
    compute: (s) => {
      const distance = s.pelvisEndX - s.pelvisStartX;
      const low = PACE_BAND.low * s.froudeSpeed * s.plannedSeconds;
      const high = PACE_BAND.high * s.froudeSpeed * s.plannedSeconds;
      return distance < low ? low - distance : distance > high ? distance - high : 0;
    },
  },
  flight: {
    id: 'flight',
    unit: 's',
    description: 'time with every foot off the ground: walking always keeps a foot down, hopping and running do not; weight it negatively',
    compute: (s) => s.flightSteps * s.dt,
  },
  asymmetry: {
    id: 'asymmetry',
    unit: '[0, 4]',
    description:
      'left–right symmetry of the controller: the mean over steps and joints of the squared difference between its answer to the mirrored state and its mirrored action (Yu, Turk & Liu 2018); computed only when weighed (a second network pass per step), else 0; weight it negatively',
    compute: (s) => meanPerStep(s.asymmetrySum, s),
  },
} as const satisfies Record<string, FitnessTermDefinition>;

/**
 * The weight the studio's "Naturalness from the crowd", `pnpm batch --critic`
 * and `pnpm crowd:loop` give the naturalness term unless told. The term is
 * the critic's score in [0, 1] beside `distance` in metres, 10-16 m for the
 * default config's walks, and a critic's scores of walkers span about
 * 0.3-0.7, so the weight has to be several metres for the crowd to change
 * the gait much: at 0.5 the final walkers were 0.93-1.65 times as natural
 * to the hidden steady judge over five runs (0.995 in 200 generations), at
 * 4 1.03 times; at 7 1.66-1.72 times while the median walk stayed above
 * 10 m; at 12 twice, but walks shrank below 10 m (docs/crowd-loop.md).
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
