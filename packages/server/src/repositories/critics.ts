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

export class CriticsRepository {
  private readonly insertStmt;
  private readonly latestStmt;
  private readonly ratedStmt;

  constructor(db: Db) {
    this.insertStmt = db.prepare<[number, number, number, number | null, number, string, string]>(
      'INSERT INTO critics (created_at, ratings, solutions, auc, accuracy, metrics, model) VALUES (?, ?, ?, ?, ?, ?, ?)',
    );
    this.latestStmt = db.prepare<[], CriticRow>('SELECT id, created_at, ratings, solutions, metrics, model FROM critics ORDER BY id DESC LIMIT 1');
    this.ratedStmt = db.prepare<[number], RatedSolutionRow>(
      'SELECT s.id, p.config, p.clip, s.vote_sum, s.vote_count FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id WHERE s.vote_count >= ? ORDER BY s.id',
    );
  }

  insert(row: { createdAt: number; ratings: number; solutions: number; auc: number | null; accuracy: number; metrics: string; model: string }): number {
    return Number(this.insertStmt.run(row.createdAt, row.ratings, row.solutions, row.auc, row.accuracy, row.metrics, row.model).lastInsertRowid);
  }

  latest(): CriticRow | undefined {
    return this.latestStmt.get();
  }

  /** Solutions with at least `minVotes` votes, with what a critic learns from. */
  rated(minVotes: number): IterableIterator<RatedSolutionRow> {
    return this.ratedStmt.iterate(minVotes);
  }
}
