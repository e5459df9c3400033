import type pg from 'pg';
import type { ExportRatingRow, RaterVoteCounts } from '../ratings.js';
import { ORDER } from '../solutions.js';
import type { RatingsStore } from '../store.js';
import { first, flag, rows, scalar } from './query.js';

/** The `ratings` table outside the rating loop. */
export function pgRatingsStore(pool: pg.Pool): RatingsStore {
  return {
    count: () => scalar<number>(pool, 'SELECT count(*) FROM ratings'),
    countSimulated: () => scalar<number>(pool, 'SELECT count(*) FROM ratings WHERE simulated = 1'),
    exportChunk: (afterId, limit) =>
      rows<ExportRatingRow>(pool, 'SELECT id, rater_id, solution_id, value, created_at, simulated, gold, glitch FROM ratings WHERE id > ? ORDER BY id LIMIT ?', [afterId, limit]),
    countsForRater: async (raterId) =>
      (await first<RaterVoteCounts>(
        pool,
        `SELECT
           coalesce(sum(${flag('r.gold = 0')}), 0) AS votes,
           coalesce(sum(${flag('r.gold = 1')}), 0) AS "goldVotes",
           coalesce(sum(${flag('r.gold = 1 AND r.value = s.gold')}), 0) AS "goldCorrect",
           coalesce(sum(r.glitch), 0) AS "glitchFlags",
           coalesce(sum(${flag('r.gold = 0 AND s.vote_count - 1 >= 2')}), 0) AS compared,
           coalesce(sum(${flag('r.gold = 0 AND s.vote_count - 1 >= 2 AND r.value = (2 * (s.vote_sum - r.value) >= s.vote_count - 1)::int')}), 0) AS agreed
         FROM ratings r JOIN solutions s ON s.id = r.solution_id
         WHERE r.rater_id = ?`,
        [raterId],
      ))!,
    daysForRater: async (raterId) =>
      (await rows<{ day: number }>(pool, 'SELECT DISTINCT created_at / 86400000 AS day FROM ratings WHERE rater_id = ? ORDER BY day', [raterId])).map((r) => r.day),
  };
}
