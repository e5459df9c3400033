import type { Db } from '../db/open.js';

export interface CriticRow {
  id: number;
  created_at: number;
  ratings: number;
  solutions: number;
  metrics: string;
  model: string;
  rating_watermark: number;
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

export type CriticTrainingTrigger = 'ratings' | 'admin';
export type CriticTrainingOutcome = 'running' | 'accepted' | 'rejected' | 'failed';

export interface CriticTrainingRow {
  id: number;
  trigger: CriticTrainingTrigger;
  started_at: number;
  finished_at: number | null;
  outcome: CriticTrainingOutcome;
  reason: string | null;
  critic_id: number | null;
  auc: number | null;
  accuracy: number | null;
  solutions: number;
  ratings: number;
  rating_watermark: number;
}

/** What a solution's row keeps of the newest critic's view of it. */
export interface SolutionCriticView {
  score: number;
  margin: number;
}

export const CRITIC_COLUMNS = 'id, created_at, ratings, solutions, metrics, model, rating_watermark';
export const TRAINING_COLUMNS = 'id, trigger, started_at, finished_at, outcome, reason, critic_id, auc, accuracy, solutions, ratings, rating_watermark';

/** How a retraining attempt ended, as finishTraining stores it (its watermark: the newest rating id it saw). */
export interface FinishedTraining {
  id: number;
  finishedAt: number;
  outcome: Exclude<CriticTrainingOutcome, 'running'>;
  reason: string | null;
  criticId: number | null;
  auc: number | null;
  accuracy: number | null;
  solutions: number;
  ratings: number;
  watermark: number;
}

export class CriticsRepository {
  private readonly insertStmt;
  private readonly renameStmt;
  private readonly latestStmt;
  private readonly byIdStmt;
  private readonly ratedStmt;
  private readonly labelledStmt;
  private readonly tfjsStmt;
  private readonly allStmt;
  private readonly setViewStmt;
  private readonly maxRatingStmt;
  private readonly ratingsAfterStmt;
  private readonly labelledAtStmt;
  private readonly startTrainingStmt;
  private readonly finishTrainingStmt;
  private readonly latestTrainingStmt;
  private readonly trainingStmt;
  private readonly abandonStmt;

  constructor(readonly db: Db) {
    this.insertStmt = db.prepare<[number, number, number, number | null, number, string, string, string | null, Uint8Array | null, number]>(
      'INSERT INTO critics (created_at, ratings, solutions, auc, accuracy, metrics, model, tfjs_model, tfjs_weights, rating_watermark) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)',
    );
    this.renameStmt = db.prepare<[string, string | null, number]>('UPDATE critics SET model = ?, tfjs_model = ? WHERE id = ?');
    this.tfjsStmt = db.prepare<[], { id: number; tfjs_model: string | null; tfjs_weights: Buffer | null }>(
      'SELECT id, tfjs_model, tfjs_weights FROM critics ORDER BY id DESC LIMIT 1',
    );
    this.allStmt = db.prepare<[], ScorableSolutionRow>('SELECT s.id, p.config, p.clip FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id ORDER BY s.id');
    this.setViewStmt = db.prepare<[number, number, number, number]>('UPDATE solutions SET critic_margin = ?, critic_score = ?, critic_id = ? WHERE id = ?');
    this.latestStmt = db.prepare<[], CriticRow>(`SELECT ${CRITIC_COLUMNS} FROM critics ORDER BY id DESC LIMIT 1`);
    this.byIdStmt = db.prepare<[number], CriticRow>(`SELECT ${CRITIC_COLUMNS} FROM critics WHERE id = ?`);
    this.ratedStmt = db.prepare<[number], RatedSolutionRow>(
      'SELECT s.id, p.config, p.clip, s.vote_sum, s.vote_count FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id WHERE s.vote_count >= ? ORDER BY s.id',
    );
    this.labelledStmt = db.prepare<[number], number>('SELECT count(*) FROM solutions WHERE vote_count >= ?').pluck();
    this.maxRatingStmt = db.prepare<[], number>('SELECT coalesce(max(id), 0) FROM ratings').pluck();
    this.ratingsAfterStmt = db.prepare<[number], number>('SELECT count(*) FROM ratings WHERE id > ? AND gold = 0').pluck();
    this.labelledAtStmt = db
      .prepare<[number, number], number>('SELECT solution_id FROM ratings WHERE id <= ? AND gold = 0 GROUP BY solution_id HAVING count(*) >= ? ORDER BY solution_id')
      .pluck();
    this.startTrainingStmt = db.prepare<[CriticTrainingTrigger, number]>("INSERT INTO critic_trainings (trigger, started_at, outcome) VALUES (?, ?, 'running')");
    this.finishTrainingStmt = db.prepare<[FinishedTraining]>(
      `UPDATE critic_trainings SET finished_at = @finishedAt, outcome = @outcome, reason = @reason, critic_id = @criticId, auc = @auc, accuracy = @accuracy,
       solutions = @solutions, ratings = @ratings, rating_watermark = @watermark WHERE id = @id`,
    );
    this.latestTrainingStmt = db.prepare<[], CriticTrainingRow>(`SELECT ${TRAINING_COLUMNS} FROM critic_trainings ORDER BY id DESC LIMIT 1`);
    this.trainingStmt = db.prepare<[number], CriticTrainingRow>(`SELECT ${TRAINING_COLUMNS} FROM critic_trainings WHERE id = ?`);
    this.abandonStmt = db.prepare<[number, string]>("UPDATE critic_trainings SET outcome = 'failed', finished_at = ?, reason = ? WHERE outcome = 'running'");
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
    ratingWatermark?: number | undefined;
  }): number {
    return Number(
      this.insertStmt.run(
        row.createdAt,
        row.ratings,
        row.solutions,
        row.auc,
        row.accuracy,
        row.metrics,
        row.model,
        row.tfjsModel ?? null,
        row.tfjsWeights ?? null,
        row.ratingWatermark ?? 0,
      ).lastInsertRowid,
    );
  }

