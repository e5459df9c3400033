import type { DecodedClip } from '../clip/codec.js';
import type { FrameSource } from '../critic/features.js';
import { atan2, cos, sin, sqrt } from '../math/detmath.js';
import { wrapAngle } from '../observation/observation.js';
import { groundHeightAt } from '../scenario/ground-height.js';
import type { Ground, GroundPiece } from '../scenario/terrain.js';
import { bodyOutline } from '../skeleton/outline.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import { bodyPlan } from './body-plan.js';

/**
 * The gait report: what a person sees in a motion, as numbers with units,
 * for any skeleton, from the recorded frames alone (a clip; the episode's
 * own frames). Computed with exact arithmetic and core's deterministic
 * functions, so a clip gives the same report everywhere.
 *
 * Measures of rhythm (cadence, duty factor, period, phase, symmetry) use the
 * steady part: the clip after its first STARTUP_SECONDS (the first step from
 * the spawn pose is not the gait), or the whole clip when it is shorter than
 * three times that. Contacts are read from the geometry: a body touches the
 * ground when the lowest point of its collision outline is within
 * CONTACT_ON metres of the ground under it, and leaves it when that point
 * rises above CONTACT_OFF (hysteresis, so a foot resting on the ground does
 * not flicker).
 */
export const GAIT_REPORT_VERSION = 1;
export const STARTUP_SECONDS = 1;
export const CONTACT_ON = 0.02;
export const CONTACT_OFF = 0.035;
/** A touchdown is a step when the foot rose at least this high (m) since it left the ground; lower lifts are a shuffle, part of the stance. */
export const STEP_CLEARANCE = 0.04;
/** ... and when the foot then stays down at least this long (s): a shorter touch is a stumble or a tap, not a stance. */
export const STEP_STANCE = 0.1;
/** Limbs that turn less than this (standard deviation, rad) carry no rhythm. */
const STILL_LIMB = 0.02;
/** The autocorrelation a period needs to count (below it the motion is aperiodic). */
const MIN_PERIODICITY = 0.3;
const MIN_PERIOD_S = 0.25;
const MAX_PERIOD_S = 3;

export interface GaitReport {
  version: typeof GAIT_REPORT_VERSION;
  /** Length of the motion (s). */
  seconds: number;
  /** Where the steady part starts (s). */
  steadyFrom: number;
  /** Forward (+x) travel of the pelvis centre (m). */
  distance: number;
  /** distance / seconds (m/s). */
  speed: number;
  /** The legs' length (m, gait/body-plan.ts). */
  legLength: number;
  /** The Froude walking speed of those legs (m/s). */
  froudeSpeed: number;
  /** speed / froudeSpeed: about 1 is a comfortable walk, above 1.4 a run. */
  speedRatio: number;
  /** Steps per second, every foot counted, in the steady part: touchdowns after the foot rose STEP_CLEARANCE, followed by STEP_STANCE on the ground (steps/s). */
  cadence: number;
  /** Mean over feet of the share of the steady part each foot is on the ground, 0..1; null without feet. */
  dutyFactor: number | null;
  /** The gait cycle (s): the dominant period of the limbs' orientations; null when the motion has no steady rhythm. */
  periodS: number | null;
  /** The limbs' orientations' autocorrelation at that period, 0..1 (1: every cycle the same). */
  periodicity: number;
  /** Phase of the mirrored feet's steps in cycles, 0..1: 0 in step (hopping), 0.5 alternating (of the limbs' orientations when the feet do not step); null without mirrored bodies, or without steps and a period. */
  phase: number | null;
  /** 1 − 2·|phase − 0.5|: 1 for strict left–right alternation, 0 for legs in step; null when phase is. */
  alternation: number | null;
  /** Root mean square of a left joint's angle minus its mirror's half a period later (rad); null without mirrored joints or a period. */
  symmetryError: number | null;
  /** Pelvis centre height above the ground under it over its standing height: mean and lowest. */
  pelvisHeight: { mean: number; min: number };
  /** The pelvis's angle from its spawn orientation (rad): mean, standard deviation, and mean angular speed (rad/s). */
  tilt: { mean: number; spread: number; angularSpeed: number };
  /** Bodies other than the feet that touched the ground, with for how long (s), longest first. */
  nonFootContacts: { body: string; seconds: number }[];
  /** Sum of nonFootContacts' times (s). */
  nonFootContactSeconds: number;
  /** Mean over the steady part's steps of the foot's highest clearance above the ground in the swing before it (m); null without a step. */
  footClearance: number | null;
  /** Positive joint work over body weight times distance (the episode's `costOfTransport` term); null when the work was not recorded. */
  costOfTransport: number | null;
  /** Whether the episode ended with a fall; null when not known from the clip alone. */
  fell: boolean | null;
}

