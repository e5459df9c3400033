import { existsSync } from 'node:fs';
import { isAbsolute, resolve } from 'node:path';
import { loadSettings, SettingsError, type Settings } from '../config/env.js';
import { isPostgresUrl } from '../db/engine.js';
import { migrate } from '../db/migrate.js';
import { openDatabase, type Db } from '../db/open.js';
import { openPgPool } from '../db/pg/open.js';
import { PgStore } from '../repositories/pg/store.js';
import { SqliteStore } from '../repositories/sqlite-store.js';
import type { Store } from '../repositories/store.js';

/** A command-line mistake: the message goes to stderr and the exit code is 2. */
export class UsageError extends Error {
  override readonly name = 'UsageError';
}

/** The server's settings as a command sees them (its environment and --db). */
export function commandSettings(dbArgument: string | undefined, env: NodeJS.ProcessEnv = process.env): Settings {
  try {
    return loadSettings(env, dbArgument === undefined ? [] : ['--db', dbArgument]);
  } catch (error) {
    if (error instanceof SettingsError) throw new UsageError(error.message);
    throw error;
  }
}

/**
 * The server's existing database as a store, on either engine: an SQLite
 * file (--db FILE) or a postgres:// URL (--db URL, or CROWDANIM_DB),
 * migrated. The caller closes it.
 */
export async function openCommandStore(dbArgument: string | undefined, env: NodeJS.ProcessEnv = process.env): Promise<Store> {
  const file = commandSettings(dbArgument, env).dbFile;
  if (isPostgresUrl(file)) return new PgStore((await openPgPool(file)).pool);
  return new SqliteStore(openSqliteFile(file));
}

function openSqliteFile(file: string): Db {
  if (file !== ':memory:' && !existsSync(file)) {
    throw new UsageError(`there is no database at ${file}: pass --db FILE (or set CROWDANIM_DB) to the server's database`);
  }
  const db = openDatabase(file);
  migrate(db);
  return db;
}

/** A path the user typed, taken from where the command was started (pnpm changes into the package). */
export function userFile(path: string, env: NodeJS.ProcessEnv = process.env): string {
  return isAbsolute(path) ? path : resolve(env.INIT_CWD ?? process.cwd(), path);
}
