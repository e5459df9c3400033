import { randomBytes } from 'node:crypto';
import { inject } from 'vitest';
import { createPgPool, pgPlaceholders } from '../db/pg/pool.js';
import { migratePg } from '../db/pg/migrate.js';
import { PgStore } from '../repositories/pg/store.js';
import type { Sql } from './sql.js';

/** The test PostgreSQL server's URL (pg-global-setup.ts), or CROWDANIM_TEST_PG_URL for a script outside vitest. */
export function testPgUrl(): string {
  const url = process.env.CROWDANIM_TEST_PG_URL ?? inject('pgUrl');
  if (!url) throw new Error('no test PostgreSQL server: run the postgres vitest project (vitest.config.ts), which starts one');
  return url;
}

/**
 * A migrated PostgreSQL store on a fresh schema of its own (a test's own
 * database, on the one server of the run), or on `schema` (another app on
 * the same database), and SQL on it for the test's checks.
 */
export async function openTestPgStore(schema?: string): Promise<{ store: PgStore; sql: Sql; schema: string }> {
  const url = testPgUrl();
  const name = schema ?? `t_${randomBytes(6).toString('hex')}`;
  if (schema === undefined) {
    const admin = createPgPool(url, { max: 1 });
    try {
      await admin.query(`CREATE SCHEMA ${name}`);
    } finally {
      await admin.end();
    }
  }
  const pool = createPgPool(url, { schema: name, max: 5 });
  await migratePg(pool);
  const query = async <T>(sql: string, params: unknown[]) => (await pool.query(pgPlaceholders(sql), params)).rows as T[];
  const sql: Sql = {
    all: (text, ...params) => query(text, params),
    one: async (text, ...params) => (await query<never>(text, params))[0],
    value: async (text, ...params) => Object.values((await query<Record<string, never>>(text, params))[0] ?? {})[0] as never,
    column: async (text, ...params) => (await query<Record<string, never>>(text, params)).map((row) => Object.values(row)[0]!),
    run: async (text, ...params) => void (await query(text, params)),
  };
  return { store: new PgStore(pool), sql, schema: name };
}
