import { createHash } from 'node:crypto';
import type pg from 'pg';
import { inTransaction } from './pool.js';

/** A server-side function the server creates in its schema when missing. */
export interface PgFunction {
  /** The function's name: its prefix and a hash of its definition. */
  name: string;
  /** CREATE FUNCTION name(...) ... */
  create: string;
}

const NAME = '__crowdanim_function__';

/**
 * A function named `prefix_<hash of its definition>`: `define` gets the
 * name to write after CREATE FUNCTION. A changed definition is a new name,
 * so servers of two versions on one database each call their own, and a
 * running one never sees its function replaced under it.
 */
export function pgFunction(prefix: string, define: (name: string) => string): PgFunction {
  const template = define(NAME);
  const name = `${prefix}_${createHash('sha1').update(template).digest('hex').slice(0, 12)}`;
  return { name, create: template.replaceAll(NAME, name) };
}

/**
 * Creates those of `functions` that the current schema lacks, in one
 * transaction under an advisory lock (instances starting together create
 * each once). Idempotent.
 */
export async function installPgFunctions(pool: pg.Pool, functions: readonly PgFunction[]): Promise<void> {
  await inTransaction(pool, async (client) => {
    await client.query('SELECT pg_advisory_xact_lock(hashtext(current_schema() || $1))', ['crowdanim:functions']);
    const present = await client.query<{ proname: string }>('SELECT proname FROM pg_proc WHERE pronamespace = current_schema()::regnamespace AND proname = ANY($1::text[])', [
      functions.map((f) => f.name),
    ]);
    const have = new Set(present.rows.map((row) => row.proname));
    for (const fn of functions) if (!have.has(fn.name)) await client.query(fn.create);
  });
}
