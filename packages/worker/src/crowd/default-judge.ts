/**
 * The default hidden naturalness function of the simulated crowd: the
 * probability that a simulated rater answers "yes, natural and life-like"
 * to a clip. A stand-in for people, for tests and experiments only; the
 * critic never reads it (it learns from the votes), and any ES module that
 * exports `judge(clip, skeleton) => number` can replace it (--judge FILE).
 *
 * What it likes, each scored in [0, 1] and combined in a logistic:
 *   upright   the pelvis stays near its spawn orientation (mean cos of its angle)
 *   standing  the pelvis ends above the skeleton's pelvisMinHeight
 *   smooth    joint angles change without jerks (low mean |second difference|)
 *   calm      limbs do not flail (low mean angular speed of the non-pelvis bodies)
 *   gait      paired _left/_right joints move in opposition (anti-correlated)
 *   moving    the character gets somewhere (forward pelvis speed, saturating at 1 m/s)
 */
export interface JudgeClip {
  fps: number;
  bodyNames: string[];
  frames: [number, number, number][][];
}
export interface JudgeSkeleton {
  bodies: { name: string }[];
  joints: { name: string; parent: string; child: string }[];
  pelvis: string;
  pelvisMinHeight: number;
}

const clamp01 = (x: number) => (x < 0 ? 0 : x > 1 ? 1 : x);

function pearson(a: number[], b: number[]): number {
  const n = a.length;
  const ma = a.reduce((s, x) => s + x, 0) / n;
  const mb = b.reduce((s, x) => s + x, 0) / n;
  let ab = 0;
  let aa = 0;
  let bb = 0;
  for (let i = 0; i < n; i++) {
    ab += (a[i]! - ma) * (b[i]! - mb);
    aa += (a[i]! - ma) ** 2;
    bb += (b[i]! - mb) ** 2;
  }
  return aa === 0 || bb === 0 ? 0 : ab / Math.sqrt(aa * bb);
}

export function judge(clip: JudgeClip, skeleton: JudgeSkeleton): number {
  const frames = clip.frames;
  if (frames.length < 3) return 0.02;
  const index = new Map(clip.bodyNames.map((name, i) => [name, i]));
  const pelvis = index.get(skeleton.pelvis) ?? 0;
  const seconds = (frames.length - 1) / clip.fps;

  const upright = clamp01((frames.reduce((s, f) => s + Math.cos(f[pelvis]![2]), 0) / frames.length - 0.6) / 0.4);
  const standing = frames.at(-1)![pelvis]![1] >= skeleton.pelvisMinHeight ? 1 : 0;
  const moving = clamp01((frames.at(-1)![pelvis]![0] - frames[0]![pelvis]![0]) / seconds);

  const jointSeries = skeleton.joints.map((j) => frames.map((f) => f[index.get(j.child)!]![2] - f[index.get(j.parent)!]![2]));
  let jerk = 0;
  for (const series of jointSeries) {
    for (let i = 2; i < series.length; i++) jerk += Math.abs(series[i]! - 2 * series[i - 1]! + series[i - 2]!);
  }
  jerk /= Math.max(1, jointSeries.length * (frames.length - 2));
  const smooth = clamp01(1 - jerk / 0.08);

  let spin = 0;
  for (let f = 1; f < frames.length; f++) {
    for (let b = 0; b < clip.bodyNames.length; b++) if (b !== pelvis) spin += Math.abs(frames[f]![b]![2] - frames[f - 1]![b]![2]) * clip.fps;
  }
  spin /= Math.max(1, (frames.length - 1) * (clip.bodyNames.length - 1));
  const calm = clamp01(1 - spin / 6);

  const pairs: number[] = [];
  skeleton.joints.forEach((joint, i) => {
    if (!joint.name.endsWith('_left')) return;
    const j = skeleton.joints.findIndex((o) => o.name === joint.name.replace(/_left$/, '_right'));
    if (j >= 0) pairs.push(pearson(jointSeries[i]!, jointSeries[j]!));
  });
  const gait = pairs.length === 0 ? 0.5 : clamp01((1 - pairs.reduce((s, x) => s + x, 0) / pairs.length) / 2);

  const z = -4.2 + 2.2 * upright + 1.2 * standing + 1.6 * smooth + 1.2 * calm + 1.0 * gait + 0.8 * moving;
  return 1 / (1 + Math.exp(-2 * z));
}
