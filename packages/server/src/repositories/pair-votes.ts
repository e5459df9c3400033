import type { PairChoice } from '@crowdanim/core/api';
import type { Db } from '../db/open.js';

/** A row of `pair_votes` (migration 008) as the export reads it. */
export interface ExportPairVoteRow {
  id: number;
  rater_id: string;
  left_id: number;
  right_id: number;
  choice: PairChoice;
  created_at: number;
  simulated: number;
  gold: number;
}

/** A pair vote as the Bradley–Terry fit reads it (gold pairs left out). */
export interface FitPairVote {
  skeleton: string;
  left_id: number;
  right_id: number;
  choice: PairChoice;
}

/** A fitted score: [solution id, score, standard error]. */
export type ComparisonScoreRow = [number, number, number];

/** The `pair_votes` table outside the rating loop, and the fitted scores it leads to. */
export class PairVotesRepository {
  private readonly exportStmt;
  private readonly fitStmt;
  private readonly watermarkStmt;
  private readonly countStmt;
  private readonly setScoreStmt;
  private readonly storeTx;

  constructor(db: Db) {
    this.exportStmt = db.prepare<[number, number], ExportPairVoteRow>(
      'SELECT id, rater_id, left_id, right_id, choice, created_at, simulated, gold FROM pair_votes WHERE id > ? ORDER BY id LIMIT ?',
    );
    this.fitStmt = db.prepare<[], FitPairVote>(
      'SELECT s.skeleton, p.left_id, p.right_id, p.choice FROM pair_votes p JOIN solutions s ON s.id = p.left_id WHERE p.gold = 0 ORDER BY p.id',
    );
    this.watermarkStmt = db.prepare<[], number>('SELECT coalesce(max(id), 0) FROM pair_votes').pluck();
    this.countStmt = db.prepare<[], number>('SELECT count(*) FROM pair_votes WHERE gold = 0').pluck();
    this.setScoreStmt = db.prepare<[number, number, number]>('UPDATE solutions SET bt_score = ?, bt_sd = ? WHERE id = ?');
    this.storeTx = db.transaction((scores: readonly ComparisonScoreRow[]) => {
      for (const [id, score, sd] of scores) this.setScoreStmt.run(score, sd, id);
    });
  }

  exportChunk(afterId: number, limit: number): ExportPairVoteRow[] {
    return this.exportStmt.all(afterId, limit);
  }

  allForFit(): FitPairVote[] {
    return this.fitStmt.all();
  }

  /** The newest pair vote's id (0: none): a fit that saw it is current. */
  watermark(): number {
    return this.watermarkStmt.get() ?? 0;
  }

  /** Pair votes that count (gold pairs left out). */
  count(): number {
    return this.countStmt.get() ?? 0;
  }

  /** Stores fitted scores (one transaction). */
  storeScores(scores: readonly ComparisonScoreRow[]): void {
    this.storeTx(scores);
  }
}