export interface GaitReportOptions {
  /** The ground the motion met; flat without it. */
  ground?: readonly GroundPiece[];
  /** The episode's fitness terms, when known: `costOfTransport` and `fell` are read from them. */
  terms?: Readonly<Record<string, number>>;
}

/** The gait report of a decoded clip (its ground comes with it). */
export function describeGait(clip: Pick<DecodedClip, 'fps' | 'frames' | 'world'>, spec: SkeletonSpec, options: Omit<GaitReportOptions, 'ground'> = {}): GaitReport {
  const flat: number[] = [];
  for (const frame of clip.frames) for (const pose of frame) flat.push(pose[0], pose[1], pose[2]);
  return describeFrames({ flat, frameCount: clip.frames.length, fps: clip.fps }, spec, { ...options, ground: clip.world?.ground });
}

/** The gait report of frames as an episode records them (frame by frame, body by body: x, y, angle from spawn). */
export function describeFrames(source: FrameSource, spec: SkeletonSpec, options: GaitReportOptions = {}): GaitReport {
  const plan = bodyPlan(spec);
  const { flat, frameCount: n, fps } = source;
  const bodies = spec.bodies.length;
  const at = (f: number, b: number, k: number) => flat[(f * bodies + b) * 3 + k]!;
  // groundHeightAt reads the pieces alone; the kind is only the type's.
  const ground: Ground | undefined = options.ground && options.ground.length > 0 ? { kind: 'flat', pieces: [...options.ground] } : undefined;
  const groundAt = (x: number) => (ground === undefined ? 0 : groundHeightAt(ground, x));
  const pelvis = spec.bodies.findIndex((b) => b.name === spec.pelvis);
  const seconds = n > 1 ? (n - 1) / fps : 0;
  const steadyStart = seconds >= 3 * STARTUP_SECONDS ? Math.round(STARTUP_SECONDS * fps) : 0;
  const steadyFrames = n - steadyStart;
  const steadySeconds = steadyFrames > 1 ? (steadyFrames - 1) / fps : 0;

  const distance = n > 0 ? at(n - 1, pelvis, 0) - at(0, pelvis, 0) : 0;
  const speed = seconds > 0 ? distance / seconds : 0;

  // Pelvis height and tilt.
  let heightSum = 0;
  let heightMin = Infinity;
  let tiltSum = 0;
  let tiltSquares = 0;
  let spin = 0;
  for (let f = 0; f < n; f++) {
    const x = at(f, pelvis, 0);
    const ratio = (at(f, pelvis, 1) - groundAt(x)) / plan.standingHeight;
    heightSum += ratio;
    if (ratio < heightMin) heightMin = ratio;
    const angle = wrapAngle(at(f, pelvis, 2));
    tiltSum += angle;
    tiltSquares += angle * angle;
    if (f > 0) spin += Math.abs(at(f, pelvis, 2) - at(f - 1, pelvis, 2)) * fps;
  }
  const tiltMean = n > 0 ? tiltSum / n : 0;
  const tiltSpread = n > 0 ? sqrt(Math.max(0, tiltSquares / n - tiltMean * tiltMean)) : 0;

  // Contacts, body by body, frame by frame (with hysteresis).
  const outlines = spec.bodies.map((b) => bodyOutline(b));
  const clearance = (f: number, b: number) => {
    const theta = spec.bodies[b]!.angle + at(f, b, 2);
    const c = cos(theta);
    const s = sin(theta);
    const x = at(f, b, 0);
    const y = at(f, b, 1);
    let lowest = Infinity;
    for (const [px, py] of outlines[b]!) {
      const wx = x + c * px - s * py;
      const gap = y + s * px + c * py - groundAt(wx);
      if (gap < lowest) lowest = gap;
    }
    return lowest;
  };
  const contact = (b: number): { touching: boolean[]; gaps: number[] } => {
    const touching: boolean[] = [];
    const gaps: number[] = [];
    let on = false;
    for (let f = 0; f < n; f++) {
      const gap = clearance(f, b);
      on = on ? gap <= CONTACT_OFF : gap <= CONTACT_ON;
      touching.push(on);
      gaps.push(gap);
    }
    return { touching, gaps };
  };

  const nonFootContacts: { body: string; seconds: number }[] = [];
  for (const b of plan.nonFeet) {
    const frames = contact(b).touching.filter(Boolean).length;
    if (frames > 0) nonFootContacts.push({ body: spec.bodies[b]!.name, seconds: frames / fps });
  }
  nonFootContacts.sort((a, b) => b.seconds - a.seconds || (a.body < b.body ? -1 : 1));

  const footIndices = spec.feet.map((name) => spec.bodies.findIndex((b) => b.name === name));
  let steps = 0;
  let dutySum = 0;
  let swingHeights = 0;
  /** Frames of each foot's steps in the steady part. */
  const footfalls = new Map<number, number[]>();
  for (const foot of footIndices) {
    const falls: number[] = [];
    footfalls.set(foot, falls);
    const { touching, gaps } = contact(foot);
    let down = 0;
    // The highest the foot has been since it last left the ground (from spawn: a foot that starts in the air).
    let swingPeak = -Infinity;
    const minStance = Math.max(1, Math.round(STEP_STANCE * fps));
    for (let f = 0; f < n; f++) {
      if (f >= steadyStart && touching[f]) down++;
      if (!touching[f]) {
        if (f > 0 && touching[f - 1]) swingPeak = -Infinity;
        if (gaps[f]! > swingPeak) swingPeak = gaps[f]!;
      } else if (f > 0 && !touching[f - 1] && f >= steadyStart && swingPeak >= STEP_CLEARANCE) {
        let stance = 0;
        while (f + stance < n && touching[f + stance]) stance++;
        if (stance >= minStance || f + stance === n) {
          steps++;
          falls.push(f);
          swingHeights += swingPeak;
        }
      }
    }
    dutySum += steadyFrames > 0 ? down / steadyFrames : 0;
  }

  // Rhythm: the period of the limbs' orientations (every body but the pelvis) in the steady part; a
  // pitching torso repeats every step, the legs every stride, and the stride is the gait's cycle.
  const orientation = (b: number) => {
    const series = new Float64Array(steadyFrames);
    for (let f = 0; f < steadyFrames; f++) series[f] = at(steadyStart + f, b, 2);
    return centre(series);
  };
  const limbs = spec.bodies.flatMap((_, b) => (b === pelvis ? [] : [orientation(b)]));
  const { period, periodicity } = dominantPeriod(
    limbs.filter((series) => rms(series) >= STILL_LIMB),
    fps,
  );
  const jointSeries = spec.joints.map((joint) => {
    const child = spec.bodies.findIndex((b) => b.name === joint.child);
    const parent = spec.bodies.findIndex((b) => b.name === joint.parent);
    const series = new Float64Array(steadyFrames);
    for (let f = 0; f < steadyFrames; f++) series[f] = at(steadyStart + f, child, 2) - at(steadyStart + f, parent, 2);
    return series;
  });

  // Phase, as in Hildebrand's gait diagrams: when the right foot lands, as a share of the left foot's
  // stride (0.5 a walk or trot, near 0 a hop or bound), for every mirrored pair of feet that both step;
  // for mirrored limbs without stepping feet, the lag at which their orientations match best. A pitching
  // torso moves both hip angles together, so orientations rather than joint angles.
  let phase: number | null = null;
  let symmetryError: number | null = null;
  if (plan.bodyPairs.length > 0) {
    let cx = 0;
    let cy = 0;
    const add = (turn: number, weight: number) => {
      cx += weight * cos(2 * Math.PI * turn);
      cy += weight * sin(2 * Math.PI * turn);
    };
    const stepping = plan.bodyPairs.filter(([l, r]) => (footfalls.get(l)?.length ?? 0) >= 2 && (footfalls.get(r)?.length ?? 0) >= 2);
    if (stepping.length > 0) {
      for (const [l, r] of stepping) for (const turn of footfallPhases(footfalls.get(l)!, footfalls.get(r)!)) add(turn, 1);
    } else if (period !== undefined) {
      for (const [l, r] of plan.bodyPairs) {
        const left = orientation(l);
        const right = orientation(r);
        add(bestLag(left, right, period) / period, rms(left) + rms(right));
      }
    }
    if (cx !== 0 || cy !== 0) {
      const turn = atan2(cy, cx) / (2 * Math.PI);
      phase = turn < 0 ? turn + 1 : turn;
      if (phase >= 1) phase -= 1;
    }
  }
  if (period !== undefined && plan.jointPairs.length > 0) {
    const half = Math.round(period / 2);
    let squares = 0;
    let count = 0;
    for (const [l, r] of plan.jointPairs) {
      for (let t = 0; t + half < steadyFrames; t++) {
        const d = jointSeries[l]![t]! - jointSeries[r]![t + half]!;
        squares += d * d;
        count++;
      }
    }
    symmetryError = count > 0 ? sqrt(squares / count) : null;
  }

  const terms = options.terms;
  const cot = terms?.costOfTransport;
  return {
    version: GAIT_REPORT_VERSION,
    seconds,
    steadyFrom: steadyStart / fps,
    distance,
    speed,
    legLength: plan.legLength,
    froudeSpeed: plan.froudeSpeed,
    speedRatio: plan.froudeSpeed > 0 ? speed / plan.froudeSpeed : 0,
    cadence: steadySeconds > 0 ? steps / steadySeconds : 0,
    dutyFactor: footIndices.length > 0 ? dutySum / footIndices.length : null,
    periodS: period === undefined ? null : period / fps,
    periodicity,
    phase,
    alternation: phase === null ? null : 1 - 2 * Math.abs(phase - 0.5),
    symmetryError,
    pelvisHeight: { mean: n > 0 ? heightSum / n : 0, min: n > 0 ? heightMin : 0 },
    tilt: { mean: tiltMean, spread: tiltSpread, angularSpeed: n > 1 ? spin / (n - 1) : 0 },
    nonFootContacts,
    nonFootContactSeconds: nonFootContacts.reduce((s, c) => s + c.seconds, 0),
    footClearance: steps > 0 ? swingHeights / steps : null,
    costOfTransport: cot === undefined ? null : cot,
    fell: terms?.fell === undefined ? null : terms.fell > 0,
  };
}

