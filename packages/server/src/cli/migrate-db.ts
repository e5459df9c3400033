import { existsSync, renameSync, rmSync } from 'node:fs';
import { parseArgs } from 'node:util';
import type pg from 'pg';
import { isPostgresUrl, redactUrl } from '../db/engine.js';
import { loadMigrations, migrate } from '../db/migrate.js';
import { openDatabase, type Db } from '../db/open.js';
import { loadPgMigrations, migratePg } from '../db/pg/migrate.js';
import { createPgPool } from '../db/pg/pool.js';
import { UsageError, userFile } from './database.js';

export const MIGRATE_DB_USAGE = `usage: pnpm crowd:migrate-db --from SOURCE --to TARGET
  Copies a crowd database between the two engines, every table and row with
  its ids (sequences advanced past them), then checks the copy by row counts
  and aggregates; nothing is left behind if it does not match.
  --from FILE.db --to postgres://USER:PASSWORD@HOST:PORT/DB   SQLite into an empty PostgreSQL database
  --from postgres://...      --to FILE.db                     PostgreSQL into a new SQLite file (a backup)
The source must be at the newest schema (start this server on it once); the
target must be empty (a PostgreSQL database without crowd rows, or a file
that does not exist yet).`;

/** The tables copied, parents before children, each with its columns (the same in both engines) and its key. */
export const TABLES: readonly { name: string; key: string; identity: boolean; columns: readonly string[] }[] = [
  { name: 'meta', key: 'key', identity: false, columns: ['key', 'value'] },
  { name: 'raters', key: 'id', identity: false, columns: ['id', 'token_hash', 'created_at', 'simulated', 'display_name', 'banned', 'reliability', 'down_weighted'] },
  {
    name: 'critics',
    key: 'id',
    identity: true,
    columns: ['id', 'created_at', 'ratings', 'solutions', 'auc', 'accuracy', 'metrics', 'model', 'tfjs_model', 'tfjs_weights', 'rating_watermark', 'pair_watermark'],
  },
  {
    name: 'solutions',
    key: 'id',
    identity: true,
    columns: [
      'id',
      'skeleton',
      'character_name',
      'network',
      'fitness',
      'source',
      'parent_id',
      'generation',
      'contributor_id',
      'created_at',
      'vote_sum',
      'vote_count',
      'open_leases',
      'load',
      'wilson_lower',
      'uncertain',
      'settled',
      'shuffle',
      'terms',
      'gold',
      'gold_sum',
      'gold_count',
      'hidden',
      'glitch_flags',
      'weighted',
      'critic_margin',
      'critic_score',
      'critic_id',
      'pair_leases',
      'pair_load',
      'pair_wins',
      'pair_losses',
      'pair_ties',
      'bt_score',
      'bt_sd',
    ],
  },
  { name: 'solution_payloads', key: 'solution_id', identity: false, columns: ['solution_id', 'config', 'genome', 'clip'] },
  { name: 'tasks', key: 'id', identity: true, columns: ['id', 'rater_id', 'solution_id', 'issued_at', 'expires_at', 'used', 'released', 'gold', 'other_solution_id'] },
  { name: 'ratings', key: 'id', identity: true, columns: ['id', 'rater_id', 'solution_id', 'task_id', 'value', 'created_at', 'simulated', 'gold', 'glitch'] },
  {
    name: 'pair_votes',
    key: 'id',
    identity: true,
    columns: ['id', 'rater_id', 'task_id', 'left_id', 'right_id', 'choice', 'created_at', 'simulated', 'gold'],
  },
  { name: 'admin_log', key: 'id', identity: true, columns: ['id', 'at', 'via', 'action', 'target', 'detail'] },
  {
    name: 'critic_trainings',
    key: 'id',
    identity: true,
    columns: ['id', 'trigger', 'started_at', 'finished_at', 'outcome', 'reason', 'critic_id', 'auc', 'accuracy', 'solutions', 'ratings', 'rating_watermark', 'pair_watermark'],
  },
];

