import { mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import Database from 'better-sqlite3';

export type Db = Database.Database;

export interface OpenOptions {
  /** How long a statement waits for a lock held by another connection (ms). */
  busyTimeoutMs?: number;
  readonly?: boolean;
}

/**
 * Opens the SQLite database: a file (its folder is created) or ":memory:".
 * WAL journal (readers never block the writer), synchronous NORMAL (in WAL
 * mode a commit survives a crash of the process; only an OS crash or power
 * loss can lose the last commits), foreign keys on, a busy timeout.
 */
export function openDatabase(file: string, options: OpenOptions = {}): Db {
  const memory = file === ':memory:';
  if (!memory && !options.readonly) mkdirSync(dirname(file), { recursive: true });
  const db = new Database(file, { readonly: options.readonly ?? false, fileMustExist: options.readonly ?? false });
  db.pragma(`busy_timeout = ${Math.trunc(options.busyTimeoutMs ?? 5000)}`);
  db.pragma('foreign_keys = ON');
  if (!memory && !options.readonly) db.pragma('journal_mode = WAL');
  db.pragma('synchronous = NORMAL');
  return db;
}
