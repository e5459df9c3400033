import { randomBytes } from 'node:crypto';
import { existsSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import request from 'supertest';
import { beforeAll, describe, expect, it } from 'vitest';
import { openDatabase } from '../db/open.js';
import { createPgPool } from '../db/pg/pool.js';
import { createApp } from '../http/app.js';
import { PgStore } from '../repositories/pg/store.js';
import { SqliteStore } from '../repositories/sqlite-store.js';
import { insertSolution, makeSqliteApp, newRater } from '../test-support/harness.js';
import { testPgUrl } from '../test-support/pg-test-store.js';
import { runMigrateDb, TABLES } from './migrate-db.js';

const ADMIN = 'admin-token-for-the-migration-test';

function capture() {
  const lines: string[] = [];
  return { lines, push: (line: string) => void lines.push(line) };
}

/** A fresh, empty database on the run's PostgreSQL server; its URL. */
async function freshPgDatabase(): Promise<string> {
  const name = `copy_${randomBytes(4).toString('hex')}`;
  const admin = createPgPool(testPgUrl(), { max: 1 });
  await admin.query(`CREATE DATABASE ${name}`);
  await admin.end();
  const url = new URL(testPgUrl());
  url.pathname = `/${name}`;
  return url.toString();
}

/** Every row of every copied table, in key order (values as the SQLite driver reads them). */
function tables(file: string): Record<string, unknown[]> {
  const db = openDatabase(file, { readonly: true });
  try {
    return Object.fromEntries(TABLES.map((t) => [t.name, db.prepare(`SELECT ${t.columns.join(', ')} FROM ${t.name} ORDER BY ${t.key}`).all()]));
  } finally {
    db.close();
  }
}

let dir: string;
let source: string;
let stats: unknown;
let detail: unknown;
beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'crowdanim-migrate-'));
  source = join(dir, 'crowd.db');
  // A crowd with something in every table: solutions (a child, a gold one, a hidden one), raters with a name, votes with a glitch flag,
  // a lease still open, admin actions, a critic with its views, a training attempt, export and leaderboard keys.
  const h = await makeSqliteApp({ db: openDatabase(source), goldRate: 0, targetVotes: 3, adminToken: ADMIN, pairShare: 1 });
  const admin = `Bearer ${ADMIN}`;
  const ids = [await insertSolution(h.app, { fitness: 1 }), await insertSolution(h.app, { fitness: 2 }), await insertSolution(h.app, { fitness: 3 })];
  ids.push(await insertSolution(h.app, { parentId: ids[0]!, fitness: 4 }));
  const raters = await Promise.all(Array.from({ length: 4 }, () => newRater(h.app)));
  await request(h.app).patch('/api/raters/me').set('Authorization', raters[0]!.auth).send({ displayName: 'Ada' }).expect(200);
  for (const [r, rater] of raters.entries()) {
    for (let k = 0; k < 2; k++) {
      const task = (await request(h.app).post('/api/tasks').set('Authorization', rater.auth).expect(201)).body as { taskId: number };
      await request(h.app).post(`/api/tasks/${task.taskId}/rating`).set('Authorization', rater.auth).send({ value: (r + k) % 2, glitch: r === 1 }).expect(201);
    }
  }
  // Pair votes, and their Bradley–Terry scores.
  for (const rater of raters.slice(0, 2)) {
    const pair = (await request(h.app).post('/api/tasks?pairs=1').set('Authorization', rater.auth).expect(201)).body as { taskId: number; kind?: string };
    expect(pair.kind).toBe('pair');
    await request(h.app).post(`/api/tasks/${pair.taskId}/rating`).set('Authorization', rater.auth).send({ choice: 'left' }).expect(201);
  }
  await request(h.app).post('/api/admin/comparisons/refit').set('Authorization', admin).expect(200);
  await request(h.app).post('/api/tasks').set('Authorization', raters[3]!.auth).expect(201);
  await request(h.app).post(`/api/admin/solutions/${ids[2]}/gold`).set('Authorization', admin).send({ label: 'good' }).expect(200);
  await request(h.app).post(`/api/admin/solutions/${ids[1]}/hidden`).set('Authorization', admin).send({ hidden: true }).expect(200);
  await request(h.app).post('/api/admin/reliability/refit').set('Authorization', admin).expect(200);
  const store = h.app.locals.repos as SqliteStore;
  const criticId = await store.storeCritic({
    createdAt: Date.UTC(2026, 0, 2),
    ratings: 8,
    solutions: 4,
    auc: 0.75,
    accuracy: 0.7,
    metrics: JSON.stringify({ auc: 0.75, accuracy: 0.7 }),
    tfjsWeights: new Uint8Array([1, 2, 3, 4]),
    ratingWatermark: 8,
    named: (id) => ({ model: JSON.stringify({ id: `critic-${id}` }), tfjsModel: '{}' }),
    views: ids.map((id, i) => [id, 0.5 + i / 10, i / 10]),
  });
  const training = await store.critics.startTraining('admin', Date.UTC(2026, 0, 2));
  await store.critics.finishTraining({ id: training, finishedAt: Date.UTC(2026, 0, 2, 0, 1), outcome: 'accepted', reason: null, criticId, auc: 0.75, accuracy: 0.7, solutions: 4, ratings: 8, watermark: 8 });
  await request(h.app).get('/api/export/votes').expect(200);
  await request(h.app).get('/api/leaderboards').expect(200);
  stats = (await request(h.app).get('/api/stats').expect(200)).body;
  detail = (await request(h.app).get(`/api/solutions/${ids[3]}`).expect(200)).body;
  h.db.close();
});

