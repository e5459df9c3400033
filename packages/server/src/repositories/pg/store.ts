import { createHash } from 'node:crypto';
import type pg from 'pg';
import { inTransaction, pgPlaceholders } from '../../db/pg/pool.js';
import { voteStanding } from '../../domain/wilson.js';
import { notFound } from '../../errors.js';
import type { AdminLogRow, AdminVia } from '../admin-log.js';
import type { CriticRow, CriticTrainingRow, FinishedTraining, CriticTrainingTrigger, RatedSolutionRow, ScorableSolutionRow } from '../critics.js';
import { CRITIC_COLUMNS, TRAINING_COLUMNS } from '../critics.js';
import type { ContributorBoardRow, RaterBoardRow, RaterRow } from '../raters.js';
import type { ExportRatingRow, FitVote, RaterVoteCounts } from '../ratings.js';
import type { ExportSolutionRow, ListFilter, NewSolutionRow, SolutionListRow, SolutionRow, SolutionSort, SortKey } from '../solutions.js';
import { DETAIL_COLUMNS, LIST_COLUMNS, ORDER } from '../solutions.js';
import type {
  AdminChange,
  AdminLogEntryInput,
  AdminLogStore,
  CriticsStore,
  FitResult,
  FitSnapshot,
  MetaStore,
  NewCritic,
  RatersStore,
  RatingsStore,
  SolutionsStore,
  Store,
  TasksStore,
} from '../store.js';

type Queryable = Pick<pg.Pool, 'query'> | pg.PoolClient;

/** Statement names by SQL text (the first use on a connection prepares it there; later uses skip parsing and planning). */
const statementNames = new Map<string, string>();

/** A named statement for `sql` (`?` placeholders): node-postgres prepares it once per connection. */
export function statement(sql: string, values: unknown[]): pg.QueryConfig {
  let name = statementNames.get(sql);
  if (name === undefined) statementNames.set(sql, (name = `crowdanim_${createHash('sha1').update(sql).digest('hex').slice(0, 16)}`));
  return { name, text: pgPlaceholders(sql), values };
}

/** Runs a `?`-placeholder statement (prepared, see `statement`); the rows. */
export async function rows<T>(db: Queryable, sql: string, params: unknown[] = []): Promise<T[]> {
  return (await db.query<T & pg.QueryResultRow>(statement(sql, params))).rows;
}

async function first<T>(db: Queryable, sql: string, params: unknown[] = []): Promise<T | undefined> {
  return (await rows<T>(db, sql, params))[0];
}

/** The first column of the first row (aggregates: never undefined). */
async function scalar<T>(db: Queryable, sql: string, params: unknown[] = []): Promise<T> {
  const row = await first<Record<string, T>>(db, sql, params);
  if (!row) throw new Error(`no row from: ${sql}`);
  return Object.values(row)[0]!;
}

/** `(expr)` as 0/1, for sums of conditions (SQLite sums booleans directly). */
const flag = (condition: string) => `(${condition})::int`;

/** Ids are text ordered bytewise, as in SQLite, whatever the database's collation. */
const BYTEWISE = 'COLLATE "C"';

/**
 * The PostgreSQL store: a pg.Pool, the same statements as the SQLite
 * repositories where the dialects agree (row values, RETURNING, ON
 * CONFLICT), each multi-statement operation one READ COMMITTED
 * transaction that locks the rows it changes. Background jobs take a
 * session advisory lock named by the job and the schema (so tests on
 * several schemas of one server do not exclude each other).
 */
export class PgStore implements Store {
  readonly engine = 'postgres' as const;
  private closed = false;

  constructor(readonly pool: pg.Pool) {}

  get open(): boolean {
    return !this.closed;
  }

  readonly meta: MetaStore = {
    get: async (key) => (await first<{ value: string }>(this.pool, 'SELECT value FROM meta WHERE key = ?', [key]))?.value,
    set: async (key, value) => {
      await this.pool.query('INSERT INTO meta (key, value) VALUES ($1, $2) ON CONFLICT (key) DO UPDATE SET value = excluded.value', [key, value]);
    },
    getOrInsert: async (key, value) => {
      await this.pool.query('INSERT INTO meta (key, value) VALUES ($1, $2) ON CONFLICT (key) DO NOTHING', [key, value]);
      return (await this.meta.get(key))!;
    },
  };

