import { PHYSICS, resolveExperiment, scenarioLabel, type ExperimentConfig, type FitnessTerms } from '@crowdanim/core/schema';
import type { BestScenarios, EpisodeOutcome } from './protocol';

/** What the sentence about the best is made of. */
export interface BestEpisodeFacts {
  /** The fitness preset the run optimises (walk, stand, jump, ...): what the sentence leads with. */
  preset: string;
  /** Forward travel of the pelvis (m); negative is backwards. */
  distance: number;
  /** Time with the pelvis at or above the skeleton's pelvisMinHeight (s). */
  timeStanding: number;
  /** The highest the pelvis rose above its spawn height (m). */
  jumpHeight: number;
  /** How long the episode ran (s). */
  seconds: number;
  /** The episode ended early because the character fell. */
  terminated: boolean;
}

const STEP = PHYSICS.timeStep;

/**
 * The facts of the best's episode: its outcome as the run worker reported
 * it, or, when that is not known (a run kept by an older version), inferred
 * from the terms. The inference is exact for the built-in termination: an
 * episode that ends on a fall counts every step but the last as standing.
 */
export function bestEpisodeFacts(best: { terms: Partial<FitnessTerms> }, outcome: EpisodeOutcome | null, config: ExperimentConfig): BestEpisodeFacts {
  const terms = best.terms;
  const timeStanding = terms.timeStanding ?? Number.NaN;
  const { terminate, steps } = resolveExperiment(config);
  const planned = steps * STEP;
  const inferredFall = terminate && timeStanding < planned - STEP / 2;
  return {
    preset: config.fitness.preset,
    distance: terms.distance ?? Number.NaN,
    timeStanding,
    jumpHeight: terms.jumpHeight ?? Number.NaN,
    seconds: outcome?.seconds ?? (inferredFall ? timeStanding + STEP : planned),
    terminated: outcome?.terminated ?? inferredFall,
  };
}

/** Seconds as people say them: "10 s", "2.5 s"; hundredths below a tenth ("0.02 s"). */
function secondsText(seconds: number): string {
  const tenths = Number(seconds.toFixed(1));
  return `${tenths >= 0.1 ? tenths : Number(seconds.toFixed(2))} s`;
}

/** "12.4 m" (one decimal, as the e2e test reads it); the sign is said in words. */
const metresText = (metres: number): string => `${Math.abs(metres).toFixed(1)} m`;

/** Backwards only when it shows at one decimal: "0.0 m backwards" would say nothing. */
const isBackwards = (distance: number): boolean => Math.abs(distance).toFixed(1) !== '0.0' && distance < 0;

const capitalised = (sentence: string): string => sentence.charAt(0).toUpperCase() + sentence.slice(1);

/**
 * One or two plain sentences about the best's episode, for someone who does
 * not read fitness numbers: how far it walked, whether and when it fell,
 * and for the stand and jump presets how long it stayed up and how high it
 * jumped. "Walked N m" (one decimal) appears exactly when it did not fall.
 */
export function bestSummary(facts: BestEpisodeFacts): string {
  const { preset, distance, timeStanding, jumpHeight, seconds, terminated } = facts;
  if (![distance, timeStanding, seconds].every(Number.isFinite)) return 'The best’s episode gave no valid figures.';
  const backwards = isBackwards(distance);
  const travelled = `${metresText(distance)}${backwards ? ' backwards' : ''}`;
  const jumped = preset === 'jump' && Number.isFinite(jumpHeight) ? `Jumped ${Math.max(0, jumpHeight).toFixed(2)} m high` : undefined;
  // walk and any other preset lead with the distance; stand and jump with staying up.
  const aboutStayingUp = preset === 'stand' || preset === 'jump';

  if (terminated) {
    const fall = `fell after ${secondsText(seconds)}, ${metresText(distance)} ${backwards ? 'behind' : 'from'} the start.`;
    return jumped ? `${jumped}, then ${fall}` : capitalised(fall);
  }
  // Without termination (Terminate on fall: no) the episode runs on after a fall.
  const down = seconds - timeStanding;
  if (down > STEP / 2) {
    if (!aboutStayingUp) return `Moved ${travelled} in ${secondsText(seconds)}, but was down for ${secondsText(down)} of it.`;
    const up = `was up for ${secondsText(timeStanding)} of the ${secondsText(seconds)} and moved ${travelled}.`;
    return jumped ? `${jumped} and ${up}` : capitalised(up);
  }
  if (!aboutStayingUp) return `Walked ${travelled} in ${secondsText(seconds)} without falling.`;
  const stayedUp = `stayed up for the whole ${secondsText(seconds)}. Walked ${travelled}.`;
  return jumped ? `${jumped} and ${stayedUp}` : capitalised(stayedUp);
}

/**
 * One line per scenario of the run's config about the best's episode in it:
 * "stairs up: fitness 1.234, 3.2 m" (", fell after 4.2 s" when it fell), the
 * label core's scenarioLabel makes. Null without scenarios, or while the
 * results known are another genome's than the best's.
 */
export function scenarioLines(config: ExperimentConfig, best: { genome: string } | null, results: BestScenarios | null): string[] | null {
  const scenarios = config.scenarios;
  if (!scenarios || !best || !results || results.genome !== best.genome || results.scenarios.length !== scenarios.length) return null;
  return scenarios.map((scenario, i) => {
    const result = results.scenarios[i]!;
    const distance = result.terms.distance ?? Number.NaN;
    const fell = result.terminated ? `, fell after ${secondsText(result.steps * STEP)}` : '';
    return `${scenarioLabel(scenario)}: fitness ${result.fitness.toFixed(3)}, ${Number.isFinite(distance) ? `${distance.toFixed(1)} m` : 'no distance'}${fell}`;
  });
}