describe('pnpm crowd:migrate-db', () => {
  // The copy the first test makes; the others run on it (a file's tests run in order).
  let url: string;
  const before = () => tables(source);

  it('copies an SQLite database into PostgreSQL with its ids, and back into a file equal to the original, verified', async () => {
    url = await freshPgDatabase();
    const out = capture();
    const err = capture();
    expect(await runMigrateDb(['--from', source, '--to', url], out.push, err.push)).toBe(0);
    expect(err.lines).toEqual([]);
    expect(out.lines.join('\n')).toMatch(/solutions 4, solution_payloads 4, tasks 11, ratings 8, pair_votes 2, admin_log 2, critic_trainings 1; verified/);

    const back = join(dir, 'back.db');
    const out2 = capture();
    expect(await runMigrateDb(['--from', url, '--to', back], out2.push, err.push)).toBe(0);
    expect(err.lines).toEqual([]);
    expect(out2.lines.join('\n')).toContain('verified');
    expect(tables(back)).toEqual(before());
  });

  it('a server on the copy answers as the original did, and new rows get new ids', async () => {
    const pool = createPgPool(url);
    try {
      // The original's clock (the harness's): its open lease is still open.
      const app = createApp({ store: new PgStore(pool), clientDir: '/nonexistent', criticRetrain: { everyRatings: 0 }, goldRate: 0, targetVotes: 3, now: () => Date.UTC(2026, 0, 1) });
      await app.locals.services.ready();
      expect((await request(app).get('/api/stats').expect(200)).body).toEqual(stats);
      expect((await request(app).get(`/api/solutions/${(detail as { id: number }).id}`).expect(200)).body).toEqual(detail);
      const rater = await newRater(app);
      const task = (await request(app).post('/api/tasks').set('Authorization', rater.auth).expect(201)).body as { taskId: number };
      expect(task.taskId).toBe(12);
      await request(app).post(`/api/tasks/${task.taskId}/rating`).set('Authorization', rater.auth).send({ value: 1 }).expect(201);
      expect((await pool.query('SELECT max(id) AS id FROM ratings')).rows).toEqual([{ id: 9 }]);
      await app.locals.services.reliability.stop();
    } finally {
      await pool.end();
    }
  });

  it('refuses bad input with exit code 2 and writes nothing', async () => {
    const pool = createPgPool(url);
    const rows = async () => Number((await pool.query<{ n: number }>('SELECT count(*) AS n FROM ratings')).rows[0]!.n);
    try {
      const stored = await rows();
      const cases: [string[], RegExp][] = [
        [['--from', source], /both --from and --to are needed/],
        [['--from', source, '--to', join(dir, 'other.db')], /both are SQLite files/],
        [['--from', url, '--to', url], /both are PostgreSQL URLs/],
        [['--from', source, '--to', url], /is not empty \(.*ratings: 9 rows/],
        [['--from', join(dir, 'missing.db'), '--to', url], /there is no SQLite database/],
        [['--from', url, '--to', source], /exists already/],
        [['--from', source, '--to', 'postgres://nobody@127.0.0.1:1/none'], /cannot connect/],
        [['--to', url, '--from', source, '--what'], /Unknown option/],
      ];
      for (const [args, message] of cases) {
        const err = capture();
        expect(await runMigrateDb(args, () => undefined, err.push), args.join(' ')).toBe(2);
        expect(err.lines.join('\n')).toMatch(message);
      }
      expect(await rows()).toBe(stored);
      expect(existsSync(join(dir, 'other.db'))).toBe(false);
      // A file that is no crowd database is refused the same way.
      const junk = join(dir, 'junk.db');
      writeFileSync(junk, '');
      const fresh = await freshPgDatabase();
      const err = capture();
      expect(await runMigrateDb(['--from', junk, '--to', fresh], () => undefined, err.push)).toBe(2);
      expect(err.lines.join('\n')).toMatch(/schema version 0/);
    } finally {
      await pool.end();
    }
  });
});
