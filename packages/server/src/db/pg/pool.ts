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
  /** Told when an idle connection breaks (PostgreSQL restarted, the network dropped); the pool has let it go already (default: nothing). A checked-out connection's break fails its query instead. */
  onIdleError?: (error: Error) => void;
}

/**
 * Whether an error means the database is out of reach right now rather than
 * that the statement failed: the connection was refused, reset or ended
 * (PostgreSQL restarting: 57P01-57P03; connection failures: 08000-08007, not
 * 08P01, a protocol violation such as a statement's wrong parameter count), or
 * node-postgres gave up on it. Such a request is worth retrying later (503).
 */
export function isDatabaseUnavailable(error: unknown): boolean {
  if (!(error instanceof Error)) return false;
  const code = (error as { code?: unknown }).code;
  if (typeof code === 'string' && /^(ECONNREFUSED|ECONNRESET|EPIPE|ETIMEDOUT|EHOSTUNREACH|ENETUNREACH|ENOTFOUND|EAI_AGAIN|57P0[123]|0800[01346]|08007)$/.test(code)) return true;
  return /^(Connection terminated|Client has encountered a connection error|timeout exceeded when trying to connect|Client was closed and is not queryable)/.test(error.message);
}

/** A pool on `url`; its clients read BIGINT and NUMERIC as numbers and work in `schema` when given. */
export function createPgPool(url: string, options: PgPoolOptions = {}): pg.Pool {
  const pool = new pg.Pool({
    connectionString: url,
    max: options.max ?? 10,
    types,
    // Idle clients do not keep a finished process (a test, a command) alive.
    allowExitOnIdle: true,
    idleTimeoutMillis: 10_000,
    connectionTimeoutMillis: 10_000,
    ...(options.schema !== undefined ? { options: `-c search_path=${options.schema}` } : {}),
  });
  // Without a listener an idle client's error (a restart of PostgreSQL ends every session) would end the process;
  // the pool has removed that client, and the next query opens a new connection.
  pool.on('error', (error) => options.onIdleError?.(error));
  // A client checked out (a transaction between statements, a job's session lock) has no pool listener:
  // its error rejects the query under way, or the next one; here it must not end the process.
  pool.on('connect', (client) => client.on('error', () => undefined));
  return pool;
}

/** `?` placeholders (the SQLite statements' style) as PostgreSQL's $1, $2, ... (no `?` appears inside these statements' literals). */
export function pgPlaceholders(sql: string): string {
  let n = 0;
  return sql.replace(/\?/g, () => `$${++n}`);
}

/** Runs `work` in one transaction on a client of the pool (BEGIN ... COMMIT, ROLLBACK on error). */
export async function inTransaction<T>(pool: pg.Pool, work: (client: pg.PoolClient) => Promise<T>): Promise<T> {
  const client = await pool.connect();
  let broken = false;
  try {
    await client.query('BEGIN');
    const result = await work(client);
    await client.query('COMMIT');
    return result;
  } catch (error) {
    broken = isDatabaseUnavailable(error);
    if (!broken) await client.query('ROLLBACK').catch(() => undefined);
    throw error;
  } finally {
    // A broken connection is closed, not handed to the next request.
    client.release(broken);
  }
}
