import type { Db } from '../db/open.js';

export interface ExportRatingRow {
  id: number;
  rater_id: string;
  solution_id: number;
  value: number;
  created_at: number;
  simulated: number;
  gold: number;
  glitch: number;
}

export interface NewRating {
  raterId: string;
  solutionId: number;
  taskId: number;
  value: 0 | 1;
  createdAt: number;
  simulated: boolean;
  /** On a gold solution: scores the rater, not counted in the average. */
  gold: boolean;
  glitch: boolean;
}

/** A vote as the reliability fit reads it: [rater id, solution id, value]. */
export type FitVote = [string, number, number];

/** What a rater's own page shows, counted from the ratings table. */
export interface RaterVoteCounts {
  /** Votes that count in averages (not gold checks). */
  votes: number;
  goldVotes: number;
  goldCorrect: number;
  glitchFlags: number;
  /** Counted votes on solutions with at least 2 other votes, and how many of them side with those others' class. */
  compared: number;
  agreed: number;
}

export class RatingsRepository {
  private readonly insertStmt;
  private readonly countStmt;
  private readonly countSimulatedStmt;
  private readonly exportStmt;
  private readonly fitStmt;
  private readonly countsStmt;
  private readonly daysStmt;
  private readonly sumsStmt;
  private readonly setGoldStmt;

  constructor(db: Db) {
    this.insertStmt = db.prepare<[string, number, number, number, number, number, number, number]>(
      'INSERT INTO ratings (rater_id, solution_id, task_id, value, created_at, simulated, gold, glitch) VALUES (?, ?, ?, ?, ?, ?, ?, ?)',
    );
    this.countStmt = db.prepare<[], number>('SELECT count(*) FROM ratings').pluck();
    this.countSimulatedStmt = db.prepare<[], number>('SELECT count(*) FROM ratings WHERE simulated = 1').pluck();
    this.exportStmt = db.prepare<[number, number], ExportRatingRow>(
      'SELECT id, rater_id, solution_id, value, created_at, simulated, gold, glitch FROM ratings WHERE id > ? ORDER BY id LIMIT ?',
    );
    this.fitStmt = db.prepare<[], FitVote>('SELECT rater_id, solution_id, value FROM ratings').raw();
    // The crowd's class without this rater's vote: (sum - value) / (count - 1) >= 0.5.
    this.countsStmt = db.prepare<[string], RaterVoteCounts>(
      `SELECT
         coalesce(sum(r.gold = 0), 0) AS votes,
         coalesce(sum(r.gold = 1), 0) AS goldVotes,
         coalesce(sum(r.gold = 1 AND r.value = s.gold), 0) AS goldCorrect,
         coalesce(sum(r.glitch), 0) AS glitchFlags,
         coalesce(sum(r.gold = 0 AND s.vote_count - 1 >= 2), 0) AS compared,
         coalesce(sum(r.gold = 0 AND s.vote_count - 1 >= 2
           AND r.value = (2 * (s.vote_sum - r.value) >= s.vote_count - 1)), 0) AS agreed
       FROM ratings r JOIN solutions s ON s.id = r.solution_id
       WHERE r.rater_id = ?`,
    );
    this.daysStmt = db
      .prepare<[string], number>('SELECT DISTINCT created_at / 86400000 AS day FROM ratings WHERE rater_id = ? ORDER BY day')
      .pluck();
    this.sumsStmt = db.prepare<[number], { sum: number; count: number; goldSum: number; goldCount: number }>(
      `SELECT coalesce(sum(CASE WHEN gold = 0 THEN value END), 0) AS sum, coalesce(sum(gold = 0), 0) AS count,
              coalesce(sum(CASE WHEN gold = 1 THEN value END), 0) AS goldSum, coalesce(sum(gold = 1), 0) AS goldCount
       FROM ratings WHERE solution_id = ?`,
    );
    this.setGoldStmt = db.prepare<[number, number]>('UPDATE ratings SET gold = ? WHERE solution_id = ?');
  }

  insert(rating: NewRating): void {
    this.insertStmt.run(
      rating.raterId,
      rating.solutionId,
      rating.taskId,
      rating.value,
      rating.createdAt,
      rating.simulated ? 1 : 0,
      rating.gold ? 1 : 0,
      rating.glitch ? 1 : 0,
    );
  }

  count(): number {
    return this.countStmt.get()!;
  }

  countSimulated(): number {
    return this.countSimulatedStmt.get()!;
  }

  /** At most `limit` votes with id > afterId, in id order. */
  exportChunk(afterId: number, limit: number): ExportRatingRow[] {
    return this.exportStmt.all(afterId, limit);
  }

  /** Every vote, for the reliability fit (read in one statement, so one consistent snapshot). */
  allForFit(): FitVote[] {
    return this.fitStmt.all();
  }

  countsForRater(raterId: string): RaterVoteCounts {
    return this.countsStmt.get(raterId)!;
  }

  /** The UTC days (days since the epoch) on which the rater voted, ascending. */
  daysForRater(raterId: string): number[] {
    return this.daysStmt.all(raterId);
  }

  /**
   * A solution's votes, counted ones and gold ones, recounted from this
   * table. A scan: only admin actions need it, and an index on solution_id
   * would cost every vote a page write.
   */
  sumsForSolution(solutionId: number): { counted: { sum: number; count: number }; gold: { sum: number; count: number } } {
    const row = this.sumsStmt.get(solutionId)!;
    return { counted: { sum: row.sum, count: row.count }, gold: { sum: row.goldSum, count: row.goldCount } };
  }

  /** Turns a solution's votes into gold checks (or back). */
  setGoldForSolution(solutionId: number, gold: boolean): void {
    this.setGoldStmt.run(gold ? 1 : 0, solutionId);
  }
}
