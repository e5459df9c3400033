/**
 * A hidden judge for `--judge` (experiments only) that sees a motion the way
 * a point-light display shows it: the limbs' coordination, nothing of the
 * body's posture. It is written from the literature on the perception of
 * biological motion, and its constants are the literature's, not fitted to
 * this project's gaits.
 *
 * - Johansson (1973), "Visual perception of biological motion": a dozen
 *   moving dots are seen as a walking person at once, and only when they move
 *   with the rhythm and the phase relations of a gait; Cutting, Proffitt &
 *   Kozlowski (1978): the limbs' antiphase is the cue that makes it a walk.
 *   So: a steady rhythm (periodicity) and the mirrored limbs half a cycle
 *   apart (antiphase).
 * - Troje (2002), "Decomposing biological motion": walks are described almost
 *   wholly by a fundamental and its second harmonic; motion outside them is
 *   what looks mechanical or erratic. So: the share of each limb's motion in
 *   those two harmonics (harmonic purity).
 * - Alexander (1976, 1984), dynamic similarity: animals of every size walk
 *   with a relative stride length λ / L ≈ 2.3 · Fr^0.3 (Fr = v² / (g L)); a
 *   stride far off that looks like tiptoeing or lunging. So: the stride
 *   against that prediction (stride).
 * - A motion that goes nowhere is not a walk (moving, from 0.3 m/s up to
 *   0.7 m/s): the coordination counts in proportion. Every limb takes part:
 *   one held still adds no rhythm.
 *
 * Lenient: it ignores the torso entirely (a pitching, leaning or crouched
 * body with well-coordinated legs passes), and which bodies touch the ground.
 * The critic is never shown it.
 */
import type { JudgeClip } from '../default-judge.js';

interface RhythmSkeleton {
  bodies: { name: string; position: { x: number; y: number } }[];
  joints: { parent: string; child: string; anchor: { x: number; y: number } }[];
  pelvis: string;
  feet?: string[];
}

const G = 9.81;
const MIN_PERIOD_S = 0.35;
const MAX_PERIOD_S = 2.5;
const clamp01 = (x: number) => (x < 0 ? 0 : x > 1 ? 1 : x);
const mean = (xs: number[]) => (xs.length === 0 ? 0 : xs.reduce((s, x) => s + x, 0) / xs.length);

function centred(series: number[]): number[] {
  const m = mean(series);
  return series.map((x) => x - m);
}

/** Normalised correlation of a with b shifted by `lag` frames. */
function correlationAt(a: number[], b: number[], lag: number): number {
  let ab = 0;
  let aa = 0;
  let bb = 0;
  for (let t = 0; t + lag < a.length; t++) {
    ab += a[t]! * b[t + lag]!;
    aa += a[t]! * a[t]!;
    bb += b[t + lag]! * b[t + lag]!;
  }
  return aa > 0 && bb > 0 ? ab / Math.sqrt(aa * bb) : 0;
}

/** Share of a series' variance in the first two harmonics of `period` frames, over whole periods. */
function harmonicShare(series: number[], period: number): number {
  const cycles = Math.floor(series.length / period);
  if (cycles < 1) return 0;
  const n = cycles * period;
  const x = centred(series.slice(series.length - n));
  const total = x.reduce((s, v) => s + v * v, 0);
  if (total === 0) return 0;
  let explained = 0;
  for (const harmonic of [1, 2]) {
    let c = 0;
    let s = 0;
    for (let t = 0; t < n; t++) {
      const a = (2 * Math.PI * harmonic * t) / period;
      c += x[t]! * Math.cos(a);
      s += x[t]! * Math.sin(a);
    }
    explained += (2 * (c * c + s * s)) / n;
  }
  return clamp01(explained / total);
}