/** What the copy is checked by: per table its rows, and the sums the crowd's results are made of. */
const AGGREGATES = [
  ['solutions', 'coalesce(sum(vote_sum), 0)', 'vote_sum'],
  ['solutions', 'coalesce(sum(vote_count), 0)', 'vote_count'],
  ['solutions', 'coalesce(sum(load), 0)', 'load'],
  ['solutions', 'coalesce(sum(gold_count), 0)', 'gold_count'],
  ['solutions', 'coalesce(sum(glitch_flags), 0)', 'glitch_flags'],
  ['solutions', 'coalesce(sum(pair_load), 0)', 'pair_load'],
  ['pair_votes', 'coalesce(max(id), 0)', 'max id'],
  ['ratings', 'coalesce(sum(value), 0)', 'value'],
  ['ratings', 'coalesce(max(id), 0)', 'max id'],
  ['tasks', 'coalesce(sum(used), 0)', 'used'],
  ['solution_payloads', 'coalesce(sum(length(clip)), 0)', 'clip bytes'],
] as const;

/** Rows read and written per statement. */
const BATCH = 200;

/** One engine's side of the copy. */
interface Side {
  describe: string;
  /** Rows of `table` after `afterKey` (in key order), at most BATCH. */
  read(table: (typeof TABLES)[number], after: unknown): Promise<Record<string, unknown>[]>;
  write(table: (typeof TABLES)[number], rows: Record<string, unknown>[]): Promise<void>;
  /** count(*) per table, then each aggregate. */
  figures(): Promise<Record<string, number>>;
}

const figureQueries = (): { label: string; sql: string }[] => [
  ...TABLES.map((t) => ({ label: `${t.name} rows`, sql: `SELECT count(*) AS v FROM ${t.name}` })),
  ...AGGREGATES.map(([table, expr, what]) => ({ label: `${table} ${what}`, sql: `SELECT ${expr} AS v FROM ${table}` })),
];

function sqliteSide(db: Db, file: string): Side {
  return {
    describe: file,
    read: (table, after) => {
      const where = after === undefined ? '' : `WHERE ${table.key} > ?`;
      const rows = db.prepare(`SELECT ${table.columns.join(', ')} FROM ${table.name} ${where} ORDER BY ${table.key} LIMIT ${BATCH}`).all(...(after === undefined ? [] : [after]));
      return Promise.resolve(rows as Record<string, unknown>[]);
    },
    write: (table, rows) => {
      const insert = db.prepare(`INSERT INTO ${table.name} (${table.columns.join(', ')}) VALUES (${table.columns.map(() => '?').join(', ')})`);
      for (const row of rows) insert.run(...table.columns.map((c) => row[c]));
      return Promise.resolve();
    },
    figures: () => Promise.resolve(Object.fromEntries(figureQueries().map((q) => [q.label, Number(db.prepare(q.sql).pluck().get())]))),
  };
}

function pgSide(client: pg.PoolClient, url: string): Side {
  return {
    describe: redactUrl(url),
    read: async (table, after) => {
      // Text keys in bytewise order, as SQLite orders them, so that paging by key sees every row once.
      const key = table.name === 'meta' || table.name === 'raters' ? `${table.key} COLLATE "C"` : table.key;
      const where = after === undefined ? '' : `WHERE ${key} > $1`;
      const result = await client.query(`SELECT ${table.columns.join(', ')} FROM ${table.name} ${where} ORDER BY ${key} LIMIT ${BATCH}`, after === undefined ? [] : [after]);
      return result.rows as Record<string, unknown>[];
    },
    write: async (table, rows) => {
      if (rows.length === 0) return;
      const width = table.columns.length;
      const values = rows.map((_, r) => `(${table.columns.map((__, c) => `$${r * width + c + 1}`).join(', ')})`).join(', ');
      await client.query(`INSERT INTO ${table.name} (${table.columns.join(', ')}) VALUES ${values}`, rows.flatMap((row) => table.columns.map((c) => row[c])));
    },
    figures: async () => {
      const out: Record<string, number> = {};
      for (const q of figureQueries()) out[q.label] = Number((await client.query<{ v: number }>(q.sql)).rows[0]!.v);
      return out;
    },
  };
}

