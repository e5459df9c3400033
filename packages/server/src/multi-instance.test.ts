/**
 * Two server processes (the real command) on one PostgreSQL database, many
 * raters at once, each asking one instance for a task and voting on the
 * other: no solution is ever leased past the target, one instance is
 * SIGKILLed mid-load and every vote it acknowledged is stored, the
 * aggregates equal a recount, and the background refit runs on one
 * instance at a time (a batch of votes is fitted once, not once per
 * instance).
 */
import { randomBytes } from 'node:crypto';
import { setTimeout as delay } from 'node:timers/promises';
import type pg from 'pg';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import { createPgPool } from './db/pg/pool.js';
import { migratePg } from './db/pg/migrate.js';
import { PgStore } from './repositories/pg/store.js';
import { FIT_COUNT_KEY, FIT_WATERMARK_KEY } from './services/reliability.js';
import { insertSolution } from './test-support/harness.js';
import { testPgUrl } from './test-support/pg-test-store.js';
import { startRedis } from './test-support/redis-server.js';
import { startServerProcess, type ServerProcess } from './test-support/spawn.js';

const TARGET = 5;
const SOLUTIONS = 30;
const RATERS = 40;

const running: ServerProcess[] = [];
afterEach(() => {
  for (const server of running.splice(0)) if (server.child.exitCode === null && server.child.signalCode === null) server.child.kill('SIGKILL');
});

let url: string;
let pool: pg.Pool;
beforeAll(async () => {
  // A database of its own on the run's server: the instances connect with a plain URL, as in production.
  const name = `multi_${randomBytes(4).toString('hex')}`;
  const admin = createPgPool(testPgUrl(), { max: 1 });
  await admin.query(`CREATE DATABASE ${name}`);
  await admin.end();
  const base = new URL(testPgUrl());
  base.pathname = `/${name}`;
  url = base.toString();
  pool = createPgPool(url);
  await migratePg(pool);
  for (let i = 0; i < SOLUTIONS; i++) await insertSolution(new PgStore(pool), { fitness: i });
});
afterAll(() => pool.end());

const ENV = {
  CROWDANIM_TARGET_VOTES: String(TARGET),
  CROWDANIM_GOLD_RATE: '0',
  CROWDANIM_RATE_IP: '0',
  CROWDANIM_RATE_RATER: '0',
  CROWDANIM_RATE_RATER_CREATION: '0',
  CROWDANIM_DEMO: '0',
  CROWDANIM_REFIT_S: '1',
  CROWDANIM_CRITIC_RETRAIN_RATINGS: '0',
};

async function start(env: Record<string, string> = {}): Promise<ServerProcess> {
  const server = await startServerProcess([], { ...ENV, CROWDANIM_DB: url, ...env });
  running.push(server);
  return server;
}

