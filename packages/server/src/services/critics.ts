import { notFound } from '../errors.js';
import type { Repositories } from '../repositories/index.js';

export interface CriticReport {
  id: number;
  createdAt: string;
  /** Votes behind the rated solutions it learned from. */
  ratings: number;
  solutions: number;
  /** core's CriticMetrics: held-out auc and accuracy, sample counts. */
  metrics: unknown;
  /** core's CriticModel: what a config's fitness.critic takes. */
  model: unknown;
}

export class CriticService {
  constructor(private readonly repos: Repositories) {}

  /** The newest trained critic, or undefined before the first `pnpm critic:train`. */
  latest(): CriticReport | undefined {
    const row = this.repos.critics.latest();
    if (!row) return undefined;
    return {
      id: row.id,
      createdAt: new Date(row.created_at).toISOString(),
      ratings: row.ratings,
      solutions: row.solutions,
      metrics: JSON.parse(row.metrics) as unknown,
      model: JSON.parse(row.model) as unknown,
    };
  }

  /** The newest critic as a tfjs LayersModel: model.json (naming weights.bin) and the weights. */
  tfjs(): { id: number; modelJson: string; weights: Buffer } {
    const row = this.repos.critics.latestTfjs();
    if (!row) throw notFound('no critic has been trained yet (pnpm critic:train)');
    if (row.tfjs_model === null || row.tfjs_weights === null) throw notFound(`critic ${row.id} was stored without tfjs artefacts: run pnpm critic:train again`);
    return { id: row.id, modelJson: row.tfjs_model, weights: row.tfjs_weights };
  }
}
