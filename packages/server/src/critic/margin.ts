import { CriticScorer, decodeClip, framesOf, getBuiltInSkeleton, motionFeatures, parseExperimentConfig, type CriticModel } from '@crowdanim/core/sim';

/**
 * How sure the critic is about a solution: |score - 0.5| in [0, 0.5], from
 * the motion features of its stored clip. Policy `active` asks first about
 * the solutions the critic is least sure of (among equally loaded ones).
 */
export function criticMargin(scorer: CriticScorer, configJson: string, clip: Uint8Array): number {
  const config = parseExperimentConfig(JSON.parse(configJson));
  const skeleton = typeof config.skeleton === 'string' ? getBuiltInSkeleton(config.skeleton) : config.skeleton;
  const features = motionFeatures(framesOf(decodeClip(clip)), skeleton, config.episodeSeconds);
  const margin = Math.abs(scorer.score(features) - 0.5);
  return Number.isFinite(margin) ? Math.min(0.5, margin) : 0;
}

/** A scorer for the newest critic's model JSON, kept while the critic stays the newest. */
export class LatestCriticScorer {
  private cached: { id: number; scorer: CriticScorer } | undefined;

  get(latest: { id: number; model: string } | undefined): CriticScorer | undefined {
    if (!latest) return undefined;
    if (this.cached?.id !== latest.id) this.cached = { id: latest.id, scorer: new CriticScorer(JSON.parse(latest.model) as CriticModel) };
    return this.cached.scorer;
  }
}
