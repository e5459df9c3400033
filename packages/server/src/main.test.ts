import { request as httpRequest } from 'node:http';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import Database from 'better-sqlite3';
import { afterEach, describe, expect, it } from 'vitest';
import { readDemoSet } from './demo/load.js';
import { recount, sqliteSql } from './test-support/harness.js';
import { runServer, startServerProcess, type ServerProcess } from './test-support/spawn.js';
import { uploadFixture } from './test-support/upload-fixture.js';

const running: ServerProcess[] = [];
afterEach(() => {
  for (const server of running.splice(0)) if (server.child.exitCode === null && server.child.signalCode === null) server.child.kill('SIGKILL');
});

async function start(args: string[], env: Record<string, string>): Promise<ServerProcess> {
  const server = await startServerProcess(args, env);
  running.push(server);
  return server;
}

const tempDb = () => join(mkdtempSync(join(tmpdir(), 'crowdanim-main-')), 'crowd.db');

async function post(url: string, auth?: string, body?: unknown): Promise<Response> {
  return fetch(url, {
    method: 'POST',
    headers: { ...(auth ? { authorization: auth } : {}), ...(body !== undefined ? { 'content-type': 'application/json' } : {}) },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
}

async function newRater(url: string): Promise<string> {
  const res = await post(`${url}/api/raters`);
  expect(res.status).toBe(201);
  return `Bearer ${((await res.json()) as { token: string }).token}`;
}

describe('the server command', () => {
  it('exits with code 2 and names the variable on bad settings', async () => {
    const bad = runServer([], { CROWDANIM_LEASE_S: 'soon' });
    expect((await bad.exited).code).toBe(2);
    expect(bad.out.stderr).toContain('CROWDANIM_LEASE_S="soon"');
    const flag = runServer(['--dbfile', 'x.db'], {});
    expect((await flag.exited).code).toBe(2);
    expect(flag.out.stderr).toContain('unknown argument "--dbfile"');
  });

  it('exits 1 with one line naming the PostgreSQL URL, without its password, when the database is unreachable', async () => {
    const down = runServer([], { CROWDANIM_DB: 'postgres://crowd:hunter2@127.0.0.1:1/crowd' });
    expect((await down.exited).code).toBe(1);
    const said = down.out.stderr.split('\n').filter((line) => line.startsWith('crowdanim server:'));
    expect(said).toEqual(['crowdanim server: could not start: cannot reach PostgreSQL at postgres://crowd:***@127.0.0.1:1/crowd (ECONNREFUSED): start it, or check CROWDANIM_DB']);
    expect(down.out.stderr + down.out.stdout).not.toContain('hunter2');
  });

  it('starts on an empty database with the demo set, serves the API and a page, and stops on SIGTERM after finishing in-flight requests', async () => {
    const db = tempDb();
    const server = await start(['--db', db], {});
    const health = await fetch(`${server.url}/api/health`);
    expect(await health.json()).toEqual({ ok: true, version: '0.1.0' });
    const stats = (await (await fetch(`${server.url}/api/stats`)).json()) as { solutions: number };
    expect(stats.solutions).toBe(readDemoSet().solutions.length);
    const page = await fetch(`${server.url}/`);
    expect(page.status).toBe(200);
    expect(page.headers.get('content-type')).toContain('text/html');

    // An upload whose headers the server has read (it answered 100 Continue) when SIGTERM arrives.
    const auth = await newRater(server.url);
    const fixture = uploadFixture(5);
    const body = JSON.stringify({ config: fixture.config, genome: fixture.genome, fitness: fixture.fitness });
    const response = new Promise<{ status: number; body: string }>((resolve, reject) => {
      const req = httpRequest(`${server.url}/api/solutions`, {
        method: 'POST',
        headers: { authorization: auth, 'content-type': 'application/json', 'content-length': Buffer.byteLength(body), expect: '100-continue' },
      });
      req.on('continue', () => {
        server.child.kill('SIGTERM');
        req.end(body);
      });
      req.on('response', (res) => {
        let text = '';
        res.setEncoding('utf8').on('data', (c: string) => (text += c));
        res.on('end', () => resolve({ status: res.statusCode ?? 0, body: text }));
      });
      req.on('error', reject);
    });
    const answer = await response;
    expect(answer.status).toBe(201);
    const exit = await server.exited;
    expect(exit).toEqual({ code: 0, signal: null });
    expect(server.stdout()).toContain('crowdanim server stopped');

    const check = new Database(db, { readonly: true });
    expect(check.pragma('integrity_check', { simple: true })).toBe('ok');
    expect(check.prepare('SELECT count(*) FROM solutions').pluck().get()).toBe(stats.solutions + 1);
    check.close();
  });

  it('keeps every acknowledged vote through SIGKILL and a restart', async () => {
    const db = tempDb();
    const first = await start(['--db', db], { CROWDANIM_RATE_IP: '0' });
    const raters = await Promise.all(Array.from({ length: 24 }, () => newRater(first.url)));
    const acknowledged: { taskId: number; solutionId: number; value: number }[] = [];
    let killed = false;
    const enough = 45;
    await Promise.all(
      raters.map(async (auth, r) => {
        try {
          for (let round = 0; !killed; round++) {
            const task = await post(`${first.url}/api/tasks`, auth);
            if (task.status === 204) return;
            const { taskId, solutionId } = (await task.json()) as { taskId: number; solutionId: number };
            const value = (r * 7 + round) % 2;
            const voted = await post(`${first.url}/api/tasks/${taskId}/rating`, auth, { value });
            if (voted.status !== 201) throw new Error(`vote answered ${voted.status}`);
            await voted.json();
            acknowledged.push({ taskId, solutionId, value });
            if (acknowledged.length >= enough && !killed) {
              killed = true;
              first.child.kill('SIGKILL');
            }
          }
        } catch (error) {
          // Requests in flight when the process died fail; only acknowledged votes count.
          if (!killed) throw error;
        }
      }),
    );
    expect(killed).toBe(true);
    expect((await first.exited).signal).toBe('SIGKILL');
    expect(acknowledged.length).toBeGreaterThanOrEqual(enough);

    const second = await start(['--db', db], {});
    const health = await fetch(`${second.url}/api/health`);
    expect(health.status).toBe(200);
    const check = new Database(db, { readonly: true });
    expect(check.pragma('integrity_check', { simple: true })).toBe('ok');
    const stored = check.prepare('SELECT solution_id, value FROM ratings WHERE task_id = ?');
    for (const vote of acknowledged) {
      expect(stored.get(vote.taskId)).toEqual({ solution_id: vote.solutionId, value: vote.value });
    }
    for (const row of await recount(sqliteSql(check))) expect(row.stored).toEqual(row.counted);
    // The demo set is not loaded twice.
    expect(check.prepare("SELECT count(*) FROM solutions WHERE source = 'demo'").pluck().get()).toBe(readDemoSet().solutions.length);
    check.close();
    second.child.kill('SIGTERM');
    expect((await second.exited).code).toBe(0);
  });
});
