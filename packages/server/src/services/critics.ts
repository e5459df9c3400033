import type { CriticMetricsReport, CriticReport } from '@crowdanim/core/schema';
import { notFound } from '../errors.js';
import type { CriticRow } from '../repositories/critics.js';
import type { Store } from '../repositories/store.js';

export type { CriticReport };

/** A stored critic without its model. */
export function criticSummary(row: CriticRow): Omit<CriticReport, 'model'> {
  const metrics = JSON.parse(row.metrics) as CriticMetricsReport;
  return {
    id: row.id,
    createdAt: new Date(row.created_at).toISOString(),
    ratings: row.ratings,
    solutions: row.solutions,
    // JSON has no NaN: an AUC with one class missing was stored as null.
    metrics: { ...metrics, auc: typeof metrics.auc === 'number' && Number.isFinite(metrics.auc) ? metrics.auc : null },
  };
}

function report(row: CriticRow): CriticReport {
  return { ...criticSummary(row), model: JSON.parse(row.model) as CriticReport['model'] };
}

export class CriticService {
  constructor(
    private readonly repos: Store,
    /** Says what the next critic waits for, in a 404 before the first one. */
    private readonly waitingFor: () => Promise<string> = () => Promise.resolve('pnpm critic:train'),
  ) {}

  /** The newest trained critic, or undefined before the first one. */
  async latest(): Promise<CriticReport | undefined> {
    const row = await this.repos.critics.latest();
    return row ? report(row) : undefined;
  }

  /** The newest critic; 404 before the first one, saying what it waits for. */
  async newest(): Promise<CriticReport> {
    const critic = await this.latest();
    if (!critic) throw notFound(`no critic has been trained yet: ${await this.waitingFor()} (GET /api/critic/status)`);
    return critic;
  }

  /** Any stored critic, so that a solution's config that names it can be checked against it. */
  async byId(id: number): Promise<CriticReport> {
    const row = await this.repos.critics.byId(id);
    if (!row) throw notFound(`no critic ${id}`);
    return report(row);
  }

  /** The newest critic as a tfjs LayersModel: model.json (naming weights.bin) and the weights. */
  async tfjs(): Promise<{ id: number; modelJson: string; weights: Buffer }> {
    const row = await this.repos.critics.latestTfjs();
    if (!row) throw notFound(`no critic has been trained yet: ${await this.waitingFor()}`);
    if (row.tfjs_model === null || row.tfjs_weights === null) throw notFound(`critic ${row.id} was stored without tfjs artefacts: run pnpm critic:train again`);
    return { id: row.id, modelJson: row.tfjs_model, weights: row.tfjs_weights };
  }
}
