import pg from 'pg';

/**
 * Column types the repositories read as JS numbers: BIGINT (times, ids,
 * count(*)) and NUMERIC (sum() of BIGINT). node-postgres returns both as
 * strings by default, since they may exceed 2^53; these never do here (ms
 * times, row counts). A parser of this pool only, not pg's global one.
 */
const INT8 = 20;
const NUMERIC = 1700;
const types = {
  getTypeParser: ((oid: number, format?: 'text' | 'binary') => {
    if (oid === INT8 || oid === NUMERIC) return (text: string) => Number(text);
    return format === undefined ? pg.types.getTypeParser(oid) : pg.types.getTypeParser(oid, format);
  }) as typeof pg.types.getTypeParser,
};

export interface PgPoolOptions {
  /** Connections at most (default 10). */
  max?: number;
  /** A schema to work in (search_path), e.g. one per test. */
  schema?: string;
}

/** A pool on `url`; its clients read BIGINT and NUMERIC as numbers and work in `schema` when given. */
export function createPgPool(url: string, options: PgPoolOptions = {}): pg.Pool {
  return new pg.Pool({
    connectionString: url,
    max: options.max ?? 10,
    types,
    // Idle clients do not keep a finished process (a test, a command) alive.
    allowExitOnIdle: true,
    idleTimeoutMillis: 10_000,
    connectionTimeoutMillis: 10_000,
    ...(options.schema !== undefined ? { options: `-c search_path=${options.schema}` } : {}),
  });
}

/** `?` placeholders (the SQLite statements' style) as PostgreSQL's $1, $2, ... (no `?` appears inside these statements' literals). */
export function pgPlaceholders(sql: string): string {
  let n = 0;
  return sql.replace(/\?/g, () => `$${++n}`);
}

/** Runs `work` in one transaction on a client of the pool (BEGIN ... COMMIT, ROLLBACK on error). */
export async function inTransaction<T>(pool: pg.Pool, work: (client: pg.PoolClient) => Promise<T>): Promise<T> {
  const client = await pool.connect();
  try {
    await client.query('BEGIN');
    const result = await work(client);
    await client.query('COMMIT');
    return result;
  } catch (error) {
    await client.query('ROLLBACK').catch(() => undefined);
    throw error;
  } finally {
    client.release();
  }
}
