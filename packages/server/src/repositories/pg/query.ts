import { createHash } from 'node:crypto';
import type pg from 'pg';
import { pgPlaceholders } from '../../db/pg/pool.js';

export type Queryable = Pick<pg.Pool, 'query'> | pg.PoolClient;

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

export async function first<T>(db: Queryable, sql: string, params: unknown[] = []): Promise<T | undefined> {
  return (await rows<T>(db, sql, params))[0];
}

/** The first column of the first row (aggregates: never undefined). */
export async function scalar<T>(db: Queryable, sql: string, params: unknown[] = []): Promise<T> {
  const row = await first<Record<string, T>>(db, sql, params);
  if (!row) throw new Error(`no row from: ${sql}`);
  return Object.values(row)[0]!;
}

/** `(expr)` as 0/1, for sums of conditions (SQLite sums booleans directly). */
export const flag = (condition: string) => `(${condition})::int`;

/** Ids are text ordered bytewise, as in SQLite, whatever the database's collation. */
export const BYTEWISE = 'COLLATE "C"';
