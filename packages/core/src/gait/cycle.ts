import { CYCLE_VARIANTS, NO_CYCLE_REASONS, type CycleVariant } from '../api/enums.js';
import type { DecodedClip } from '../clip/codec.js';
import { sqrt } from '../math/detmath.js';
import { wrapAngle } from '../observation/observation.js';
import { groundHeightAt } from '../scenario/ground-height.js';
import type { Ground } from '../scenario/terrain.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import { bodyPlan } from './body-plan.js';
import { dominantPeriod, STARTUP_SECONDS } from './report.js';

/**
 * The gait's cycle: the window of whole gait periods in a clip whose last
 * pose best matches its first, so that it loops. The period comes from the
 * joint angles' autocorrelation (the gait report's dominantPeriod), the
 * window is searched after the start-up transient (STARTUP_SECONDS, the
 * report's steady part), and the seam is measured on what a viewer sees
 * jump when the loop wraps: joint angles and the pelvis's angle (rad), joint
 * speeds (rad/s), the pelvis's height above the ground under it (m).
 *
 * A clip without a steady cycle (a fall, a stand, a hop that stops) gets
 * `found: false` with a reason, never a bad loop. Everything is computed
 * with exact arithmetic and core's deterministic functions, so a clip gives
 * the same cycle everywhere.
 */
export const CYCLE_VERSION = 1;

export interface FindCycleOptions {
  /** Seconds skipped at the start: the first steps from the spawn pose are not the gait (s, default STARTUP_SECONDS = 1). */
  startupS?: number;
  /** The most periods a window may hold (default 4): more periods give the search more seams to choose from, fewer a shorter loop. */
  maxPeriods?: number;
  /** How far a window's length may differ from a whole number of estimated periods (frames, default 2): the period is estimated to the frame, the true one falls between. */
  slackFrames?: number;
  /** Joints whose angle varies less than this (standard deviation, rad, default 0.02) are still; a clip whose joints are all still stands. */
  stillRad?: number;
  /** The autocorrelation of the joint angles at the period that a steady cycle needs, 0..1 (default 0.4): below it the motion changes from cycle to cycle (flailing). A walker on stairs reaches 0.45, on flat ground 0.8 to 1. */
  minPeriodicity?: number;
  /** The pelvis's mean forward speed after the start-up that a gait needs (m/s, default 0.1): slower, the motion stands, bobs in place or stops (a hop that stops); 0 lets a motion in place have a cycle. */
  minSpeedMS?: number;
  /** The largest unblended seam error in the joint and pelvis angles that still counts as a loop (rad, default 0.15); above it: no cycle. */
  maxSeamErrorRad?: number;
  /** The scales that weigh the seam's parts against each other in the search: a seam costs angle/angleRad + speed/speedRadS + height/heightM (defaults 0.05 rad, 1 rad/s, 0.02 m). */
  seamScale?: { angleRad?: number; speedRadS?: number; heightM?: number };
  /** Whether the episode ended with a fall (the episode's `fell` term); when absent, a pelvis that ends below half its standing height fell. */
  fell?: boolean;
}

/**
 * Why a clip has no cycle: `too_short` (less than two periods after the
 * start-up), `fell`, `still` (no joint moves), `stands` (the pelvis does not
 * travel: a stand, a bob in place, a hop that stops), `aperiodic` (no period,
 * or one that repeats too loosely), `seam` (no window's ends match well
 * enough to loop).
 */
export { NO_CYCLE_REASONS };
export type NoCycleReason = (typeof NO_CYCLE_REASONS)[number];

/** The seam's errors between the window's first and last pose. */
export interface SeamErrors {
  /** Largest difference of a joint angle or the pelvis's angle (rad). */
  seamErrorRad: number;
  /** Largest difference of a joint's angular speed (rad/s). */
  seamSpeedErrorRadS: number;
  /** Difference of the pelvis centre's height above the ground under it (m). */
  seamHeightErrorM: number;
}

export interface CycleFound extends SeamErrors {
  version: typeof CYCLE_VERSION;
  found: true;
  /** The gait period (s): the window's length over its number of periods. */
  periodS: number;
  /** Periods in the window. */
  periods: number;
  /** Forward travel of the pelvis per period (m). */
  strideM: number;
  /** First frame of the window. */
  startFrame: number;
  /** Last frame of the window: its pose is the first's (shifted by the travel); a loop plays startFrame..endFrame − 1 and wraps. */
  endFrame: number;
  fps: number;
  /** Pelvis travel from startFrame to endFrame (m): x forward, y up (stairs, slopes). */
  travel: { x: number; y: number };
  /** The joint angles' autocorrelation at the period, 0..1. */
  periodicity: number;
}

export interface CycleNotFound {
  version: typeof CYCLE_VERSION;
  found: false;
  reason: NoCycleReason;
  /** The reason in words, with the figures that decided it. */
  message: string;
  fps: number;
}

export type GaitCycle = CycleFound | CycleNotFound;

