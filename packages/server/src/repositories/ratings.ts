import type { Db } from '../db/open.js';

export interface ExportRatingRow {
  id: number;
  rater_id: string;
  solution_id: number;
  value: number;
  created_at: number;
}

export class RatingsRepository {
  private readonly insertStmt;
  private readonly countStmt;
  private readonly exportStmt;

  constructor(db: Db) {
    this.insertStmt = db.prepare<[string, number, number, number, number]>(
      'INSERT INTO ratings (rater_id, solution_id, task_id, value, created_at) VALUES (?, ?, ?, ?, ?)',
    );
    this.countStmt = db.prepare<[], number>('SELECT count(*) FROM ratings').pluck();
    this.exportStmt = db.prepare<[number, number], ExportRatingRow>(
      'SELECT id, rater_id, solution_id, value, created_at FROM ratings WHERE id > ? ORDER BY id LIMIT ?',
    );
  }

  insert(raterId: string, solutionId: number, taskId: number, value: 0 | 1, createdAt: number): void {
    this.insertStmt.run(raterId, solutionId, taskId, value, createdAt);
  }

  count(): number {
    return this.countStmt.get()!;
  }

  iterateForExport(afterId: number, limit: number): IterableIterator<ExportRatingRow> {
    return this.exportStmt.iterate(afterId, limit);
  }
}