function centre(series: Float64Array): Float64Array {
  let sum = 0;
  for (let i = 0; i < series.length; i++) sum += series[i]!;
  const mean = series.length > 0 ? sum / series.length : 0;
  return series.map((v) => v - mean);
}

function rms(series: Float64Array): number {
  let squares = 0;
  for (let i = 0; i < series.length; i++) squares += series[i]! * series[i]!;
  return series.length > 0 ? sqrt(squares / series.length) : 0;
}

/**
 * The lag (frames) at which the joints' summed, normalised autocorrelation
 * peaks: the smallest local maximum within 70% of the highest, so that a
 * period is not mistaken for twice itself. undefined when no lag reaches
 * MIN_PERIODICITY or the steady part is shorter than two periods.
 */
export function dominantPeriod(series: readonly Float64Array[], fps: number): { period: number | undefined; periodicity: number } {
  if (series.length === 0) return { period: undefined, periodicity: 0 };
  const n = series[0]!.length;
  const minLag = Math.max(2, Math.round(MIN_PERIOD_S * fps));
  const maxLag = Math.min(Math.round(MAX_PERIOD_S * fps), Math.floor(n / 2));
  if (maxLag <= minLag) return { period: undefined, periodicity: 0 };
  const r = new Float64Array(maxLag + 2);
  for (let k = minLag - 1; k <= maxLag + 1 && k < n; k++) {
    let product = 0;
    let a2 = 0;
    let b2 = 0;
    for (const x of series) {
      for (let t = 0; t + k < n; t++) {
        product += x[t]! * x[t + k]!;
        a2 += x[t]! * x[t]!;
        b2 += x[t + k]! * x[t + k]!;
      }
    }
    r[k] = a2 > 0 && b2 > 0 ? product / sqrt(a2 * b2) : 0;
  }
  let highest = -Infinity;
  for (let k = minLag; k <= maxLag; k++) if (r[k]! > highest) highest = r[k]!;
  if (highest < MIN_PERIODICITY) return { period: undefined, periodicity: Math.max(0, highest) };
  for (let k = minLag; k <= maxLag; k++) {
    const peak = r[k]! >= r[k - 1]! && r[k]! >= r[k + 1]!;
    if (peak && r[k]! >= 0.7 * highest) return { period: k, periodicity: Math.min(1, r[k]!) };
  }
  return { period: undefined, periodicity: Math.max(0, highest) };
}

/** For each left stride (one touchdown to the next), when the right foot first lands within it, as a share of the stride. */
function footfallPhases(left: readonly number[], right: readonly number[]): number[] {
  const phases: number[] = [];
  let r = 0;
  for (let i = 0; i + 1 < left.length; i++) {
    const start = left[i]!;
    const end = left[i + 1]!;
    while (r < right.length && right[r]! < start) r++;
    if (r < right.length && right[r]! < end) phases.push((right[r]! - start) / (end - start));
  }
  return phases;
}

/** The lag in [0, period) at which `right` best matches `left` shifted (cross-correlation). */
function bestLag(left: Float64Array, right: Float64Array, period: number): number {
  let best = 0;
  let bestValue = -Infinity;
  for (let k = 0; k < period; k++) {
    let sum = 0;
    let count = 0;
    for (let t = 0; t + k < left.length; t++) {
      sum += left[t]! * right[t + k]!;
      count++;
    }
    const value = count > 0 ? sum / count : 0;
    if (value > bestValue) {
      bestValue = value;
      best = k;
    }
  }
  return best;
}