  readonly raters: RatersStore = {
    insert: async (id, tokenHash, createdAt, simulated = false) => {
      await this.pool.query('INSERT INTO raters (id, token_hash, created_at, simulated) VALUES ($1, $2, $3, $4)', [id, tokenHash, createdAt, simulated ? 1 : 0]);
    },
    idByTokenHash: async (tokenHash) => (await first<{ id: string }>(this.pool, 'SELECT id FROM raters WHERE token_hash = ?', [tokenHash]))?.id,
    count: () => scalar<number>(this.pool, 'SELECT count(*) FROM raters'),
    get: (id) => first<RaterRow>(this.pool, 'SELECT id, created_at, simulated, display_name, banned, reliability, down_weighted FROM raters WHERE id = ?', [id]),
    isBanned: async (id) => {
      const row = await first<{ banned: number }>(this.pool, 'SELECT banned FROM raters WHERE id = ?', [id]);
      return row === undefined ? undefined : row.banned === 1;
    },
    setDisplayName: async (id, name) => {
      await this.pool.query('UPDATE raters SET display_name = $1 WHERE id = $2', [name, id]);
    },
    bannedIds: async () => new Set((await rows<{ id: string }>(this.pool, 'SELECT id FROM raters WHERE banned = 1')).map((r) => r.id)),
    topRaters: (limit) =>
      rows<RaterBoardRow>(
        this.pool,
        `SELECT r.id, r.display_name, sum(${flag('s.weighted IS NOT NULL AND v.value = (s.weighted >= 0.5)::int')}) AS useful, count(*) AS votes
         FROM ratings v JOIN raters r ON r.id = v.rater_id JOIN solutions s ON s.id = v.solution_id
         WHERE v.gold = 0 AND r.banned = 0 AND r.down_weighted = 0
         GROUP BY r.id HAVING sum(${flag('s.weighted IS NOT NULL AND v.value = (s.weighted >= 0.5)::int')}) > 0
         ORDER BY useful DESC, votes DESC, r.id ${BYTEWISE} LIMIT ?`,
        [limit],
      ),
    topContributors: (limit) =>
      rows<ContributorBoardRow>(
        this.pool,
        `SELECT r.id, r.display_name, count(*) AS solutions, sum(${flag('s.vote_count > 0')}) AS rated,
                sum(${flag('s.vote_count > 0 AND 2 * s.vote_sum >= s.vote_count')}) AS good, max(s.wilson_lower) AS best_score
         FROM solutions s JOIN raters r ON r.id = s.contributor_id
         WHERE s.hidden = 0 AND s.gold IS NULL AND r.banned = 0
         GROUP BY r.id HAVING sum(${flag('s.vote_count > 0')}) > 0
         ORDER BY best_score DESC, good DESC, r.id ${BYTEWISE} LIMIT ?`,
        [limit],
      ),
    published: (id) => scalar<number>(this.pool, 'SELECT count(*) FROM solutions WHERE contributor_id = ?', [id]),
  };

