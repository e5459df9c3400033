/**
 * Test helpers: an app on a fresh database of the engine under test (SQLite
 * in memory, or a schema of its own on the run's PostgreSQL server, started
 * by vitest.config.ts's globalSetup; forEachEngine runs a file's tests on
 * each), a clock the test
 * moves, raters, solutions inserted directly (for tests about tasks and
 * votes, which need no re-simulation), SQL for checks in either engine, and
 * whole-database snapshots to prove a rejected request changed nothing.
 */
import request from 'supertest';
import { beforeAll, describe } from 'vitest';
import { openDatabase, type Db } from '../db/open.js';
import { createApp, type AppOptions, type CrowdApp } from '../http/app.js';
import { checkAnswersAgainstContract } from './contract-check.js';
import type { Engine, Store } from '../repositories/store.js';
import { drawShuffle } from '../services/rating-loop/index.js';
import { openTestPgStore } from './pg-test-store.js';
import type { Sql } from './sql.js';

export type { Sql };

export interface Clock {
  now: () => number;
  advance(ms: number): void;
}

export function manualClock(start = Date.UTC(2026, 0, 1)): Clock {
  let t = start;
  return { now: () => t, advance: (ms) => void (t += ms) };
}

/** SQL on the harness's database: `?` placeholders in either engine; camelCase aliases must be quoted ("openTasks") for PostgreSQL. */
export interface Harness extends Sql {
  app: CrowdApp;
  clock: Clock;
  engine: Engine;
  /** Another app (another server) on the same database, with its own clock. */
  another(options?: Partial<AppOptions>): Promise<Harness>;
}

/** The engines the API tests run on: both, unless CROWDANIM_TEST_ENGINES names fewer (e.g. "sqlite" for a quick local run). */
export const TEST_ENGINES: Engine[] = (['sqlite', 'postgres'] as const).filter((engine) => (process.env.CROWDANIM_TEST_ENGINES ?? 'sqlite,postgres').split(',').includes(engine));

let currentEngine: Engine = 'sqlite';

/** Runs `body`'s tests once per engine, in a describe block named after it: makeApp() then opens that engine's database. */
export function forEachEngine(body: () => void): void {
  describe.each(TEST_ENGINES)('on %s', (engine) => {
    beforeAll(() => {
      currentEngine = engine;
    });
    body();
  });
}

export function sqliteSql(db: Db): Sql {
  const all = <T>(sql: string, params: unknown[]) => db.prepare(sql).all(...params) as T[];
  return {
    all: (sql, ...params) => Promise.resolve(all(sql, params)),
    one: (sql, ...params) => Promise.resolve(db.prepare(sql).get(...params) as never),
    value: (sql, ...params) => Promise.resolve(db.prepare(sql).pluck().get(...params) as never),
    column: (sql, ...params) => Promise.resolve(db.prepare(sql).pluck().all(...params) as never),
    run: (sql, ...params) => Promise.resolve(void db.prepare(sql).run(...params)),
  };
}

export interface SqliteHarness extends Harness {
  db: Db;
}

/** An app on SQLite whatever the engine under test (tests of SQLite's own parts: commands, files, the checkpointer). */
export async function makeSqliteApp(options: Partial<AppOptions> = {}): Promise<SqliteHarness> {
  const db = options.db ?? openDatabase(':memory:');
  return { ...(await makeApp({ ...options, db })), db };
}

/**
 * An app on a fresh database. `db` (an SQLite database the test opened
 * itself) pins the test to SQLite.
 */
