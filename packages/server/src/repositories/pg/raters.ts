import type pg from 'pg';
import type { ContributorBoardRow, RaterBoardRow, RaterRow } from '../raters.js';
import { ORDER } from '../solutions.js';
import type { RatersStore } from '../store.js';
import { BYTEWISE, first, flag, rows, scalar } from './query.js';

/** The `raters` table and the leaderboards read from it. */
export function pgRatersStore(pool: pg.Pool): RatersStore {
  return {
    insert: async (id, tokenHash, createdAt, simulated = false) => {
      await pool.query('INSERT INTO raters (id, token_hash, created_at, simulated) VALUES ($1, $2, $3, $4)', [id, tokenHash, createdAt, simulated ? 1 : 0]);
    },
    idByTokenHash: async (tokenHash) => (await first<{ id: string }>(pool, 'SELECT id FROM raters WHERE token_hash = ?', [tokenHash]))?.id,
    count: () => scalar<number>(pool, 'SELECT count(*) FROM raters'),
    get: (id) => first<RaterRow>(pool, 'SELECT id, created_at, simulated, display_name, banned, reliability, down_weighted FROM raters WHERE id = ?', [id]),
    isBanned: async (id) => {
      const row = await first<{ banned: number }>(pool, 'SELECT banned FROM raters WHERE id = ?', [id]);
      return row === undefined ? undefined : row.banned === 1;
    },
    setDisplayName: async (id, name) => {
      await pool.query('UPDATE raters SET display_name = $1 WHERE id = $2', [name, id]);
    },
    bannedIds: async () => new Set((await rows<{ id: string }>(pool, 'SELECT id FROM raters WHERE banned = 1')).map((r) => r.id)),
    topRaters: (limit) =>
      rows<RaterBoardRow>(
        pool,
        `SELECT r.id, r.display_name, sum(${flag('s.weighted IS NOT NULL AND v.value = (s.weighted >= 0.5)::int')}) AS useful, count(*) AS votes
         FROM ratings v JOIN raters r ON r.id = v.rater_id JOIN solutions s ON s.id = v.solution_id
         WHERE v.gold = 0 AND r.banned = 0 AND r.down_weighted = 0
         GROUP BY r.id HAVING sum(${flag('s.weighted IS NOT NULL AND v.value = (s.weighted >= 0.5)::int')}) > 0
         ORDER BY useful DESC, votes DESC, r.id ${BYTEWISE} LIMIT ?`,
        [limit],
      ),
    topContributors: (limit) =>
      rows<ContributorBoardRow>(
        pool,
        `SELECT r.id, r.display_name, count(*) AS solutions, sum(${flag('s.vote_count > 0')}) AS rated,
                sum(${flag('s.vote_count > 0 AND 2 * s.vote_sum >= s.vote_count')}) AS good, max(s.wilson_lower) AS best_score
         FROM solutions s JOIN raters r ON r.id = s.contributor_id
         WHERE s.hidden = 0 AND s.gold IS NULL AND r.banned = 0
         GROUP BY r.id HAVING sum(${flag('s.vote_count > 0')}) > 0
         ORDER BY best_score DESC, good DESC, r.id ${BYTEWISE} LIMIT ?`,
        [limit],
      ),
    published: (id) => scalar<number>(pool, 'SELECT count(*) FROM solutions WHERE contributor_id = ?', [id]),
  };
}