/** Copies every table from `from` to `to` in key order, batch by batch; returns the rows per table. */
async function copy(from: Side, to: Side): Promise<Record<string, number>> {
  const copied: Record<string, number> = {};
  for (const table of TABLES) {
    let after: unknown;
    let n = 0;
    for (;;) {
      const rows = await from.read(table, after);
      if (rows.length === 0) break;
      await to.write(table, rows);
      n += rows.length;
      after = rows[rows.length - 1]![table.key];
    }
    copied[table.name] = n;
  }
  return copied;
}

/** Throws when the copy's counts or aggregates differ from the source's. */
async function verify(from: Side, to: Side): Promise<void> {
  const [source, target] = await Promise.all([from.figures(), to.figures()]);
  const differ = Object.keys(source).filter((label) => source[label] !== target[label]);
  if (differ.length > 0) {
    throw new Error(`the copy does not match its source: ${differ.map((label) => `${label} ${source[label]} != ${target[label]}`).join(', ')}; nothing was kept`);
  }
}

function schemaVersion(db: Db): number {
  const exists = db.prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'schema_migrations'").get();
  return exists ? Number(db.prepare('SELECT coalesce(max(version), 0) FROM schema_migrations').pluck().get()) : 0;
}

async function sqliteToPg(file: string, url: string, out: (line: string) => void): Promise<void> {
  if (!existsSync(file)) throw new UsageError(`--from: there is no SQLite database at ${file}`);
  const db = openDatabase(file, { readonly: true });
  const pool = createPgPool(url, { max: 2 });
  try {
    const latest = loadMigrations().length;
    if (schemaVersion(db) !== latest) throw new UsageError(`--from: ${file} has schema version ${schemaVersion(db)}, not this server's ${latest}: start the server on it once first`);
    await connectOrUsage(pool, url);
    // A database of this server's is checked before anything is written to it; a database without one gets the schema.
    const probe = await pool.connect();
    try {
      const version = await pgSchemaVersion(probe);
      const latest = loadPgMigrations().length;
      if (version > 0 && version !== latest) throw new UsageError(`--to: the database has schema version ${version}, not this server's ${latest}`);
      if (version > 0) await assertEmptyPg(probe, url);
    } finally {
      probe.release();
    }
    await migratePg(pool);
    const client = await pool.connect();
    try {
      await client.query('BEGIN');
      await assertEmptyPg(client, url);
      const target = pgSide(client, url);
      const source = sqliteSide(db, file);
      // Read inside one read transaction: one snapshot of the source, should a server still write to it.
      db.exec('BEGIN');
      let copied: Record<string, number>;
      try {
        copied = await copy(source, target);
        for (const table of TABLES.filter((t) => t.identity)) {
          await client.query(`SELECT setval(pg_get_serial_sequence('${table.name}', 'id'), coalesce((SELECT max(id) FROM ${table.name}), 0) + 1, false)`);
        }
        await verify(source, target);
      } finally {
        db.exec('COMMIT');
      }
      await client.query('COMMIT');
      // A bulk copy leaves the planner no statistics until autovacuum's next look (a minute or more): without them it
      // estimates a dozen rows of a table of thousands and sorts the whole queue for every lease.
      await client.query('ANALYZE');
      out(summary(copied, file, target.describe));
    } catch (error) {
      await client.query('ROLLBACK').catch(() => undefined);
      throw error;
    } finally {
      client.release();
    }
  } finally {
    db.close();
    await pool.end();
  }
}

async function pgToSqlite(url: string, file: string, out: (line: string) => void): Promise<void> {
  if (existsSync(file)) throw new UsageError(`--to: ${file} exists already; the copy goes to a new file (remove it or pick another name)`);
  const pool = createPgPool(url, { max: 2 });
  const partial = `${file}.partial-${process.pid}`;
  try {
    await connectOrUsage(pool, url);
    const client = await pool.connect();
    let db: Db | undefined;
    try {
      const version = await pgSchemaVersion(client);
      const latest = loadPgMigrations().length;
      if (version !== latest) throw new UsageError(`--from: the database has schema version ${version}, not this server's ${latest}: start the server on it once first`);
      // One snapshot of the source for every table.
      await client.query('BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY');
      db = openDatabase(partial);
      migrate(db);
      const source = pgSide(client, url);
      const target = sqliteSide(db, file);
      db.exec('BEGIN');
      const copied = await copy(source, target);
      db.exec('COMMIT');
      await verify(source, target);
      await client.query('COMMIT');
      db.pragma('wal_checkpoint(TRUNCATE)');
      db.close();
      db = undefined;
      renameSync(partial, file);
      out(summary(copied, source.describe, file));
    } catch (error) {
      await client.query('ROLLBACK').catch(() => undefined);
      throw error;
    } finally {
      client.release();
      db?.close();
      for (const suffix of ['', '-wal', '-shm']) rmSync(`${partial}${suffix}`, { force: true });
    }
  } finally {
    await pool.end();
  }
}

