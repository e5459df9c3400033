import type pg from 'pg';
import { CRITIC_COLUMNS, LABELLED_AT_SQL, LABELLED_COUNT_SQL, PAIR_VOTES_AFTER_SQL, PAIR_VOTES_SQL, PAIR_WATERMARK_SQL, RATED_SQL, TRAINING_COLUMNS } from '../critics.js';
import type { CriticPairVoteRow, CriticRow, CriticTrainingRow, FinishedTraining, CriticTrainingTrigger, RatedSolutionRow, ScorableSolutionRow } from '../critics.js';
import { ORDER } from '../solutions.js';
import type { CriticsStore } from '../store.js';
import { first, rows, scalar } from './query.js';

/** The `critics` and `critic_trainings` tables. */
export function pgCriticsStore(pool: pg.Pool): CriticsStore {
  return {
    latest: () => first<CriticRow>(pool, `SELECT ${CRITIC_COLUMNS} FROM critics ORDER BY id DESC LIMIT 1`),
    byId: (id) => first<CriticRow>(pool, `SELECT ${CRITIC_COLUMNS} FROM critics WHERE id = ?`, [id]),
    latestTfjs: () => first<{ id: number; tfjs_model: string | null; tfjs_weights: Buffer | null }>(pool, 'SELECT id, tfjs_model, tfjs_weights FROM critics ORDER BY id DESC LIMIT 1'),
    labelledCount: (minVotes, minPairVotes) => scalar<number>(pool, LABELLED_COUNT_SQL, [Number.MAX_SAFE_INTEGER, Number.MAX_SAFE_INTEGER, minVotes, minPairVotes]),
    ratingsAfter: (watermark) => scalar<number>(pool, 'SELECT count(*) FROM ratings WHERE id > ? AND gold = 0', [watermark]),
    ratingWatermark: () => scalar<number>(pool, 'SELECT coalesce(max(id), 0) FROM ratings'),
    labelledAt: async (marks, minVotes, minPairVotes) =>
      (await rows<{ solution_id: number }>(pool, LABELLED_AT_SQL, [marks.ratings, minVotes, marks.pairs, marks.pairs, minPairVotes])).map((row) => row.solution_id),
    rated: (minVotes, minPairVotes, pairWatermark) => rows<RatedSolutionRow>(pool, RATED_SQL, [pairWatermark, pairWatermark, minVotes, minPairVotes]),
    pairVotes: (pairWatermark) => rows<CriticPairVoteRow>(pool, PAIR_VOTES_SQL, [pairWatermark]),
    pairWatermark: () => scalar<number>(pool, PAIR_WATERMARK_SQL),
    pairVotesAfter: (pairWatermark) => scalar<number>(pool, PAIR_VOTES_AFTER_SQL, [pairWatermark]),
    all: () => rows<ScorableSolutionRow>(pool, 'SELECT s.id, p.config, p.clip FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id ORDER BY s.id'),
    latestTraining: () => first<CriticTrainingRow>(pool, `SELECT ${TRAINING_COLUMNS} FROM critic_trainings ORDER BY id DESC LIMIT 1`),
    training: (id) => first<CriticTrainingRow>(pool, `SELECT ${TRAINING_COLUMNS} FROM critic_trainings WHERE id = ?`, [id]),
    startTraining: async (trigger: CriticTrainingTrigger, startedAt: number) =>
      (await first<{ id: number }>(pool, "INSERT INTO critic_trainings (trigger, started_at, outcome) VALUES (?, ?, 'running') RETURNING id", [trigger, startedAt]))!.id,
    finishTraining: async (row: FinishedTraining) => {
      await pool.query(
        `UPDATE critic_trainings SET finished_at = $1, outcome = $2, reason = $3, critic_id = $4, auc = $5, accuracy = $6,
           solutions = $7, ratings = $8, rating_watermark = $9, pair_watermark = $10 WHERE id = $11`,
        [row.finishedAt, row.outcome, row.reason, row.criticId, row.auc, row.accuracy, row.solutions, row.ratings, row.watermark, row.pairWatermark ?? 0, row.id],
      );
    },
    abandonRunning: async (at, reason) => {
      await pool.query("UPDATE critic_trainings SET outcome = 'failed', finished_at = $1, reason = $2 WHERE outcome = 'running'", [at, reason]);
    },
  };
}
