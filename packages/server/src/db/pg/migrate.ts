import type pg from 'pg';
import { loadMigrations, type Migration } from '../migrate.js';

const PG_MIGRATIONS_DIR = new URL('../pg-migrations/', import.meta.url);

/** The numbered PostgreSQL migrations in src/db/pg-migrations (their own set: 001 is SQLite's 001-007 in one). */
export function loadPgMigrations(): Migration[] {
  return loadMigrations(PG_MIGRATIONS_DIR);
}

/** The advisory lock key instances take while migrating (the same for every instance of every version). */
export const MIGRATION_LOCK = 'crowdanim:migrate';

/**
 * Applies the migrations the database lacks, with their schema_migrations
 * rows, in one transaction (PostgreSQL's DDL is transactional: a failed
 * migration leaves the schema as it was) that holds a transaction-level
 * advisory lock: instances that start together migrate one after the
 * other, and the later ones find nothing left to do. Refuses a database
 * whose schema is newer than this server's migrations. Returns the
 * versions applied now.
 */
export async function migratePg(pool: pg.Pool, migrations: readonly Migration[] = loadPgMigrations(), now: () => number = Date.now): Promise<number[]> {
  const client = await pool.connect();
  try {
    await client.query('BEGIN');
    // Keyed by schema too: tests run many databases (schemas) on one server at once.
    await client.query('SELECT pg_advisory_xact_lock(hashtext(current_schema() || $1))', [MIGRATION_LOCK]);
    await client.query(`CREATE TABLE IF NOT EXISTS schema_migrations (
      version    INTEGER PRIMARY KEY,
      name       TEXT    NOT NULL,
      applied_at BIGINT  NOT NULL
    )`);
    const applied = new Set((await client.query<{ version: number }>('SELECT version FROM schema_migrations')).rows.map((r) => r.version));
    const latest = migrations.length === 0 ? 0 : migrations[migrations.length - 1]!.version;
    const newest = Math.max(0, ...applied);
    if (newest > latest) {
      throw new Error(`the database has schema version ${newest}, newer than this server knows (${latest}); use a newer server`);
    }
    const done: number[] = [];
    for (const migration of migrations) {
      if (applied.has(migration.version)) continue;
      await client.query('SAVEPOINT migration');
      await client.query(migration.sql);
      await client.query('INSERT INTO schema_migrations (version, name, applied_at) VALUES ($1, $2, $3)', [migration.version, migration.name, now()]);
      await client.query('RELEASE SAVEPOINT migration');
      done.push(migration.version);
    }
    await client.query('COMMIT');
    return done;
  } catch (error) {
    await client.query('ROLLBACK').catch(() => undefined);
    throw error;
  } finally {
    client.release();
  }
}