const DEFAULTS = {
  startupS: STARTUP_SECONDS,
  maxPeriods: 4,
  slackFrames: 2,
  stillRad: 0.02,
  minPeriodicity: 0.4,
  minSpeedMS: 0.1,
  maxSeamErrorRad: 0.15,
  seamScale: { angleRad: 0.05, speedRadS: 1, heightM: 0.02 },
} as const;

type ClipLike = Pick<DecodedClip, 'fps' | 'frames' | 'world'>;

/** The per-frame series the cycle is read from. */
interface Series {
  /** angles[a][f]: the joints' angles (child minus parent), then the pelvis's own angle, rad. */
  angles: Float64Array[];
  /** speeds[j][f]: the joints' angular speeds (central differences), rad/s. */
  speeds: Float64Array[];
  /** Pelvis centre height above the ground under it (m). */
  height: Float64Array;
  pelvisX: Float64Array;
  pelvisY: Float64Array;
}

function seriesOf(clip: ClipLike, spec: SkeletonSpec): Series {
  const n = clip.frames.length;
  const index = (name: string) => spec.bodies.findIndex((b) => b.name === name);
  const pelvis = index(spec.pelvis);
  const ground: Ground | undefined = clip.world && clip.world.ground.length > 0 ? { kind: 'flat', pieces: [...clip.world.ground] } : undefined;
  const angles: Float64Array[] = [];
  for (const joint of spec.joints) {
    const child = index(joint.child);
    const parent = index(joint.parent);
    const series = new Float64Array(n);
    // Unwrapped: a joint never turns a full circle, but the difference of two recorded angles may cross ±π.
    for (let f = 0; f < n; f++) series[f] = wrapAngle(clip.frames[f]![child]![2] - clip.frames[f]![parent]![2]);
    angles.push(series);
  }
  const pelvisAngle = new Float64Array(n);
  const height = new Float64Array(n);
  const pelvisX = new Float64Array(n);
  const pelvisY = new Float64Array(n);
  for (let f = 0; f < n; f++) {
    const [x, y, angle] = clip.frames[f]![pelvis]!;
    pelvisAngle[f] = angle;
    pelvisX[f] = x;
    pelvisY[f] = y;
    height[f] = y - (ground === undefined ? 0 : groundHeightAt(ground, x));
  }
  angles.push(pelvisAngle);
  const speeds = angles.slice(0, spec.joints.length).map((a) => {
    const s = new Float64Array(n);
    for (let f = 1; f + 1 < n; f++) s[f] = ((a[f + 1]! - a[f - 1]!) * clip.fps) / 2;
    return s;
  });
  return { angles, speeds, height, pelvisX, pelvisY };
}

function seam(series: Series, a: number, b: number): SeamErrors {
  let angle = 0;
  for (const s of series.angles) angle = Math.max(angle, Math.abs(wrapAngle(s[b]! - s[a]!)));
  let speed = 0;
  for (const s of series.speeds) speed = Math.max(speed, Math.abs(s[b]! - s[a]!));
  return { seamErrorRad: angle, seamSpeedErrorRadS: speed, seamHeightErrorM: Math.abs(series.height[b]! - series.height[a]!) };
}

function spread(series: Float64Array, from: number): number {
  let sum = 0;
  let squares = 0;
  const count = series.length - from;
  for (let f = from; f < series.length; f++) sum += series[f]!;
  const mean = count > 0 ? sum / count : 0;
  for (let f = from; f < series.length; f++) squares += (series[f]! - mean) * (series[f]! - mean);
  return count > 0 ? sqrt(squares / count) : 0;
}

