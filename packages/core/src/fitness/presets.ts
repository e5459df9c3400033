import type { FitnessTermId } from './terms.js';

export interface FitnessPreset {
  readonly weights: Readonly<Partial<Record<FitnessTermId, number>>>;
  /** End the episode when the pelvis drops below the skeleton's pelvisMinHeight. */
  readonly terminate: boolean;
  /** End the episode when a body other than the feet touches the ground (default false). */
  readonly terminateOnContact?: boolean;
  readonly description: string;
}

/** The paper's core actions. */
export const fitnessPresets = {
  walk: {
    weights: { distance: 1 },
    terminate: true,
    description: 'the paper\'s walker criterion: distance to the right, ending the episode when the pelvis drops too low',
  },
  'steady-walk': {
    weights: { distance: 1, timeStanding: 0.1, fell: -1 },
    terminate: true,
    description:
      'walk to the right without falling: distance, plus 0.1 per second standing, minus 1 for a fall (so falling forward pays less than a stable first step; docs/gaits.md)',
  },
  'natural-walk': {
    weights: {
      distance: 1,
      timeStanding: 0.1,
      fell: -5,
      offPace: -10,
      tilt: -30,
      pelvisSpin: -0.3,
      crouch: -5,
      energy: -0.3,
      flight: -5,
      asymmetry: -3,
      nonFootContact: -2,
    },
    terminate: true,
    description:
      'walk to the right as a person would call walking: distance at a walking pace (10 more per metre short of the pace band), minus priors for effort, a leaning or pitching torso, a crouch, both feet in the air, left-right asymmetry and any body but the feet on the ground (docs/gaits.md)',
  },
  stand: {
    weights: { timeStanding: 1, uprightness: 2, energy: -0.2 },
    terminate: true,
    description: 'stay up and upright for as long as possible, with little effort',
  },
  jump: {
    weights: { jumpHeight: 10, uprightness: 1, timeStanding: 0.1 },
    terminate: true,
    description: 'raise the pelvis as high as possible and land upright',
  },
} as const satisfies Record<string, FitnessPreset>;

export type FitnessPresetId = keyof typeof fitnessPresets;
export const FITNESS_PRESET_IDS = Object.keys(fitnessPresets) as FitnessPresetId[];
