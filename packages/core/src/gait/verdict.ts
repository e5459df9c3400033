import type { GaitReport } from './report.js';

/**
 * What "a gait a person would call walking" means here, checked on a gait
 * report: no fall, nothing but the feet on the ground, the pelvis kept up,
 * the legs taking turns, the torso steady. The worker benchmark's
 * `natural_seeds_of_10` (without the torso limits, as its issue states it)
 * and `upright_natural_seeds_of_10` (with them), the demo set's claims and
 * the studio's verdict all use these thresholds.
 */
export const NATURAL_WALK = {
  /** Mean forward speed over the whole motion (m/s): 10 m in a 10 s episode, as the benchmark asks. */
  minSpeed: 1,
  /** The pelvis's mean height over its standing height: below it, a crouch (or a kneel). */
  minPelvisHeight: 0.8,
  /** Left–right alternation (report.alternation) at least this: the phase within 0.3..0.7 of a cycle. Skeletons without mirrored legs are exempt. */
  minAlternation: 0.6,
  /** Seconds any non-foot body may spend on the ground. */
  maxNonFootContactSeconds: 0,
  /** The torso's pitching, as the standard deviation of the pelvis angle (rad, 15°): beyond it the body rocks with every step. */
  maxTiltSpread: 0.26,
  /** The torso's lean, the mean pelvis angle from its spawn orientation (rad, 20°). */
  maxTiltMean: 0.35,
} as const;

/** The fitness presets whose best is meant to walk: the verdict on a natural walk means something for them, not for stand or jump. */
export const WALKING_PRESETS: ReadonlySet<string> = new Set(['natural-walk', 'steady-walk', 'walk']);

export interface NaturalWalkCriteria {
  minSpeed: number;
  minPelvisHeight: number;
  minAlternation: number;
  maxNonFootContactSeconds: number;
  maxTiltSpread: number;
  maxTiltMean: number;
  /** Whether the torso limits apply (default true). */
  torso: boolean;
}

/** Each way the gait misses the criteria, in words; empty when it walks naturally. `fell` is the episode's own verdict when the report cannot tell. */
export function naturalWalkProblems(report: GaitReport, criteria: Partial<NaturalWalkCriteria> = {}, fell = report.fell ?? false): string[] {
  const c = { ...NATURAL_WALK, torso: true, ...criteria };
  const problems: string[] = [];
  if (fell) problems.push('it falls');
  if (report.speed < c.minSpeed) {
    problems.push(`it covers ${report.distance.toFixed(1)} m in ${report.seconds.toFixed(1)} s, slower than ${c.minSpeed} m/s (${(c.minSpeed * report.seconds).toFixed(1)} m)`);
  }
  if (report.nonFootContactSeconds > c.maxNonFootContactSeconds) {
    problems.push(`${report.nonFootContacts.map((t) => `${t.body} (${t.seconds.toFixed(1)} s)`).join(', ')} ${report.nonFootContacts.length === 1 ? 'touches' : 'touch'} the ground`);
  }
  if (report.pelvisHeight.mean < c.minPelvisHeight) problems.push(`it crouches: the pelvis averages ${percent(report.pelvisHeight.mean)} of its standing height`);
  if (c.torso && report.tilt.spread > c.maxTiltSpread) problems.push(`the torso pitches ± ${degrees(report.tilt.spread)} with every step`);
  if (c.torso && Math.abs(report.tilt.mean) > c.maxTiltMean) problems.push(`the torso leans ${degrees(Math.abs(report.tilt.mean))} ${report.tilt.mean < 0 ? 'forward' : 'back'}`);
  if (report.alternation !== null && report.alternation < c.minAlternation) {
    problems.push(`the legs do not take turns (left–right phase ${report.phase!.toFixed(2)} of a cycle)`);
  } else if (report.alternation === null && report.periodS === null && report.speed >= c.minSpeed) {
    problems.push('it has no steady rhythm');
  }
  return problems;
}

const percent = (ratio: number) => `${Math.round(ratio * 100)}%`;
const degrees = (rad: number) => `${Math.round((rad * 180) / Math.PI)}°`;

/** The report in a few plain sentences, for the solution page, the studio and `pnpm batch`. */
export function describeGaitInWords(report: GaitReport): string[] {
  const lines: string[] = [];
  const pace =
    report.speedRatio < 0.5 ? 'a slow pace' : report.speedRatio <= 1.4 ? 'a walking pace' : report.speedRatio <= 2 ? 'a run' : 'a sprint';
  lines.push(
    `It covers ${report.distance.toFixed(1)} m in ${report.seconds.toFixed(1)} s, ${report.speed.toFixed(2)} m/s: ${pace} (${report.speedRatio.toFixed(2)} × the ${report.froudeSpeed.toFixed(2)} m/s natural walking speed of ${report.legLength.toFixed(2)} m legs).`,
  );
  const turns =
    report.alternation === null ? '' : report.alternation >= 0.6 ? ', the legs taking turns' : report.alternation <= 0.4 ? ', the legs moving together' : ', the legs half in step';
  const duty = report.dutyFactor === null ? '' : `; each foot is down ${percent(report.dutyFactor)} of the time`;
  if (report.periodS !== null) {
    lines.push(`${report.cadence.toFixed(1)} steps per second, a cycle every ${report.periodS.toFixed(2)} s${turns}${duty}.`);
  } else if (report.cadence > 0) {
    lines.push(`${report.cadence.toFixed(1)} steps per second without a steady cycle${turns}${duty}.`);
  } else {
    lines.push('No steady rhythm.');
  }
  const tilt = Math.abs(report.tilt.mean);
  lines.push(
    `${tilt < 0.15 && report.tilt.spread < 0.1 ? 'The body stays upright' : report.tilt.spread >= 0.2 ? 'The body pitches' : 'The body leans'}: ${degrees(report.tilt.mean)} on average, ± ${degrees(report.tilt.spread)}; the pelvis at ${percent(report.pelvisHeight.mean)} of its standing height (lowest ${percent(report.pelvisHeight.min)}).`,
  );
  lines.push(
    report.nonFootContacts.length === 0
      ? 'Only the feet touch the ground.'
      : `Besides the feet, ${report.nonFootContacts.map((t) => `${t.body.replace(/_/g, ' ')} (${t.seconds.toFixed(1)} s)`).join(', ')} touched the ground.`,
  );
  if (report.symmetryError !== null) lines.push(`Left and right differ by ${degrees(report.symmetryError)} half a cycle apart.`);
  if (report.costOfTransport !== null) lines.push(`Cost of transport ${report.costOfTransport.toFixed(2)} (joint work per body weight and metre).`);
  return lines;
}