/** The gait's cycle in a clip, or why it has none (see CYCLE_VERSION's comment). */
export function findCycle(clip: ClipLike, spec: SkeletonSpec, options: FindCycleOptions = {}): GaitCycle {
  const o = { ...DEFAULTS, ...options, seamScale: { ...DEFAULTS.seamScale, ...options.seamScale } };
  const fps = clip.fps;
  const n = clip.frames.length;
  const none = (reason: NoCycleReason, message: string): CycleNotFound => ({ version: CYCLE_VERSION, found: false, reason, message, fps });
  const series = seriesOf(clip, spec);
  const plan = bodyPlan(spec);

  const fell = options.fell ?? (n > 0 && series.height[n - 1]! < 0.5 * plan.standingHeight);
  if (fell) return none('fell', `it falls after ${((n - 1) / fps).toFixed(1)} s: a fall does not repeat`);
  const start = Math.max(1, Math.round(o.startupS * fps));
  // Two periods of the shortest the report accepts (0.25 s), and a frame either side for the speeds.
  if (n - start < Math.round(0.5 * fps) + 2) return none('too_short', `the clip has ${((n - start) / fps).toFixed(1)} s after its first ${o.startupS} s, too little for two periods`);

  const steadySeconds = (n - 1 - start) / fps;
  const speed = (series.pelvisX[n - 1]! - series.pelvisX[start]!) / steadySeconds;
  if (speed < o.minSpeedMS) {
    return none('stands', `the pelvis moves ${(speed * steadySeconds).toFixed(2)} m forward in the ${steadySeconds.toFixed(1)} s after the first ${o.startupS} s (${speed.toFixed(2)} m/s, a gait needs ${o.minSpeedMS}): it stands or stays in place`);
  }
  const joints = series.angles.slice(0, spec.joints.length);
  const moving = joints.filter((s) => spread(s, start) >= o.stillRad);
  if (moving.length === 0) return none('still', `no joint moves more than ${o.stillRad} rad after the first ${o.startupS} s: it stands`);
  const centred = moving.map((s) => {
    const part = s.slice(start);
    let sum = 0;
    for (let f = 0; f < part.length; f++) sum += part[f]!;
    const mean = sum / part.length;
    return part.map((v) => v - mean);
  });
  const { period, periodicity } = dominantPeriod(centred, fps);
  if (period === undefined || periodicity < o.minPeriodicity) {
    const why = period === undefined ? 'have no period between 0.25 and 3 s' : `repeat every ${(period / fps).toFixed(2)} s with an autocorrelation of only ${periodicity.toFixed(2)} (a steady cycle needs ${o.minPeriodicity})`;
    return none('aperiodic', `the joint angles ${why}: the motion changes from one cycle to the next`);
  }

  // Every window of about k whole periods after the transient, with a frame either side for the speeds.
  const scale = o.seamScale;
  let best: { a: number; b: number; k: number; cost: number; errors: SeamErrors } | undefined;
  for (let k = 1; k <= o.maxPeriods; k++) {
    for (let d = -o.slackFrames; d <= o.slackFrames; d++) {
      const length = k * period + d;
      if (length < 2) continue;
      for (let a = start; a + length <= n - 2; a++) {
        const errors = seam(series, a, a + length);
        const cost = errors.seamErrorRad / scale.angleRad + errors.seamSpeedErrorRadS / scale.speedRadS + errors.seamHeightErrorM / scale.heightM;
        // Ties go to the earlier, shorter window (the loop the search met first).
        if (best === undefined || cost < best.cost) best = { a, b: a + length, k, cost, errors };
      }
    }
  }
  if (best === undefined) return none('too_short', `the clip has ${((n - start) / fps).toFixed(1)} s after its first ${o.startupS} s, less than one period of ${(period / fps).toFixed(2)} s`);
  if (best.errors.seamErrorRad > o.maxSeamErrorRad) {
    return none('seam', `the best window's first and last pose differ by ${best.errors.seamErrorRad.toFixed(3)} rad (at most ${o.maxSeamErrorRad} makes a loop)`);
  }
  const travelX = series.pelvisX[best.b]! - series.pelvisX[best.a]!;
  return {
    version: CYCLE_VERSION,
    found: true,
    periodS: (best.b - best.a) / best.k / fps,
    periods: best.k,
    strideM: travelX / best.k,
    startFrame: best.a,
    endFrame: best.b,
    fps,
    travel: { x: travelX, y: series.pelvisY[best.b]! - series.pelvisY[best.a]! },
    periodicity,
    ...best.errors,
  };
}

/**
 * Which part of a clip an export carries: `whole` (the clip as recorded),
 * `root` (the cycle with its root motion: the pelvis travels, and the last
 * pose is the first shifted by the cycle's travel) or `inplace` (the cycle
 * with the forward travel removed, for engines that move the character
 * themselves).
 */
export { CYCLE_VARIANTS, type CycleVariant };

/**
 * The cycle's frames as a clip of its own: startFrame..endFrame, both ends
 * included, so that a player or an engine that loops from the last key to
 * the first meets the same pose (shifted by the travel for `root`).
 * `inplace` subtracts the pelvis's mean forward velocity over the window
 * from every body's x (its sway within the cycle stays, its first and last
 * x become equal) and drops the world, since the ground does not move with
 * the character; `root` keeps the world.
 */
export function cycleClip<C extends ClipLike>(clip: C, cycle: CycleFound, variant: Exclude<CycleVariant, 'whole'>): C {
  if (cycle.endFrame >= clip.frames.length || cycle.startFrame < 0 || cycle.endFrame <= cycle.startFrame) {
    throw new RangeError(`cycleClip: the cycle's frames ${cycle.startFrame}..${cycle.endFrame} are not in the clip's ${clip.frames.length}`);
  }
  const length = cycle.endFrame - cycle.startFrame;
  const frames = clip.frames.slice(cycle.startFrame, cycle.endFrame + 1).map((frame, t) => {
    if (variant === 'root') return frame.map((pose) => [pose[0], pose[1], pose[2]] as [number, number, number]);
    const shift = (cycle.travel.x * t) / length;
    return frame.map((pose) => [pose[0] - shift, pose[1], pose[2]] as [number, number, number]);
  });
  if (variant === 'root') return { ...clip, frames };
  const { world: _ground, ...rest } = clip;
  return { ...rest, frames } as C;
}
