/**
 * Test helpers: an app on an in-memory database with a clock the test
 * moves, raters, solutions inserted directly (for tests about tasks and
 * votes, which need no re-simulation), and whole-database snapshots to
 * prove a rejected request changed nothing.
 */
import request from 'supertest';
import { openDatabase, type Db } from '../db/open.js';
import { createApp, type AppOptions, type CrowdApp } from '../http/app.js';
import { drawShuffle } from '../services/tasks.js';

export interface Clock {
  now: () => number;
  advance(ms: number): void;
}

export function manualClock(start = Date.UTC(2026, 0, 1)): Clock {
  let t = start;
  return { now: () => t, advance: (ms) => void (t += ms) };
}

export interface Harness {
  app: CrowdApp;
  db: Db;
  clock: Clock;
}

export function makeApp(options: Partial<AppOptions> = {}): Harness {
  const db = options.db ?? openDatabase(':memory:');
  const clock = manualClock();
  // The critic retrains by itself only in the tests that ask for it.
  const app = createApp({ now: clock.now, clientDir: '/nonexistent/client/dist', ...options, criticRetrain: { everyRatings: 0, ...options.criticRetrain }, db });
  return { app, db, clock };
}

export async function newRater(app: CrowdApp): Promise<{ raterId: string; token: string; auth: string }> {
  const res = await request(app).post('/api/raters').expect(201);
  const body = res.body as { raterId: string; token: string };
  return { ...body, auth: `Bearer ${body.token}` };
}

/** A stored solution without re-simulation (its clip and genome are placeholders). */
export function insertSolution(
  app: CrowdApp,
  fields: { contributorId?: string | null; skeleton?: string; fitness?: number; parentId?: number | null; createdAt?: number } = {},
): number {
  return app.locals.repos.solutions.insert({
    skeleton: fields.skeleton ?? 'walker-v1',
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

const TABLES = ['raters', 'solutions', 'solution_payloads', 'tasks', 'ratings', 'meta', 'schema_migrations', 'admin_log'] as const;

/** Every row of every table, for before/after comparisons. */
export function snapshot(db: Db): Record<string, unknown[]> {
  return Object.fromEntries(TABLES.map((t) => [t, db.prepare(`SELECT * FROM ${t} ORDER BY rowid`).all()]));
}

/** Recounts each solution's aggregates from the ratings table. */
export function recount(db: Db): { id: number; stored: [number, number]; counted: [number, number] }[] {
  return (
    db
      .prepare(
        `SELECT s.id, s.vote_sum, s.vote_count, coalesce(sum(r.value), 0) AS sum, count(r.id) AS count
         FROM solutions s LEFT JOIN ratings r ON r.solution_id = s.id AND r.gold = 0 GROUP BY s.id ORDER BY s.id`,
      )
      .all() as { id: number; vote_sum: number; vote_count: number; sum: number; count: number }[]
  ).map((r) => ({ id: r.id, stored: [r.vote_sum, r.vote_count], counted: [r.sum, r.count] }));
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
