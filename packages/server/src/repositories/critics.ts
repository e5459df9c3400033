import type { Db } from '../db/open.js';

export interface CriticRow {
  id: number;
  created_at: number;
  ratings: number;
  solutions: number;
  metrics: string;
  model: string;
  rating_watermark: number;
  /** max(pair_votes.id) when its samples were read (0: before pair votes, or none). */
  pair_watermark: number;
}

/** A labelled solution: enough binary votes, or in enough pair votes (up to a pair watermark), or both. */
export interface RatedSolutionRow {
  id: number;
  config: string;
  clip: Buffer;
  vote_sum: number;
  vote_count: number;
  /** Pair votes (gold checks not counted) it is in, up to the pair watermark read. */
  pair_votes: number;
}

/** A pair vote a critic learns from (gold pairs are never read). */
export interface CriticPairVoteRow {
  left_id: number;
  right_id: number;
  choice: 'left' | 'right' | 'tie';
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
  pair_watermark: number;
}

/** What a solution's row keeps of the newest critic's view of it. */
export interface SolutionCriticView {
  score: number;
  margin: number;
}

export const CRITIC_COLUMNS = 'id, created_at, ratings, solutions, metrics, model, rating_watermark, pair_watermark';
export const TRAINING_COLUMNS = 'id, trigger, started_at, finished_at, outcome, reason, critic_id, auc, accuracy, solutions, ratings, rating_watermark, pair_watermark';

/**
 * Non-gold pair votes per solution up to a pair watermark (the one
 * parameter), as rows (id, n): each vote counts for both of its solutions.
 * The same SQL in both engines.
 */
const PAIR_COUNTS = `SELECT id, count(*) AS n FROM (
    SELECT left_id AS id FROM pair_votes WHERE gold = 0 AND id <= ? UNION ALL SELECT right_id AS id FROM pair_votes WHERE gold = 0 AND id <= ?
  ) AS sides GROUP BY id`;

/**
 * Labelled solutions with what a critic learns from (parameters: pair
 * watermark twice, minVotes, minPairVotes): at least minVotes binary votes,
 * or in at least minPairVotes pair votes up to the watermark.
 */
export const RATED_SQL = `SELECT s.id, p.config, p.clip, s.vote_sum, s.vote_count, coalesce(pc.n, 0) AS pair_votes
  FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id LEFT JOIN (${PAIR_COUNTS}) AS pc ON pc.id = s.id
  WHERE s.vote_count >= ? OR coalesce(pc.n, 0) >= ? ORDER BY s.id`;
/** How many solutions RATED_SQL reads (the same parameters). */
export const LABELLED_COUNT_SQL = `SELECT count(*) FROM solutions s LEFT JOIN (${PAIR_COUNTS}) AS pc ON pc.id = s.id WHERE s.vote_count >= ? OR coalesce(pc.n, 0) >= ?`;
/**
 * The solutions labelled when the ratings ended at one watermark and the
 * pair votes at another (parameters: rating watermark, minVotes, pair
 * watermark twice, minPairVotes): what a critic trained then learned from.
 */
export const LABELLED_AT_SQL = `SELECT solution_id FROM ratings WHERE id <= ? AND gold = 0 GROUP BY solution_id HAVING count(*) >= ?
  UNION SELECT id AS solution_id FROM (${PAIR_COUNTS}) AS pc WHERE n >= ? ORDER BY solution_id`;
/** The non-gold pair votes up to a pair watermark, oldest first. */
export const PAIR_VOTES_SQL = 'SELECT left_id, right_id, choice FROM pair_votes WHERE gold = 0 AND id <= ? ORDER BY id';
/** Pair votes that count (not gold checks) newer than a pair watermark. */
export const PAIR_VOTES_AFTER_SQL = 'SELECT count(*) FROM pair_votes WHERE id > ? AND gold = 0';
export const PAIR_WATERMARK_SQL = 'SELECT coalesce(max(id), 0) FROM pair_votes';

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
  /** The newest pair vote's id it saw (0 when not given). */
  pairWatermark?: number | undefined;
}

/** The two watermarks of a training's samples: the newest rating's and the newest pair vote's ids when they were read. */
export interface VoteWatermarks {
  ratings: number;
  pairs: number;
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
  private readonly pairVotesStmt;
  private readonly pairVotesAfterStmt;
  private readonly pairWatermarkStmt;
  private readonly startTrainingStmt;
  private readonly finishTrainingStmt;
  private readonly latestTrainingStmt;
  private readonly trainingStmt;
  private readonly abandonStmt;

