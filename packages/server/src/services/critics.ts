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
}
