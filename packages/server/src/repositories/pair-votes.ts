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

/**
 * A rater's answer to a gold pair (a poor gold against a good one), as the
 * reliability fit reads it: [rater id, 1 when it chose the good one, else 0]
 * ("can't tell" between a known-poor and a known-good motion is wrong too).
 * The classes are the solutions' gold labels now, as for gold votes.
 */
export type GoldPairAnswer = [string, 0 | 1];

/** The SQL of a gold pair answer's correctness, over pair_votes p and its sides l and r (both engines). */
const GOLD_PAIR_SQL = `FROM pair_votes p JOIN solutions l ON l.id = p.left_id JOIN solutions r ON r.id = p.right_id
  WHERE p.gold = 1 AND l.gold IS NOT NULL AND r.gold IS NOT NULL AND l.gold <> r.gold`;
const GOLD_PAIR_CORRECT = `CASE WHEN (p.choice = 'left' AND l.gold = 1) OR (p.choice = 'right' AND r.gold = 1) THEN 1 ELSE 0 END`;
export const GOLD_PAIR_ANSWERS_SQL = `SELECT p.rater_id, ${GOLD_PAIR_CORRECT} AS correct ${GOLD_PAIR_SQL} ORDER BY p.id`;
export const GOLD_PAIR_COUNTS_SQL = `SELECT count(*) AS "goldVotes", coalesce(sum(${GOLD_PAIR_CORRECT}), 0) AS "goldCorrect" ${GOLD_PAIR_SQL} AND p.rater_id = ?`;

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
  private readonly goldAnswersStmt;
  private readonly goldCountsStmt;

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
    this.goldAnswersStmt = db.prepare<[], GoldPairAnswer>(GOLD_PAIR_ANSWERS_SQL).raw();
    this.goldCountsStmt = db.prepare<[string], { goldVotes: number; goldCorrect: number }>(GOLD_PAIR_COUNTS_SQL);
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

  /** Every answer to a gold pair, for the reliability fit. */
  goldAnswers(): GoldPairAnswer[] {
    return this.goldAnswersStmt.all();
  }

  /** A rater's gold pairs and how many it got right, for its profile. */
  goldCountsForRater(raterId: string): { goldVotes: number; goldCorrect: number } {
    return this.goldCountsStmt.get(raterId)!;
  }

  /** Stores fitted scores (one transaction). */
  storeScores(scores: readonly ComparisonScoreRow[]): void {
    this.storeTx(scores);
  }
}
