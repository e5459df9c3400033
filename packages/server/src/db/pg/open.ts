import type pg from 'pg';
import { redactUrl } from '../engine.js';
import { migratePg } from './migrate.js';
import { createPgPool } from './pool.js';

/** Errors that mean the database was not reached or refused the login: the network's, and PostgreSQL's classes 08, 28 and 3D. */
const UNREACHABLE = /^(ECONNREFUSED|ENOTFOUND|EAI_AGAIN|ETIMEDOUT|ECONNRESET|EHOSTUNREACH|ENETUNREACH|08...|28...|3D...)$/;

/** A failure to reach PostgreSQL said in one line that names the URL without its password; any other error as it was. */
function unreachable(url: string, error: unknown): unknown {
  const code = (error as { code?: unknown } | null)?.code;
  if (typeof code !== 'string' || !UNREACHABLE.test(code)) return error;
  const detail = code.startsWith('E') ? code : `${code}: ${error instanceof Error ? error.message : String(error)}`;
  return new Error(`cannot reach PostgreSQL at ${redactUrl(url)} (${detail}): start it, or check CROWDANIM_DB`, { cause: error });
}

/**
 * A pool on the database at `url`, migrated (under an advisory lock:
 * instances starting together migrate one at a time); the migrations it
 * applied. A database that cannot be reached fails with one line naming
 * the URL without its password; the pool is closed on any failure.
 */
export async function openPgPool(url: string, onIdleError?: (error: Error) => void): Promise<{ pool: pg.Pool; applied: number[] }> {
  const pool = createPgPool(url, onIdleError ? { onIdleError } : {});
  try {
    return { pool, applied: await migratePg(pool) };
  } catch (error) {
    await pool.end();
    throw unreachable(url, error);
  }
}