/** Leg length: the mean spawn height of the top joint of each chain from the pelvis down to a foot (the pelvis's height without feet). */
function hipHeight(skeleton: RhythmSkeleton): number {
  const parentJoint = new Map(skeleton.joints.map((j) => [j.child, j]));
  const hips: number[] = [];
  for (const foot of skeleton.feet ?? []) {
    let joint = parentJoint.get(foot);
    let top = joint;
    while (joint) {
      top = joint;
      joint = parentJoint.get(joint.parent);
    }
    if (top && top.parent === skeleton.pelvis) hips.push(top.anchor.y);
  }
  return hips.length > 0 ? mean(hips) : (skeleton.bodies.find((b) => b.name === skeleton.pelvis)?.position.y ?? 1);
}

export function judge(clip: JudgeClip, skeleton: RhythmSkeleton): number {
  const frames = clip.frames;
  const fps = clip.fps;
  if (frames.length < 3 * fps) return 0.05;
  const index = new Map(clip.bodyNames.map((name, i) => [name, i]));
  const pelvis = index.get(skeleton.pelvis) ?? 0;
  // The first second is the start from the spawn pose, not the gait.
  const steady = frames.slice(fps);
  const limbs = clip.bodyNames.map((_, b) => b).filter((b) => b !== pelvis);
  const orientation = (b: number) => centred(steady.map((f) => f[b]![2]));
  const series = limbs.map(orientation);
  const movingLimb = series.map((s) => Math.sqrt(mean(s.map((v) => v * v))) > 0.02);
  const moving = series.filter((_, i) => movingLimb[i]);
  if (moving.length === 0) return 0.05;

  // The period: the lag where the moving limbs' mean autocorrelation peaks.
  let period = 0;
  let best = -1;
  for (let lag = Math.round(MIN_PERIOD_S * fps); lag <= Math.min(Math.round(MAX_PERIOD_S * fps), Math.floor(steady.length / 2)); lag++) {
    const r = mean(moving.map((s) => correlationAt(s, s, lag)));
    if (r > best) {
      best = r;
      period = lag;
    }
  }
  // Every limb takes part in a walk: one held still counts as no rhythm and no harmonics.
  const periodicity = mean(series.map((s, i) => (movingLimb[i] ? Math.max(0, correlationAt(s, s, period)) : 0)));
  const rhythm = clamp01((periodicity - 0.3) / 0.5);
  const purity = period > 0 ? mean(series.map((s, i) => (movingLimb[i] ? harmonicShare(s, period) : 0))) : 0;

  const pairs: [number, number][] = [];
  for (const name of clip.bodyNames) {
    if (!/(^|_)left($|_)/.test(name)) continue;
    const other = index.get(name.replace(/(^|_)left($|_)/, '$1right$2'));
    if (other !== undefined) pairs.push([index.get(name)!, other]);
  }
  const antiphase =
    pairs.length === 0 || period === 0
      ? 0.5
      : mean(
          pairs.map(([l, r]) => {
            const left = orientation(l);
            const right = orientation(r);
            return clamp01((correlationAt(left, right, Math.round(period / 2)) - correlationAt(left, right, 0) + 0.4) / 2);
          }),
        );

  const seconds = (frames.length - 1) / fps;
  const speed = (frames.at(-1)![pelvis]![0] - frames[0]![pelvis]![0]) / seconds;
  const moves = clamp01((speed - 0.3) / 0.4);
  const legLength = hipHeight(skeleton);
  let stride = 0;
  if (period > 0 && speed > 0.05) {
    const froude = (speed * speed) / (G * legLength);
    const predicted = 2.3 * Math.pow(froude, 0.3) * legLength;
    const observed = (speed * period) / fps;
    const error = Math.log(observed / predicted);
    stride = Math.exp(-(error * error) / (2 * 0.35 * 0.35));
  }

  // Coordination counts only in motion: limbs swinging in place are not a walk.
  const coordination = (2.2 * rhythm + 1.8 * purity + 2 * antiphase + 1.2 * stride) / 7.2;
  const z = -4 + 6 * moves * coordination;
  return 1 / (1 + Math.exp(-2 * z));
}
