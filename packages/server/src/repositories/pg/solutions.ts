import type pg from 'pg';
import { inTransaction } from '../../db/pg/pool.js';
import { DETAIL_COLUMNS, LIST_COLUMNS, ORDER } from '../solutions.js';
import type { ExportSolutionRow, ListFilter, NewSolutionRow, SolutionListRow, SolutionRow, SolutionSort, SortKey } from '../solutions.js';
import type { SolutionsStore } from '../store.js';
import { first, rows, scalar } from './query.js';

/** The `solutions` and `solution_payloads` tables outside the rating loop. */
export function pgSolutionsStore(pool: pg.Pool): SolutionsStore {
  return {
    insert: (row: NewSolutionRow) =>
      inTransaction(pool, async (client) => {
        const { id } = (await first<{ id: number }>(
          client,
          `INSERT INTO solutions (skeleton, character_name, network, fitness, source, parent_id, generation, contributor_id, created_at, shuffle, terms, critic_margin, critic_score, critic_id)
           VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id`,
          [
            row.skeleton,
            row.characterName ?? '',
            row.network,
            row.fitness,
            row.source,
            row.parentId,
            row.generation,
            row.contributorId,
            row.createdAt,
            row.shuffle,
            row.terms,
            row.criticMargin ?? 0,
            row.critic?.score ?? null,
            row.critic?.id ?? null,
          ],
        ))!;
        await client.query('INSERT INTO solution_payloads (solution_id, config, genome, clip) VALUES ($1, $2, $3, $4)', [id, row.config, Buffer.from(row.genome), Buffer.from(row.clip)]);
        return id;
      }),
    exists: async (id) => (await first(pool, 'SELECT 1 FROM solutions WHERE id = ?', [id])) !== undefined,
    get: (id) => first<SolutionRow>(pool, `SELECT ${DETAIL_COLUMNS}, p.config FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id WHERE s.id = ?`, [id]),
    clip: async (id) => (await first<{ clip: Buffer }>(pool, 'SELECT clip FROM solution_payloads WHERE solution_id = ?', [id]))?.clip,
    genome: async (id) => (await first<{ genome: Buffer }>(pool, 'SELECT genome FROM solution_payloads WHERE solution_id = ?', [id]))?.genome,
    children: async (id) => (await rows<{ id: number }>(pool, 'SELECT id FROM solutions WHERE parent_id = ? ORDER BY id', [id])).map((r) => r.id),
    list: (sort: SolutionSort, filter: ListFilter, after: SortKey | undefined, limit: number) => {
      const where = ['hidden = 0 AND gold IS NULL'];
      const params: (string | number)[] = [];
      if (filter.skeleton !== undefined) {
        where.push('skeleton = ?');
        params.push(filter.skeleton);
      }
      if (filter.maxGlitchFlags !== undefined) {
        where.push('glitch_flags < ?');
        params.push(filter.maxGlitchFlags);
      }
      if (after !== undefined) {
        where.push(ORDER[sort].after);
        params.push(...ORDER[sort].params(after));
      }
      params.push(limit);
      return rows<SolutionListRow>(pool, `SELECT ${LIST_COLUMNS} FROM solutions WHERE ${where.join(' AND ')} ORDER BY ${ORDER[sort].order} LIMIT ?`, params);
    },
    count: () => scalar<number>(pool, 'SELECT count(*) FROM solutions'),
    countComplete: (target) => scalar<number>(pool, 'SELECT count(*) FROM solutions WHERE vote_count >= ?', [target]),
    exportChunk: (afterId, limit) =>
      rows<ExportSolutionRow>(
        pool,
        `SELECT id, skeleton, character_name, network, fitness, source, parent_id, generation, created_at, vote_sum, vote_count, wilson_lower, terms,
           weighted, glitch_flags, gold, gold_sum, gold_count, hidden
         FROM solutions WHERE id > ? ORDER BY id LIMIT ?`,
        [afterId, limit],
      ),
  };
}