  /** Rewrites a stored critic's model JSON and tfjs model.json (to name it by its id). */
  rename(id: number, model: string, tfjsModel: string | null): void {
    this.renameStmt.run(model, tfjsModel, id);
  }

  /** The newest critic's tfjs artefacts (null for a critic stored without them). */
  latestTfjs(): { id: number; tfjs_model: string | null; tfjs_weights: Buffer | null } | undefined {
    return this.tfjsStmt.get();
  }

  /** Every solution with what the critic needs to score it. */
  all(): ScorableSolutionRow[] {
    return this.allStmt.all();
  }

  /** Records what critic `criticId` predicts for a solution. */
  setView(solutionId: number, criticId: number, view: SolutionCriticView): void {
    this.setViewStmt.run(view.margin, view.score, criticId, solutionId);
  }

  latest(): CriticRow | undefined {
    return this.latestStmt.get();
  }

  byId(id: number): CriticRow | undefined {
    return this.byIdStmt.get(id);
  }

  /** Solutions with at least `minVotes` votes, with what a critic learns from. */
  rated(minVotes: number): RatedSolutionRow[] {
    return this.ratedStmt.all(minVotes);
  }

  /** How many solutions have at least `minVotes` votes. */
  labelledCount(minVotes: number): number {
    return this.labelledStmt.get(minVotes) ?? 0;
  }

  /** The newest rating's id (0 without ratings): where a training's samples end. */
  ratingWatermark(): number {
    return this.maxRatingStmt.get() ?? 0;
  }

  /** Ratings that count in averages (not gold checks) newer than a watermark. */
  ratingsAfter(watermark: number): number {
    return this.ratingsAfterStmt.get(watermark) ?? 0;
  }

  /** The solutions that had at least `minVotes` votes when the ratings ended at `watermark`: what a critic trained then learned from. */
  labelledAt(watermark: number, minVotes: number): number[] {
    return this.labelledAtStmt.all(watermark, minVotes);
  }

  startTraining(trigger: CriticTrainingTrigger, startedAt: number): number {
    return Number(this.startTrainingStmt.run(trigger, startedAt).lastInsertRowid);
  }

  finishTraining(row: FinishedTraining): void {
    this.finishTrainingStmt.run(row);
  }

  /** Marks attempts a stopped server left running as failed. */
  abandonRunning(at: number, reason: string): void {
    this.abandonStmt.run(at, reason);
  }

  latestTraining(): CriticTrainingRow | undefined {
    return this.latestTrainingStmt.get();
  }

  training(id: number): CriticTrainingRow | undefined {
    return this.trainingStmt.get(id);
  }
}