export async function makeApp(options: Partial<AppOptions> = {}, schema?: string): Promise<Harness> {
  const clock = manualClock();
  // The critic retrains by itself only in the tests that ask for it.
  const base = { now: clock.now, clientDir: '/nonexistent/client/dist', ...options, criticRetrain: { everyRatings: 0, ...options.criticRetrain } };
  if (currentEngine === 'postgres' && options.db === undefined) {
    const opened = await openTestPgStore(schema);
    const app = createApp({ ...base, store: opened.store });
    checkAnswersAgainstContract(app);
    await app.locals.services.ready();
    return { app, clock, engine: 'postgres', ...opened.sql, another: (more = {}) => makeApp(more, opened.schema) };
  }
  const db = options.db ?? openDatabase(':memory:');
  const app = createApp({ ...base, db });
  checkAnswersAgainstContract(app);
  await app.locals.services.ready();
  return { app, clock, engine: 'sqlite', ...sqliteSql(db), another: (more = {}) => makeApp({ ...more, db }) };
}

export async function newRater(app: CrowdApp): Promise<{ raterId: string; token: string; auth: string }> {
  const res = await request(app).post('/api/raters').expect(201);
  const body = res.body as { raterId: string; token: string };
  return { ...body, auth: `Bearer ${body.token}` };
}

/** A stored solution without re-simulation (its clip and genome are placeholders), through an app or straight into a store. */
export function insertSolution(
  into: CrowdApp | Store,
  fields: { contributorId?: string | null; skeleton?: string; characterName?: string; fitness?: number; parentId?: number | null; createdAt?: number } = {},
): Promise<number> {
  const store = 'locals' in into ? into.locals.repos : into;
  return store.solutions.insert({
    skeleton: fields.skeleton ?? 'walker-v1',
    characterName: fields.characterName ?? '',
    network: '21:30:30:30:4',
    fitness: fields.fitness ?? 1,
    source: 'api',
    parentId: fields.parentId ?? null,
    generation: 0,
    contributorId: fields.contributorId ?? null,
    createdAt: fields.createdAt ?? Date.UTC(2026, 0, 1),
    shuffle: drawShuffle(),
    terms: JSON.stringify({ distance: fields.fitness ?? 1 }),
    config: JSON.stringify({ skeleton: fields.skeleton ?? 'walker-v1' }),
    genome: new Uint8Array([0, 0, 128, 63]),
    clip: new Uint8Array([67, 65, 67, 76]),
  });
}

/** Each table with the key it is ordered by. */
const TABLES = [
  ['raters', 'id'],
  ['solutions', 'id'],
  ['solution_payloads', 'solution_id'],
  ['tasks', 'id'],
  ['ratings', 'id'],
  ['pair_votes', 'id'],
  ['meta', 'key'],
  ['schema_migrations', 'version'],
  ['admin_log', 'id'],
] as const;

/** Every row of every table, for before/after comparisons. */
export async function snapshot(h: Sql): Promise<Record<string, unknown[]>> {
  return Object.fromEntries(await Promise.all(TABLES.map(async ([t, key]) => [t, await h.all(`SELECT * FROM ${t} ORDER BY ${key}`)] as const)));
}

/** Recounts each solution's aggregates from the ratings table. */
export async function recount(h: Sql): Promise<{ id: number; stored: [number, number]; counted: [number, number] }[]> {
  const rows = await h.all<{ id: number; vote_sum: number; vote_count: number; sum: number; count: number }>(
    `SELECT s.id, s.vote_sum, s.vote_count, coalesce(sum(r.value), 0) AS sum, count(r.id) AS count
     FROM solutions s LEFT JOIN ratings r ON r.solution_id = s.id AND r.gold = 0 GROUP BY s.id ORDER BY s.id`,
  );
  return rows.map((r) => ({ id: r.id, stored: [r.vote_sum, r.vote_count], counted: [r.sum, r.count] }));
}

/** An ApiError body's code, for expectations. */
export const errorCode = (res: { body: unknown }): string | undefined =>
  (res.body as { error?: { code?: string } }).error?.code;

/** A supertest parser that collects a binary body into a Buffer. */
export function binaryParser(res: unknown, done: (error: Error | null, body: Buffer) => void): void {
  const stream = res as NodeJS.ReadableStream;
  const chunks: Buffer[] = [];
  stream.on('data', (chunk: Buffer) => chunks.push(chunk));
  stream.on('end', () => done(null, Buffer.concat(chunks)));
}