  readonly solutions: SolutionsStore = {
    insert: (row: NewSolutionRow) =>
      inTransaction(this.pool, async (client) => {
        const { id } = (await first<{ id: number }>(
          client,
          `INSERT INTO solutions (skeleton, network, fitness, source, parent_id, generation, contributor_id, created_at, shuffle, terms, critic_margin, critic_score, critic_id)
           VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id`,
          [
            row.skeleton,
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
    exists: async (id) => (await first(this.pool, 'SELECT 1 FROM solutions WHERE id = ?', [id])) !== undefined,
    get: (id) => first<SolutionRow>(this.pool, `SELECT ${DETAIL_COLUMNS}, p.config FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id WHERE s.id = ?`, [id]),
    clip: async (id) => (await first<{ clip: Buffer }>(this.pool, 'SELECT clip FROM solution_payloads WHERE solution_id = ?', [id]))?.clip,
    genome: async (id) => (await first<{ genome: Buffer }>(this.pool, 'SELECT genome FROM solution_payloads WHERE solution_id = ?', [id]))?.genome,
    children: async (id) => (await rows<{ id: number }>(this.pool, 'SELECT id FROM solutions WHERE parent_id = ? ORDER BY id', [id])).map((r) => r.id),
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
      return rows<SolutionListRow>(this.pool, `SELECT ${LIST_COLUMNS} FROM solutions WHERE ${where.join(' AND ')} ORDER BY ${ORDER[sort].order} LIMIT ?`, params);
    },
    count: () => scalar<number>(this.pool, 'SELECT count(*) FROM solutions'),
    countComplete: (target) => scalar<number>(this.pool, 'SELECT count(*) FROM solutions WHERE vote_count >= ?', [target]),
    exportChunk: (afterId, limit) =>
      rows<ExportSolutionRow>(
        this.pool,
        `SELECT id, skeleton, network, fitness, source, parent_id, generation, created_at, vote_sum, vote_count, wilson_lower, terms,
           weighted, glitch_flags, gold, gold_sum, gold_count, hidden
         FROM solutions WHERE id > ? ORDER BY id LIMIT ?`,
        [afterId, limit],
      ),
  };

  readonly ratings: RatingsStore = {
    count: () => scalar<number>(this.pool, 'SELECT count(*) FROM ratings'),
    countSimulated: () => scalar<number>(this.pool, 'SELECT count(*) FROM ratings WHERE simulated = 1'),
    exportChunk: (afterId, limit) =>
      rows<ExportRatingRow>(this.pool, 'SELECT id, rater_id, solution_id, value, created_at, simulated, gold, glitch FROM ratings WHERE id > ? ORDER BY id LIMIT ?', [afterId, limit]),
    countsForRater: async (raterId) =>
      (await first<RaterVoteCounts>(
        this.pool,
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
      (await rows<{ day: number }>(this.pool, 'SELECT DISTINCT created_at / 86400000 AS day FROM ratings WHERE rater_id = ? ORDER BY day', [raterId])).map((r) => r.day),
  };

  readonly tasks: TasksStore = {
    countOpen: (now) => scalar<number>(this.pool, 'SELECT count(*) FROM tasks WHERE used = 0 AND released = 0 AND expires_at > ?', [now]),
  };

  readonly critics: CriticsStore = {
    latest: () => first<CriticRow>(this.pool, `SELECT ${CRITIC_COLUMNS} FROM critics ORDER BY id DESC LIMIT 1`),
    byId: (id) => first<CriticRow>(this.pool, `SELECT ${CRITIC_COLUMNS} FROM critics WHERE id = ?`, [id]),
    latestTfjs: () => first<{ id: number; tfjs_model: string | null; tfjs_weights: Buffer | null }>(this.pool, 'SELECT id, tfjs_model, tfjs_weights FROM critics ORDER BY id DESC LIMIT 1'),
    labelledCount: (minVotes) => scalar<number>(this.pool, 'SELECT count(*) FROM solutions WHERE vote_count >= ?', [minVotes]),
    ratingsAfter: (watermark) => scalar<number>(this.pool, 'SELECT count(*) FROM ratings WHERE id > ? AND gold = 0', [watermark]),
    ratingWatermark: () => scalar<number>(this.pool, 'SELECT coalesce(max(id), 0) FROM ratings'),
    labelledAt: async (watermark, minVotes) =>
      (
        await rows<{ solution_id: number }>(
          this.pool,
          'SELECT solution_id FROM ratings WHERE id <= ? AND gold = 0 GROUP BY solution_id HAVING count(*) >= ? ORDER BY solution_id',
          [watermark, minVotes],
        )
      ).map((row) => row.solution_id),
    rated: (minVotes) =>
      rows<RatedSolutionRow>(
        this.pool,
        'SELECT s.id, p.config, p.clip, s.vote_sum, s.vote_count FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id WHERE s.vote_count >= ? ORDER BY s.id',
        [minVotes],
      ),
    all: () => rows<ScorableSolutionRow>(this.pool, 'SELECT s.id, p.config, p.clip FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id ORDER BY s.id'),
    latestTraining: () => first<CriticTrainingRow>(this.pool, `SELECT ${TRAINING_COLUMNS} FROM critic_trainings ORDER BY id DESC LIMIT 1`),
    training: (id) => first<CriticTrainingRow>(this.pool, `SELECT ${TRAINING_COLUMNS} FROM critic_trainings WHERE id = ?`, [id]),
    startTraining: async (trigger: CriticTrainingTrigger, startedAt: number) =>
      (await first<{ id: number }>(this.pool, "INSERT INTO critic_trainings (trigger, started_at, outcome) VALUES (?, ?, 'running') RETURNING id", [trigger, startedAt]))!.id,
    finishTraining: async (row: FinishedTraining) => {
      await this.pool.query(
        `UPDATE critic_trainings SET finished_at = $1, outcome = $2, reason = $3, critic_id = $4, auc = $5, accuracy = $6,
           solutions = $7, ratings = $8, rating_watermark = $9 WHERE id = $10`,
        [row.finishedAt, row.outcome, row.reason, row.criticId, row.auc, row.accuracy, row.solutions, row.ratings, row.watermark, row.id],
      );
    },
    abandonRunning: async (at, reason) => {
      await this.pool.query("UPDATE critic_trainings SET outcome = 'failed', finished_at = $1, reason = $2 WHERE outcome = 'running'", [at, reason]);
    },
  };

  readonly adminLog: AdminLogStore = {
    insert: async (at: number, via: AdminVia, action: string, target: string, detail: Record<string, unknown>) =>
      (await first<{ id: number }>(this.pool, 'INSERT INTO admin_log (at, via, action, target, detail) VALUES (?, ?, ?, ?, ?) RETURNING id', [at, via, action, target, JSON.stringify(detail)]))!.id,
    recent: (limit) => rows<AdminLogRow>(this.pool, 'SELECT * FROM admin_log ORDER BY id DESC LIMIT ?', [limit]),
  };

  adminAct(change: AdminChange, entry: AdminLogEntryInput): Promise<number> {
    return inTransaction(this.pool, async (client) => {
      if (change.kind === 'ban') {
        const changed = await client.query('UPDATE raters SET banned = $1 WHERE id = $2', [change.banned ? 1 : 0, change.raterId]);
        if (changed.rowCount !== 1) throw notFound(`no rater ${change.raterId}`);
      } else {
        // The row lock orders this after (or before) any vote on the solution: the recount sees every vote.
        const locked = await first(client, 'SELECT id FROM solutions WHERE id = ? FOR UPDATE', [change.solutionId]);
        if (!locked) throw notFound(`no solution ${change.solutionId}`);
        if (change.kind === 'hidden') await client.query('UPDATE solutions SET hidden = $1 WHERE id = $2', [change.hidden ? 1 : 0, change.solutionId]);
        else {
          await client.query('UPDATE solutions SET gold = $1 WHERE id = $2', [change.gold, change.solutionId]);
          await client.query('UPDATE ratings SET gold = $1 WHERE solution_id = $2', [change.gold === null ? 0 : 1, change.solutionId]);
          const sums = (await first<{ sum: number; count: number; goldSum: number; goldCount: number }>(
            client,
            `SELECT coalesce(sum(CASE WHEN gold = 0 THEN value END), 0) AS sum, coalesce(sum(${flag('gold = 0')}), 0) AS count,
                    coalesce(sum(CASE WHEN gold = 1 THEN value END), 0) AS "goldSum", coalesce(sum(${flag('gold = 1')}), 0) AS "goldCount"
             FROM ratings WHERE solution_id = ?`,
            [change.solutionId],
          ))!;
          const standing = voteStanding(sums.sum, sums.count);
          await client.query(
            `UPDATE solutions SET vote_sum = $1, vote_count = $2, gold_sum = $3, gold_count = $4, load = $2 + open_leases,
               wilson_lower = $5, uncertain = $6, settled = $7 WHERE id = $8`,
            [sums.sum, sums.count, sums.goldSum, sums.goldCount, standing.wilsonLower, standing.uncertain ? 1 : 0, standing.settled ? 1 : 0, change.solutionId],
          );
        }
      }
      return (await first<{ id: number }>(
        client,
        'INSERT INTO admin_log (at, via, action, target, detail) VALUES (?, ?, ?, ?, ?) RETURNING id',
        [entry.at, entry.via, entry.action, entry.target, JSON.stringify(entry.detail)],
      ))!.id;
    });
  }

  async fitSnapshot(): Promise<FitSnapshot> {
    const client = await this.pool.connect();
    try {
      // One snapshot for the three reads, as SQLite's read transaction gives.
      await client.query('BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY');
      const votes = (await client.query<{ rater_id: string; solution_id: number; value: number }>('SELECT rater_id, solution_id, value FROM ratings')).rows.map(
        (r): FitVote => [r.rater_id, r.solution_id, r.value],
      );
      const gold = await rows<{ id: number; gold: number }>(client, 'SELECT id, gold FROM solutions WHERE gold IS NOT NULL');
      const banned = await rows<{ id: string }>(client, 'SELECT id FROM raters WHERE banned = 1');
      await client.query('COMMIT');
      return { votes, goldLabels: new Map(gold.map((r) => [r.id, r.gold === 1 ? 1 : 0])), bannedIds: new Set(banned.map((r) => r.id)) };
    } catch (error) {
      await client.query('ROLLBACK').catch(() => undefined);
      throw error;
    } finally {
      client.release();
    }
  }

  storeFit(result: FitResult): Promise<void> {
    return inTransaction(this.pool, async (client) => {
      if (result.clear) {
        await client.query('UPDATE solutions SET weighted = NULL WHERE weighted IS NOT NULL');
        await client.query('UPDATE raters SET reliability = NULL, down_weighted = banned');
      }
      // One statement per table; only rows whose value changes are written.
      await client.query(
        `UPDATE solutions s SET weighted = u.w FROM unnest($1::bigint[], $2::float8[]) AS u(id, w)
         WHERE s.id = u.id AND s.weighted IS DISTINCT FROM u.w`,
        [result.weighted.map(([id]) => id), result.weighted.map(([, w]) => w)],
      );
      await client.query(
        `UPDATE raters r SET reliability = u.rel, down_weighted = u.dw FROM unnest($1::text[], $2::float8[], $3::int[]) AS u(id, rel, dw)
         WHERE r.id = u.id AND (r.reliability IS DISTINCT FROM u.rel OR r.down_weighted IS DISTINCT FROM u.dw)`,
        [result.raters.map(([id]) => id), result.raters.map(([, rel]) => rel), result.raters.map(([, , dw]) => (dw ? 1 : 0))],
      );
    });
  }

  storeDemo(items: { row: NewSolutionRow; gold: 0 | 1 | undefined }[], marker: { key: string; value: string }): Promise<number> {
    return inTransaction(this.pool, async (client) => {
      // Instances starting together on a fresh database: the first stores the set, the others wait here and find the marker.
      await client.query('SELECT pg_advisory_xact_lock(hashtext(current_schema() || $1))', [`crowdanim:${marker.key}`]);
      if (await first(client, 'SELECT 1 FROM meta WHERE key = ?', [marker.key])) return 0;
      for (const { row, gold } of items) {
        const { id } = (await first<{ id: number }>(
          client,
          `INSERT INTO solutions (skeleton, network, fitness, source, parent_id, generation, contributor_id, created_at, shuffle, terms, critic_margin, critic_score, critic_id, gold)
           VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id`,
          [row.skeleton, row.network, row.fitness, row.source, row.parentId, row.generation, row.contributorId, row.createdAt, row.shuffle, row.terms, row.criticMargin ?? 0, row.critic?.score ?? null, row.critic?.id ?? null, gold ?? null],
        ))!;
        await client.query('INSERT INTO solution_payloads (solution_id, config, genome, clip) VALUES ($1, $2, $3, $4)', [id, row.config, Buffer.from(row.genome), Buffer.from(row.clip)]);
      }
      await client.query('INSERT INTO meta (key, value) VALUES ($1, $2)', [marker.key, marker.value]);
      return items.length;
    });
  }

  storeCritic(critic: NewCritic): Promise<number> {
    return inTransaction(this.pool, async (client) => {
      const { id } = (await first<{ id: number }>(
        client,
        `INSERT INTO critics (created_at, ratings, solutions, auc, accuracy, metrics, model, tfjs_model, tfjs_weights, rating_watermark)
         VALUES (?, ?, ?, ?, ?, ?, '{}', NULL, ?, ?) RETURNING id`,
        [critic.createdAt, critic.ratings, critic.solutions, critic.auc, critic.accuracy, critic.metrics, Buffer.from(critic.tfjsWeights), critic.ratingWatermark],
      ))!;
      const { model, tfjsModel } = critic.named(id);
      await client.query('UPDATE critics SET model = $1, tfjs_model = $2 WHERE id = $3', [model, tfjsModel, id]);
      await client.query(
        `UPDATE solutions s SET critic_score = v.score, critic_margin = v.margin, critic_id = $4
         FROM unnest($1::bigint[], $2::float8[], $3::float8[]) AS v(id, score, margin) WHERE s.id = v.id`,
        [critic.views.map(([solutionId]) => solutionId), critic.views.map(([, score]) => score), critic.views.map(([, , margin]) => margin), id],
      );
      return id;
    });
  }

  async exclusive<T>(name: string, work: () => Promise<T>): Promise<T | undefined> {
    // A session lock on a connection of its own, held while `work` runs on others; it ends with the session should this process die.
    const client = await this.pool.connect();
    let locked = false;
    try {
      locked = (await client.query<{ locked: boolean }>('SELECT pg_try_advisory_lock(hashtext(current_schema() || $1)) AS locked', [`crowdanim:job:${name}`])).rows[0]!.locked;
      if (!locked) return undefined;
      return await work();
    } finally {
      if (locked) await client.query('SELECT pg_advisory_unlock(hashtext(current_schema() || $1))', [`crowdanim:job:${name}`]).catch(() => undefined);
      client.release();
    }
  }

  async ping(): Promise<void> {
    await this.pool.query('SELECT 1');
  }

  async close(): Promise<void> {
    if (this.closed) return;
    this.closed = true;
    await this.pool.end();
  }
}
