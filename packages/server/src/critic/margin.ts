import {
  CriticScorer,
  decodeClip,
  framesOf,
  motionFeatures,
  parseExperimentConfig,
  skeletonSpecOf,
  type CriticModel,
  type ExperimentConfig,
} from '@crowdanim/core/sim';

/** A stored solution's config (JSON, as in solution_payloads), parsed. */
export const storedConfig = (configJson: string): ExperimentConfig => parseExperimentConfig(JSON.parse(configJson));

/** The critic's motion features of a solution's stored clip. */
export function clipFeatures(config: ExperimentConfig, clip: Uint8Array): Float32Array {
  return motionFeatures(framesOf(decodeClip(clip)), skeletonSpecOf(config), config.episodeSeconds);
}

/**
 * How sure the critic is about a solution: |score - 0.5| in [0, 0.5], from
 * the motion features of its stored clip. Policy `active` asks first about
 * the solutions the critic is least sure of (among equally loaded ones).
 */
export function criticMargin(scorer: CriticScorer, config: ExperimentConfig, clip: Uint8Array): number {
  const margin = Math.abs(scorer.score(clipFeatures(config, clip)) - 0.5);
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
