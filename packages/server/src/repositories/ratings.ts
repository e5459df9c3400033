import type { Db } from '../db/open.js';

export interface ExportRatingRow {
  id: number;
  rater_id: string;
  solution_id: number;
  value: number;
  created_at: number;
  simulated: number;
}

export class RatingsRepository {
  private readonly insertStmt;
  private readonly countStmt;
  private readonly countSimulatedStmt;
  private readonly exportStmt;

  constructor(db: Db) {
    this.insertStmt = db.prepare<[string, number, number, number, number, number]>(
      'INSERT INTO ratings (rater_id, solution_id, task_id, value, created_at, simulated) VALUES (?, ?, ?, ?, ?, ?)',
    );
    this.countStmt = db.prepare<[], number>('SELECT count(*) FROM ratings').pluck();
    this.countSimulatedStmt = db.prepare<[], number>('SELECT count(*) FROM ratings WHERE simulated = 1').pluck();
    this.exportStmt = db.prepare<[number, number], ExportRatingRow>(
      'SELECT id, rater_id, solution_id, value, created_at, simulated FROM ratings WHERE id > ? ORDER BY id LIMIT ?',
    );
  }

  insert(raterId: string, solutionId: number, taskId: number, value: 0 | 1, createdAt: number, simulated = false): void {
    this.insertStmt.run(raterId, solutionId, taskId, value, createdAt, simulated ? 1 : 0);
  }

  count(): number {
    return this.countStmt.get()!;
  }

  countSimulated(): number {
    return this.countSimulatedStmt.get()!;
  }

  iterateForExport(afterId: number, limit: number): IterableIterator<ExportRatingRow> {
    return this.exportStmt.iterate(afterId, limit);
  }
}
