import type pg from 'pg';
import { inTransaction } from '../../db/pg/pool.js';
import { voteStanding } from '../../domain/wilson.js';
import { notFound } from '../../errors.js';
import type { FitVote } from '../ratings.js';
import type { NewSolutionRow } from '../solutions.js';
import type { AdminChange, AdminLogEntryInput, FitResult, FitSnapshot, NewCritic, Store } from '../store.js';
import { pgAdminLogStore } from './admin-log.js';
import { pgCriticsStore } from './critics.js';
import { pgMetaStore } from './meta.js';
import { first, flag, rows } from './query.js';
import { pgRatersStore } from './raters.js';
import { GOLD_PAIR_ANSWERS_SQL, type GoldPairAnswer } from '../pair-votes.js';
import { pgPairVotesStore } from './pair-votes.js';
import { pgRatingsStore } from './ratings.js';
import { pgSolutionsStore } from './solutions.js';
import { pgTasksStore } from './tasks.js';

/**
 * The PostgreSQL store: a pg.Pool, a file per table as on SQLite (this
 * folder), the same statements as the SQLite repositories where the
 * dialects agree (row values, RETURNING, ON CONFLICT); here, the
 * operations across tables, each one READ COMMITTED
 * transaction that locks the rows it changes. Background jobs take a
 * session advisory lock named by the job and the schema (so tests on
 * several schemas of one server do not exclude each other).
 */
export class PgStore implements Store {
  readonly engine = 'postgres' as const;
  private closed = false;

  readonly meta;
  readonly raters;
  readonly solutions;
  readonly ratings;
  readonly tasks;
  readonly critics;
  readonly adminLog;
  readonly pairVotes;

  constructor(readonly pool: pg.Pool) {
    this.meta = pgMetaStore(pool);
    this.raters = pgRatersStore(pool);
    this.solutions = pgSolutionsStore(pool);
    this.ratings = pgRatingsStore(pool);
    this.tasks = pgTasksStore(pool);
    this.critics = pgCriticsStore(pool);
    this.adminLog = pgAdminLogStore(pool);
    this.pairVotes = pgPairVotesStore(pool);
  }

  get open(): boolean {
    return !this.closed;
  }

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
      const goldPairs = await rows<{ rater_id: string; correct: number }>(client, GOLD_PAIR_ANSWERS_SQL);
      await client.query('COMMIT');
      return {
        votes,
        goldPairAnswers: goldPairs.map((r): GoldPairAnswer => [r.rater_id, r.correct === 1 ? 1 : 0]),
        goldLabels: new Map(gold.map((r) => [r.id, r.gold === 1 ? 1 : 0])),
        bannedIds: new Set(banned.map((r) => r.id)),
      };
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
          `INSERT INTO solutions (skeleton, character_name, network, fitness, source, parent_id, generation, contributor_id, created_at, shuffle, terms, critic_margin, critic_score, critic_id, gold)
           VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id`,
          [row.skeleton, row.characterName ?? '', row.network, row.fitness, row.source, row.parentId, row.generation, row.contributorId, row.createdAt, row.shuffle, row.terms, row.criticMargin ?? 0, row.critic?.score ?? null, row.critic?.id ?? null, gold ?? null],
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
        `INSERT INTO critics (created_at, ratings, solutions, auc, accuracy, metrics, model, tfjs_model, tfjs_weights, rating_watermark, pair_watermark)
         VALUES (?, ?, ?, ?, ?, ?, '{}', NULL, ?, ?, ?) RETURNING id`,
        [critic.createdAt, critic.ratings, critic.solutions, critic.auc, critic.accuracy, critic.metrics, Buffer.from(critic.tfjsWeights), critic.ratingWatermark, critic.pairWatermark ?? 0],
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
