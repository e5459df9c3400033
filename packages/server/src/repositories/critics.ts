import type { Db } from '../db/open.js';

export interface CriticRow {
  id: number;
  created_at: number;
  ratings: number;
  solutions: number;
  metrics: string;
  model: string;
}

export interface RatedSolutionRow {
  id: number;
  config: string;
  clip: Buffer;
  vote_sum: number;
  vote_count: number;
}

/** A solution as the critic scores it. */
export interface ScorableSolutionRow {
  id: number;
  config: string;
  clip: Buffer;
}

export class CriticsRepository {
  private readonly insertStmt;
  private readonly latestStmt;
  private readonly ratedStmt;
  private readonly tfjsStmt;
  private readonly allStmt;
  private readonly setMarginStmt;

  constructor(db: Db) {
    this.insertStmt = db.prepare<[number, number, number, number | null, number, string, string, string | null, Uint8Array | null]>(
      'INSERT INTO critics (created_at, ratings, solutions, auc, accuracy, metrics, model, tfjs_model, tfjs_weights) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)',
    );
    this.tfjsStmt = db.prepare<[], { id: number; tfjs_model: string | null; tfjs_weights: Buffer | null }>(
      'SELECT id, tfjs_model, tfjs_weights FROM critics ORDER BY id DESC LIMIT 1',
    );
    this.allStmt = db.prepare<[], ScorableSolutionRow>('SELECT s.id, p.config, p.clip FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id ORDER BY s.id');
    this.setMarginStmt = db.prepare<[number, number, number]>('UPDATE solutions SET critic_margin = ? WHERE id = ? AND critic_margin <> ?');
    this.latestStmt = db.prepare<[], CriticRow>('SELECT id, created_at, ratings, solutions, metrics, model FROM critics ORDER BY id DESC LIMIT 1');
    this.ratedStmt = db.prepare<[number], RatedSolutionRow>(
      'SELECT s.id, p.config, p.clip, s.vote_sum, s.vote_count FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id WHERE s.vote_count >= ? ORDER BY s.id',
    );
  }

  insert(row: {
    createdAt: number;
    ratings: number;
    solutions: number;
    auc: number | null;
    accuracy: number;
    metrics: string;
    model: string;
    tfjsModel?: string | undefined;
    tfjsWeights?: Uint8Array | undefined;
  }): number {
    return Number(
      this.insertStmt.run(row.createdAt, row.ratings, row.solutions, row.auc, row.accuracy, row.metrics, row.model, row.tfjsModel ?? null, row.tfjsWeights ?? null)
        .lastInsertRowid,
    );
  }

  /** The newest critic's tfjs artefacts (null for a critic stored without them). */
  latestTfjs(): { id: number; tfjs_model: string | null; tfjs_weights: Buffer | null } | undefined {
    return this.tfjsStmt.get();
  }

  /** Every solution with what the critic needs to score it. */
  all(): IterableIterator<ScorableSolutionRow> {
    return this.allStmt.iterate();
  }

  setMargin(solutionId: number, margin: number): void {
    this.setMarginStmt.run(margin, solutionId, margin);
  }

  latest(): CriticRow | undefined {
    return this.latestStmt.get();
  }

  /** Solutions with at least `minVotes` votes, with what a critic learns from. */
  rated(minVotes: number): IterableIterator<RatedSolutionRow> {
    return this.ratedStmt.iterate(minVotes);
  }
}