async function post(target: string, auth?: string, body?: unknown): Promise<Response> {
  return fetch(target, {
    method: 'POST',
    headers: { ...(auth ? { authorization: auth } : {}), ...(body !== undefined ? { 'content-type': 'application/json' } : {}) },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
}

/** Solutions whose votes plus open leases exceed the target, or whose lease count is not the number of its open tasks. */
async function violations(): Promise<unknown[]> {
  return (
    await pool.query(
      `SELECT s.id, s.vote_count, s.open_leases, (SELECT count(*) FROM tasks t WHERE t.solution_id = s.id AND t.used = 0 AND t.released = 0) AS open_tasks
       FROM solutions s`,
    )
  ).rows.filter((r: { vote_count: number; open_leases: number; open_tasks: number }) => r.vote_count + r.open_leases > TARGET || r.open_leases !== r.open_tasks);
}

const meta = async (key: string) => (await pool.query<{ value: string }>('SELECT value FROM meta WHERE key = $1', [key])).rows[0]?.value;
const newestRating = async () => (await pool.query<{ id: number }>('SELECT coalesce(max(id), 0) AS id FROM ratings')).rows[0]!.id;

/** Resolves once the background refit (some instance's) has fitted every rating stored so far. */
async function fitted(): Promise<void> {
  const newest = String(await newestRating());
  // Another process's timer: nothing here to await but the database itself.
  while ((await meta(FIT_WATERMARK_KEY)) !== newest) await delay(100);
}

describe('several instances on one PostgreSQL database', () => {
  it('lease no more than the target, keep every acknowledged vote through a SIGKILL, recount equal, refit once per batch', async () => {
    const [a, b] = await Promise.all([start(), start()]);
    const raters = await Promise.all(
      Array.from({ length: RATERS }, async (_, i) => {
        const res = await post(`${(i % 2 === 0 ? a : b).url}/api/raters`);
        expect(res.status).toBe(201);
        return `Bearer ${((await res.json()) as { token: string }).token}`;
      }),
    );
    const acknowledged: { taskId: number; solutionId: number; value: number }[] = [];
    const seen: unknown[] = [];
    let killed = false;
    const killAfter = 40;
    // Checks the invariant while the load runs, between requests of both instances.
    let loading = true;
    const watcher = (async () => {
      while (loading) {
        seen.push(...(await violations()));
        await delay(20);
      }
    })();
    await Promise.all(
      raters.map(async (auth, r) => {
        for (let round = 0; ; round++) {
          // Ask one instance, vote on the other (every instance knows every rater and task); only B once A is dead.
          const [asked, voting] = killed ? [b, b] : (r + round) % 2 === 0 ? [a, b] : [b, a];
          let task: Response;
          try {
            task = await post(`${asked.url}/api/tasks`, auth);
          } catch (error) {
            if (asked === a && killed) continue;
            throw error;
          }
          if (task.status === 204) return;
          expect(task.status).toBe(201);
          const { taskId, solutionId } = (await task.json()) as { taskId: number; solutionId: number };
          const value = (r * 7 + round) % 2;
          let voted: Response;
          try {
            voted = await post(`${voting.url}/api/tasks/${taskId}/rating`, auth, { value });
          } catch (error) {
            // A vote in flight to the killed instance may or may not be stored: only acknowledged ones count.
            if (voting === a && killed) continue;
            throw error;
          }
          if (voted.status === 409) continue; // the task was answered by the dead instance just before it died
          expect(voted.status).toBe(201);
          await voted.json();
          acknowledged.push({ taskId, solutionId, value });
          if (acknowledged.length >= killAfter && !killed) {
            killed = true;
            a.child.kill('SIGKILL');
          }
        }
      }),
    );
    loading = false;
    await watcher;
    expect(killed).toBe(true);
    expect((await a.exited).signal).toBe('SIGKILL');
    expect(seen).toEqual([]);
    expect(await violations()).toEqual([]);
    // Leases A issued and nobody voted on stay open until they expire; every solution is at its target counting them.
    const loads = (await pool.query<{ load: number }>('SELECT load FROM solutions')).rows;
    expect(loads.every((row) => row.load === TARGET)).toBe(true);
    expect(acknowledged.length).toBeGreaterThan(killAfter);

    for (const vote of acknowledged) {
      const stored = await pool.query('SELECT solution_id, value FROM ratings WHERE task_id = $1', [vote.taskId]);
      expect(stored.rows).toEqual([{ solution_id: vote.solutionId, value: vote.value }]);
    }
    const recounted = await pool.query<{ id: number; vote_sum: number; vote_count: number; sum: number; count: number }>(
      `SELECT s.id, s.vote_sum, s.vote_count, coalesce(sum(r.value), 0) AS sum, count(r.id) AS count
       FROM solutions s LEFT JOIN ratings r ON r.solution_id = s.id AND r.gold = 0 GROUP BY s.id ORDER BY s.id`,
    );
    expect(recounted.rows).toHaveLength(SOLUTIONS);
    for (const row of recounted.rows) expect([row.vote_sum, row.vote_count]).toEqual([row.sum, row.count]);

    // A restarted A beside B: one more batch of votes is fitted once by one of them, not once per instance.
    const c = await start();
    await fitted();
    const before = Number(await meta(FIT_COUNT_KEY));
    const extra = await post(`${c.url}/api/raters`);
    const auth = `Bearer ${((await extra.json()) as { token: string }).token}`;
    const fresh = await insertSolution(new PgStore(pool), { fitness: SOLUTIONS });
    const task = await post(`${b.url}/api/tasks`, auth);
    expect(task.status).toBe(201);
    const { taskId, solutionId } = (await task.json()) as { taskId: number; solutionId: number };
    expect(solutionId).toBe(fresh);
    expect((await post(`${c.url}/api/tasks/${taskId}/rating`, auth, { value: 1 })).status).toBe(201);
    await fitted();
    // Both instances' timers tick every second; three periods more show no second fit of the same batch (an absence: nothing to await).
    await delay(3000);
    expect(Number(await meta(FIT_COUNT_KEY))).toBe(before + 1);
    for (const server of [b, c]) {
      server.child.kill('SIGTERM');
      expect((await server.exited).code).toBe(0);
    }
  }, 180_000);

  it('share the rate limits: a rater-creation budget of 3 per IP is 3 across both instances, not 3 each', async () => {
    const [a, b] = await Promise.all([start({ CROWDANIM_RATE_RATER_CREATION: '3' }), start({ CROWDANIM_RATE_RATER_CREATION: '3' })]);
    const statuses: number[] = [];
    for (const server of [a, b, a, b]) statuses.push((await post(`${server.url}/api/raters`)).status);
    // One bucket per limiter and IP, in the database (the first test ran with this limit off, so it starts full).
    expect(statuses).toEqual([201, 201, 201, 429]);
    const limited = await post(`${b.url}/api/raters`);
    expect(limited.status).toBe(429);
    expect(Number(limited.headers.get('retry-after'))).toBeGreaterThan(0);
  });

  it('with CROWDANIM_REDIS_URL, share the rate limits through Redis instead', async () => {
    const redis = await startRedis();
    try {
      const env = { CROWDANIM_RATE_RATER_CREATION: '2', CROWDANIM_REDIS_URL: redis.url };
      const [a, b] = await Promise.all([start(env), start(env)]);
      const buckets = async () => (await pool.query("SELECT key, tokens, updated_at FROM rate_limits WHERE key LIKE 'raterCreation:%' ORDER BY key")).rows;
      const inDatabase = await buckets();
      const statuses: number[] = [];
      for (const server of [b, a, b]) statuses.push((await post(`${server.url}/api/raters`)).status);
      expect(statuses).toEqual([201, 201, 429]);
      // Not the database's buckets: they did not move.
      expect(await buckets()).toEqual(inDatabase);
    } finally {
      for (const server of running.splice(0)) {
        server.child.kill('SIGTERM');
        await server.exited;
      }
      await redis.stop();
    }
  });
});
