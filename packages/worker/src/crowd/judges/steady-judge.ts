/**
 * An alternative hidden judge for `--judge` (experiments only): a crowd that
 * cares about steadiness rather than gait. It likes a pelvis that keeps its
 * height and barely tilts, and dislikes fast limb swings; it ignores
 * direction and leg alternation entirely. The critic is never shown it.
 */
import type { JudgeClip, JudgeSkeleton } from '../default-judge.js';

export function judge(clip: JudgeClip, skeleton: JudgeSkeleton): number {
  const frames = clip.frames;
  if (frames.length < 3) return 0.05;
  const pelvis = Math.max(0, clip.bodyNames.indexOf(skeleton.pelvis));
  const startHeight = frames[0]![pelvis]![1];
  let tilt = 0;
  let sag = 0;
  let swing = 0;
  for (let f = 1; f < frames.length; f++) {
    tilt += Math.abs(frames[f]![pelvis]![2]);
    sag += Math.max(0, startHeight - frames[f]![pelvis]![1]);
    for (let b = 0; b < clip.bodyNames.length; b++) swing += Math.abs(frames[f]![b]![2] - frames[f - 1]![b]![2]) * clip.fps;
  }
  const n = frames.length - 1;
  const z = 3 - 4 * (tilt / n) - 6 * (sag / n) - 0.25 * (swing / (n * clip.bodyNames.length));
  return 1 / (1 + Math.exp(-z));
}