  constructor(readonly db: Db) {
    this.insertStmt = db.prepare<[number, number, number, number | null, number, string, string, string | null, Uint8Array | null, number, number]>(
      'INSERT INTO critics (created_at, ratings, solutions, auc, accuracy, metrics, model, tfjs_model, tfjs_weights, rating_watermark, pair_watermark) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)',
    );
    this.renameStmt = db.prepare<[string, string | null, number]>('UPDATE critics SET model = ?, tfjs_model = ? WHERE id = ?');
    this.tfjsStmt = db.prepare<[], { id: number; tfjs_model: string | null; tfjs_weights: Buffer | null }>(
      'SELECT id, tfjs_model, tfjs_weights FROM critics ORDER BY id DESC LIMIT 1',
    );
    this.allStmt = db.prepare<[], ScorableSolutionRow>('SELECT s.id, p.config, p.clip FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id ORDER BY s.id');
    this.setViewStmt = db.prepare<[number, number, number, number]>('UPDATE solutions SET critic_margin = ?, critic_score = ?, critic_id = ? WHERE id = ?');
    this.latestStmt = db.prepare<[], CriticRow>(`SELECT ${CRITIC_COLUMNS} FROM critics ORDER BY id DESC LIMIT 1`);
    this.byIdStmt = db.prepare<[number], CriticRow>(`SELECT ${CRITIC_COLUMNS} FROM critics WHERE id = ?`);
    this.ratedStmt = db.prepare<[number, number, number, number], RatedSolutionRow>(RATED_SQL);
    this.labelledStmt = db.prepare<[number, number, number, number], number>(LABELLED_COUNT_SQL).pluck();
    this.maxRatingStmt = db.prepare<[], number>('SELECT coalesce(max(id), 0) FROM ratings').pluck();
    this.ratingsAfterStmt = db.prepare<[number], number>('SELECT count(*) FROM ratings WHERE id > ? AND gold = 0').pluck();
    this.labelledAtStmt = db.prepare<[number, number, number, number, number], number>(LABELLED_AT_SQL).pluck();
    this.pairVotesStmt = db.prepare<[number], CriticPairVoteRow>(PAIR_VOTES_SQL);
    this.pairVotesAfterStmt = db.prepare<[number], number>(PAIR_VOTES_AFTER_SQL).pluck();
    this.pairWatermarkStmt = db.prepare<[], number>(PAIR_WATERMARK_SQL).pluck();
    this.startTrainingStmt = db.prepare<[CriticTrainingTrigger, number]>("INSERT INTO critic_trainings (trigger, started_at, outcome) VALUES (?, ?, 'running')");
    this.finishTrainingStmt = db.prepare<[FinishedTraining & { pairWatermark: number }]>(
      `UPDATE critic_trainings SET finished_at = @finishedAt, outcome = @outcome, reason = @reason, critic_id = @criticId, auc = @auc, accuracy = @accuracy,
       solutions = @solutions, ratings = @ratings, rating_watermark = @watermark, pair_watermark = @pairWatermark WHERE id = @id`,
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
    pairWatermark?: number | undefined;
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
        row.pairWatermark ?? 0,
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

  /**
   * The labelled solutions, with what a critic learns from: at least
   * `minVotes` votes, or in at least `minPairVotes` pair votes up to
   * `pairWatermark` (gold pairs not counted).
   */
  rated(minVotes: number, minPairVotes: number, pairWatermark: number): RatedSolutionRow[] {
    return this.ratedStmt.all(pairWatermark, pairWatermark, minVotes, minPairVotes);
  }

  /** How many solutions rated() would read, with every pair vote stored so far. */
  labelledCount(minVotes: number, minPairVotes: number): number {
    return this.labelledStmt.get(Number.MAX_SAFE_INTEGER, Number.MAX_SAFE_INTEGER, minVotes, minPairVotes) ?? 0;
  }

  /** The non-gold pair votes up to `pairWatermark`, oldest first. */
  pairVotes(pairWatermark: number): CriticPairVoteRow[] {
    return this.pairVotesStmt.all(pairWatermark);
  }

  /** The newest pair vote's id (0 without pair votes). */
  pairWatermark(): number {
    return this.pairWatermarkStmt.get() ?? 0;
  }

  /** Pair votes that count (not gold checks) newer than a pair watermark: ratings towards the next retraining, as ratingsAfter's. */
  pairVotesAfter(pairWatermark: number): number {
    return this.pairVotesAfterStmt.get(pairWatermark) ?? 0;
  }

  /** The newest rating's id (0 without ratings): where a training's samples end. */
  ratingWatermark(): number {
    return this.maxRatingStmt.get() ?? 0;
  }

  /** Ratings that count in averages (not gold checks) newer than a watermark. */
  ratingsAfter(watermark: number): number {
    return this.ratingsAfterStmt.get(watermark) ?? 0;
  }

  /**
   * The solutions labelled when the ratings ended at `marks.ratings` and the
   * pair votes at `marks.pairs` (at least `minVotes` votes, or in at least
   * `minPairVotes` pair votes): what a critic trained then learned from.
   */
  labelledAt(marks: VoteWatermarks, minVotes: number, minPairVotes: number): number[] {
    return this.labelledAtStmt.all(marks.ratings, minVotes, marks.pairs, marks.pairs, minPairVotes);
  }

  startTraining(trigger: CriticTrainingTrigger, startedAt: number): number {
    return Number(this.startTrainingStmt.run(trigger, startedAt).lastInsertRowid);
  }

  finishTraining(row: FinishedTraining): void {
    this.finishTrainingStmt.run({ ...row, pairWatermark: row.pairWatermark ?? 0 });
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