async function connectOrUsage(pool: pg.Pool, url: string): Promise<void> {
  try {
    await pool.query('SELECT 1');
  } catch (error) {
    throw new UsageError(`cannot connect to ${redactUrl(url)}: ${(error as Error).message}`);
  }
}

async function pgSchemaVersion(client: pg.PoolClient): Promise<number> {
  const exists = await client.query("SELECT 1 FROM information_schema.tables WHERE table_schema = current_schema() AND table_name = 'schema_migrations'");
  if (exists.rowCount === 0) return 0;
  return Number((await client.query<{ v: number }>('SELECT coalesce(max(version), 0) AS v FROM schema_migrations')).rows[0]!.v);
}

async function assertEmptyPg(client: pg.PoolClient, url: string): Promise<void> {
  const counts: [string, number][] = [];
  for (const t of TABLES) counts.push([t.name, Number((await client.query<{ n: number }>(`SELECT count(*) AS n FROM ${t.name}`)).rows[0]!.n)]);
  const full = counts.filter(([, n]) => n > 0);
  if (full.length > 0) {
    throw new UsageError(`--to: ${redactUrl(url)} is not empty (${full.map(([name, n]) => `${name}: ${n} rows`).join(', ')}); the copy goes to an empty database`);
  }
}

function summary(copied: Record<string, number>, from: string, to: string): string {
  const tables = Object.entries(copied)
    .map(([name, n]) => `${name} ${n}`)
    .join(', ');
  return `copied ${from} to ${to}: ${tables}; verified (row counts and aggregates match)`;
}

/**
 * `pnpm crowd:migrate-db --from SOURCE --to TARGET`. Exit code 0; 2 for bad
 * arguments or an unusable source or target (nothing written); 1 when the
 * copy fails (nothing kept: the PostgreSQL transaction is rolled back, the
 * SQLite file is written beside its name and renamed only once verified).
 */
export async function runMigrateDb(
  argv: readonly string[],
  out: (line: string) => void = console.log,
  err: (line: string) => void = console.error,
  env: NodeJS.ProcessEnv = process.env,
): Promise<number> {
  try {
    let values;
    try {
      ({ values } = parseArgs({ args: [...argv], options: { from: { type: 'string' }, to: { type: 'string' }, help: { type: 'boolean', short: 'h' } }, strict: true }));
    } catch (error) {
      throw new UsageError(`${(error as Error).message}\n${MIGRATE_DB_USAGE}`);
    }
    if (values.help) {
      out(MIGRATE_DB_USAGE);
      return 0;
    }
    if (values.from === undefined || values.to === undefined) throw new UsageError(`both --from and --to are needed\n${MIGRATE_DB_USAGE}`);
    const fromPg = isPostgresUrl(values.from);
    const toPg = isPostgresUrl(values.to);
    if (fromPg === toPg) {
      throw new UsageError(
        fromPg ? 'both are PostgreSQL URLs: copy one PostgreSQL database to another with pg_dump | psql' : 'both are SQLite files: copy a file with the sqlite3 .backup command (the server may be running)',
      );
    }
    if (fromPg) await pgToSqlite(values.from, userFile(values.to, env), out);
    else await sqliteToPg(userFile(values.from, env), values.to, out);
    return 0;
  } catch (error) {
    err(`crowd:migrate-db: ${(error as Error).message}`);
    return error instanceof UsageError ? 2 : 1;
  }
}
