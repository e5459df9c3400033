/**
 * PostgreSQL restarted under load (`pg_ctl restart -m fast`, which ends
 * every session): the server command keeps running, answers what it cannot
 * do meanwhile with 503 and Retry-After (never a 500, never a hang),
 * reconnects by itself, and every vote it acknowledged is stored.
 */
import { setTimeout as delay } from 'node:timers/promises';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createPgPool } from './db/pg/pool.js';
import { startPostgres, type PostgresProcess } from './test-support/postgres-server.js';
import { startServerProcess, type ServerProcess } from './test-support/spawn.js';

const RATERS = 40;
/** Each request gives up after this long: a hang fails the test. */
const REQUEST_TIMEOUT_MS = 15_000;

let postgres: PostgresProcess;
let server: ServerProcess | undefined;
beforeAll(async () => {
  // A server of its own: the restart ends every session on it.
  postgres = await startPostgres();
});
afterAll(async () => {
  if (server && server.child.exitCode === null && server.child.signalCode === null) server.child.kill('SIGKILL');
  await postgres.stop();
});

/** A count that can be awaited: `atLeast(n)` resolves once it has reached n. */
class Counter {
  value = 0;
  private waiters: { n: number; resolve: () => void }[] = [];
  add(): void {
    this.value++;
    this.waiters = this.waiters.filter((w) => (this.value >= w.n ? (w.resolve(), false) : true));
  }
  atLeast(n: number): Promise<void> {
    return this.value >= n ? Promise.resolve() : new Promise((resolve) => this.waiters.push({ n, resolve }));
  }
}

interface Answer {
  status: number;
  retryAfter: string | null;
  body: unknown;
}

async function call(method: string, url: string, auth?: string, body?: unknown): Promise<Answer> {
  const res = await fetch(url, {
    method,
    headers: { ...(auth ? { authorization: auth } : {}), ...(body !== undefined ? { 'content-type': 'application/json' } : {}) },
    body: body === undefined ? undefined : JSON.stringify(body),
    signal: AbortSignal.timeout(REQUEST_TIMEOUT_MS),
  });
  const text = await res.text();
  return { status: res.status, retryAfter: res.headers.get('retry-after'), body: text === '' ? null : (JSON.parse(text) as unknown) };
}

describe('PostgreSQL restarted under 40 raters', () => {
  it('answers 503 with Retry-After meanwhile, reconnects by itself and loses no acknowledged vote', async () => {
    server = await startServerProcess([], {
      CROWDANIM_DB: postgres.url,
      CROWDANIM_TARGET_VOTES: '40',
      CROWDANIM_GOLD_RATE: '0',
      CROWDANIM_RATE_IP: '0',
      CROWDANIM_RATE_RATER: '0',
      CROWDANIM_RATE_RATER_CREATION: '0',
      CROWDANIM_CRITIC_RETRAIN_RATINGS: '0',
    });
    const base = server.url;
    const raters = await Promise.all(
      Array.from({ length: RATERS }, async () => {
        const made = await call('POST', `${base}/api/raters`);
        expect(made.status).toBe(201);
        return `Bearer ${(made.body as { token: string }).token}`;
      }),
    );
    const answers: { what: string; answer: Answer; phase: 'before' | 'during' | 'after' }[] = [];
    const acknowledged: number[] = [];
    let phase: 'before' | 'during' | 'after' = 'before';
    let stop = false;
    const votes = new Counter();
    const votesAfter = new Counter();
    const load = Promise.all(
      raters.map(async (auth) => {
        while (!stop) {
          const task = await call('POST', `${base}/api/tasks`, auth);
          answers.push({ what: 'lease', answer: task, phase });
          if (task.status === 204) break;
          if (task.status !== 201) {
            // A client honours Retry-After (here a tenth of it, to keep the test short).
            await delay(Number(task.retryAfter ?? 1) * 100);
            continue;
          }
          const { taskId } = task.body as { taskId: number };
          const vote = await call('POST', `${base}/api/tasks/${taskId}/rating`, auth, { value: 1 });
          answers.push({ what: 'vote', answer: vote, phase });
          if (vote.status === 201) {
            acknowledged.push(taskId);
            votes.add();
            if (phase === 'after') votesAfter.add();
          }
        }
      }),
    );
    // Load first, then the restart in the middle of it, then load again until every rater has voted after it.
    await votes.atLeast(60);
    phase = 'during';
    await postgres.restart();
    phase = 'after';
    const running = server;
    await Promise.race([
      votesAfter.atLeast(RATERS),
      running.exited.then(() => Promise.reject(new Error(`the server exited after the restart:\n${running.stderr().slice(-3000)}`))),
    ]);
    stop = true;
    await load;

    expect(server.child.exitCode).toBeNull();
    const statuses = new Set(answers.map(({ answer }) => answer.status));
    // 409: a vote answered 503 whose commit had gone through is "already rated" when asked again; nothing here asks again.
    expect([...statuses].filter((status) => ![201, 204, 503].includes(status))).toEqual([]);
    const unavailable = answers.filter(({ answer }) => answer.status === 503);
    // 40 raters asking all the time: some asked while the server was down.
    expect(unavailable.length).toBeGreaterThan(0);
    console.log(`pg restart: ${answers.length} answers, ${unavailable.length} of them 503, ${acknowledged.length} votes acknowledged`);
    for (const { answer } of unavailable) {
      expect(answer.retryAfter).toMatch(/^[1-9][0-9]*$/);
      expect(answer.body).toMatchObject({ error: { code: 'database_unavailable' } });
    }
    expect(answers.filter(({ answer, phase }) => phase === 'after' && answer.status === 201).length).toBeGreaterThanOrEqual(RATERS);

    const pool = createPgPool(postgres.url, { max: 1 });
    try {
      const stored = new Set((await pool.query<{ task_id: number }>('SELECT task_id FROM ratings')).rows.map((row) => row.task_id));
      expect(acknowledged.filter((taskId) => !stored.has(taskId))).toEqual([]);
      // The aggregates equal a recount of the stored votes.
      const drift = await pool.query(
        `SELECT s.id FROM solutions s LEFT JOIN (SELECT solution_id, count(*)::int AS n, sum(value)::int AS v FROM ratings WHERE gold = 0 GROUP BY solution_id) r ON r.solution_id = s.id
         WHERE s.vote_count <> coalesce(r.n, 0) OR s.vote_sum <> coalesce(r.v, 0)`,
      );
      expect(drift.rows).toEqual([]);
    } finally {
      await pool.end();
    }
  });
});
