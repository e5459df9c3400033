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
 * What a critic predicts for a solution from the motion features of its
 * stored clip: its score (the predicted share of "natural" votes) and how
 * sure it is, |score - 0.5| in [0, 0.5]. Policy `active` asks first about
 * the solutions the critic is least sure of (among equally loaded ones).
 */
export function criticView(scorer: CriticScorer, config: ExperimentConfig, clip: Uint8Array): { score: number; margin: number } {
  const score = scorer.score(clipFeatures(config, clip));
  if (!Number.isFinite(score)) return { score: 0.5, margin: 0 };
  const clamped = Math.min(1, Math.max(0, score));
  return { score: clamped, margin: Math.min(0.5, Math.abs(clamped - 0.5)) };
}

/** A scorer for the newest critic's model JSON, kept while the critic stays the newest. */
export class LatestCriticScorer {
  private cached: { id: number; scorer: CriticScorer } | undefined;

  get(latest: { id: number; model: string } | undefined): { id: number; scorer: CriticScorer } | undefined {
    if (!latest) return undefined;
    if (this.cached?.id !== latest.id) this.cached = { id: latest.id, scorer: new CriticScorer(JSON.parse(latest.model) as CriticModel) };
    return this.cached;
  }
}
