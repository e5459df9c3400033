import type pg from 'pg';
import { CRITIC_COLUMNS, TRAINING_COLUMNS } from '../critics.js';
import type { CriticRow, CriticTrainingRow, FinishedTraining, CriticTrainingTrigger, RatedSolutionRow, ScorableSolutionRow } from '../critics.js';
import { ORDER } from '../solutions.js';
import type { CriticsStore } from '../store.js';
import { first, rows, scalar } from './query.js';

/** The `critics` and `critic_trainings` tables. */
export function pgCriticsStore(pool: pg.Pool): CriticsStore {
  return {
    latest: () => first<CriticRow>(pool, `SELECT ${CRITIC_COLUMNS} FROM critics ORDER BY id DESC LIMIT 1`),
    byId: (id) => first<CriticRow>(pool, `SELECT ${CRITIC_COLUMNS} FROM critics WHERE id = ?`, [id]),
    latestTfjs: () => first<{ id: number; tfjs_model: string | null; tfjs_weights: Buffer | null }>(pool, 'SELECT id, tfjs_model, tfjs_weights FROM critics ORDER BY id DESC LIMIT 1'),
    labelledCount: (minVotes) => scalar<number>(pool, 'SELECT count(*) FROM solutions WHERE vote_count >= ?', [minVotes]),
    ratingsAfter: (watermark) => scalar<number>(pool, 'SELECT count(*) FROM ratings WHERE id > ? AND gold = 0', [watermark]),
    ratingWatermark: () => scalar<number>(pool, 'SELECT coalesce(max(id), 0) FROM ratings'),
    labelledAt: async (watermark, minVotes) =>
      (
        await rows<{ solution_id: number }>(
          pool,
          'SELECT solution_id FROM ratings WHERE id <= ? AND gold = 0 GROUP BY solution_id HAVING count(*) >= ? ORDER BY solution_id',
          [watermark, minVotes],
        )
      ).map((row) => row.solution_id),
    rated: (minVotes) =>
      rows<RatedSolutionRow>(
        pool,
        'SELECT s.id, p.config, p.clip, s.vote_sum, s.vote_count FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id WHERE s.vote_count >= ? ORDER BY s.id',
        [minVotes],
      ),
    all: () => rows<ScorableSolutionRow>(pool, 'SELECT s.id, p.config, p.clip FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id ORDER BY s.id'),
    latestTraining: () => first<CriticTrainingRow>(pool, `SELECT ${TRAINING_COLUMNS} FROM critic_trainings ORDER BY id DESC LIMIT 1`),
    training: (id) => first<CriticTrainingRow>(pool, `SELECT ${TRAINING_COLUMNS} FROM critic_trainings WHERE id = ?`, [id]),
    startTraining: async (trigger: CriticTrainingTrigger, startedAt: number) =>
      (await first<{ id: number }>(pool, "INSERT INTO critic_trainings (trigger, started_at, outcome) VALUES (?, ?, 'running') RETURNING id", [trigger, startedAt]))!.id,
    finishTraining: async (row: FinishedTraining) => {
      await pool.query(
        `UPDATE critic_trainings SET finished_at = $1, outcome = $2, reason = $3, critic_id = $4, auc = $5, accuracy = $6,
           solutions = $7, ratings = $8, rating_watermark = $9 WHERE id = $10`,
        [row.finishedAt, row.outcome, row.reason, row.criticId, row.auc, row.accuracy, row.solutions, row.ratings, row.watermark, row.id],
      );
    },
    abandonRunning: async (at, reason) => {
      await pool.query("UPDATE critic_trainings SET outcome = 'failed', finished_at = $1, reason = $2 WHERE outcome = 'running'", [at, reason]);
    },
  };
}
