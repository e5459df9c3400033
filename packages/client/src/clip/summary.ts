import { groundHeightAt } from '@crowdanim/core-src/scenario/ground-height.js';
import type { Scene } from './scene';

/** What a clip shows, in numbers: the text alternative of an animation (screen readers, the paused player). */
export interface MotionFacts {
  /** Seconds the clip lasts. */
  seconds: number;
  /** Metres the pelvis travelled along x, first frame to last (negative: backwards). */
  distance: number;
  /** Seconds into the clip when the pelvis first dropped below the skeleton's fall height; null when it never did (or without a skeleton). */
  fellAt: number | null;
}

export function motionFacts(scene: Scene): MotionFacts {
  const { frames, fps } = scene.clip;
  const seconds = frames.length / fps;
  const first = frames[0]?.[scene.pelvis];
  const last = frames[frames.length - 1]?.[scene.pelvis];
  const distance = first && last ? last[0] - first[0] : 0;
  let fellAt: number | null = null;
  const limit = scene.pelvisMinHeight;
  if (limit !== undefined) {
    for (let f = 0; f < frames.length; f++) {
      const pelvis = frames[f]![scene.pelvis];
      if (!pelvis) break;
      const ground = scene.world ? groundHeightAt(scene.world.ground, pelvis[0]) : 0;
      if (pelvis[1] - ground < limit) {
        fellAt = f / fps;
        break;
      }
    }
  }
  return { seconds, distance, fellAt };
}

const metres = (m: number) => `${Math.abs(m).toFixed(1)} m`;
const secs = (s: number) => `${s.toFixed(1)} s`;

/** "In 10.0 s it moves 3.2 m forward and stays upright." / "… moves 1.1 m forward and falls after 4.2 s." */
export function describeMotion(facts: MotionFacts): string {
  const travel = Math.abs(facts.distance) < 0.05 ? 'stays in place' : `moves ${metres(facts.distance)} ${facts.distance > 0 ? 'forward' : 'backward'}`;
  const ending = facts.fellAt === null ? 'stays upright' : `falls after ${secs(facts.fellAt)}`;
  return `In ${secs(facts.seconds)} it ${travel} and ${ending}.`;
}
