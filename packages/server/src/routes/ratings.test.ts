import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { newToken } from '../services/tokens.js';
import { errorCode, insertSolution, makeApp, newRater, recount, snapshot, type Harness, forEachEngine } from '../test-support/harness.js';

type TaskBody = { taskId: number; solutionId: number; expiresAt: string };

async function taskFor(h: Harness, auth: string): Promise<TaskBody> {
  const res = await request(h.app).post('/api/tasks').set('Authorization', auth).expect(201);
  return res.body as TaskBody;
}

async function rejectedVote(h: Harness, auth: string | undefined, taskId: number | string, payload: unknown, status: number, code: string, raw?: string) {
  const before = await snapshot(h);
  let req = request(h.app).post(`/api/tasks/${taskId}/rating`);
  if (auth) req = req.set('Authorization', auth);
  const res = raw !== undefined ? await req.set('Content-Type', 'application/json').send(raw) : await req.send(payload as object);
  expect(res.status).toBe(status);
  expect(errorCode(res)).toBe(code);
  expect(await snapshot(h)).toEqual(before);
  return res;
}

forEachEngine(() => {
  describe('POST /api/tasks/:taskId/rating', () => {
    it('records a vote and answers with the new aggregate', async () => {
      const h = await makeApp();
      const id = await insertSolution(h.app);
      const a = await newRater(h.app);
      const b = await newRater(h.app);
      const c = await newRater(h.app);
      const ta = await taskFor(h, a.auth);
      const first = await request(h.app).post(`/api/tasks/${ta.taskId}/rating`).set('Authorization', a.auth).send({ value: 0 }).expect(201);
      expect(first.body).toEqual({ solutionId: id, average: 0, votes: 1, good: false });
      const tb = await taskFor(h, b.auth);
      const second = await request(h.app).post(`/api/tasks/${tb.taskId}/rating`).set('Authorization', b.auth).send({ value: 1 }).expect(201);
      // 0.5 is good.
      expect(second.body).toEqual({ solutionId: id, average: 0.5, votes: 2, good: true });
      const tc = await taskFor(h, c.auth);
      const third = await request(h.app).post(`/api/tasks/${tc.taskId}/rating`).set('Authorization', c.auth).send({ value: 0 }).expect(201);
      expect(third.body).toEqual({ solutionId: id, average: 1 / 3, votes: 3, good: false });
      expect((await request(h.app).get(`/api/solutions/${id}`)).body).toMatchObject({ average: 1 / 3, votes: 3, good: false });
      expect(await recount(h)).toEqual([{ id, stored: [1, 3], counted: [1, 3] }]);
    });

    describe('rejects, changing nothing', () => {
      it('a value other than 0 or 1, or no value (400 invalid_request)', async () => {
        const h = await makeApp();
        await insertSolution(h.app);
        const a = await newRater(h.app);
        const task = await taskFor(h, a.auth);
        for (const value of [2, -1, 0.5, '1', true, null]) await rejectedVote(h, a.auth, task.taskId, { value }, 400, 'invalid_request');
        await rejectedVote(h, a.auth, task.taskId, {}, 400, 'invalid_request');
        await rejectedVote(h, a.auth, task.taskId, undefined, 400, 'invalid_json', '{"value": 1');
        await rejectedVote(h, a.auth, task.taskId, undefined, 400, 'invalid_json', '1');
      });

      it('a second vote on the same task (409 task_used)', async () => {
        const h = await makeApp();
        await insertSolution(h.app);
        const a = await newRater(h.app);
        const task = await taskFor(h, a.auth);
        await request(h.app).post(`/api/tasks/${task.taskId}/rating`).set('Authorization', a.auth).send({ value: 1 }).expect(201);
        await rejectedVote(h, a.auth, task.taskId, { value: 1 }, 409, 'task_used');
        await rejectedVote(h, a.auth, task.taskId, { value: 0 }, 409, 'task_used');
      });

      it('a task issued to another rater (403 forbidden)', async () => {
        const h = await makeApp();
        await insertSolution(h.app);
        const owner = await newRater(h.app);
        const thief = await newRater(h.app);
        const task = await taskFor(h, owner.auth);
        await rejectedVote(h, thief.auth, task.taskId, { value: 1 }, 403, 'forbidden');
      });

      it('an expired lease (409 task_expired)', async () => {
        const h = await makeApp({ leaseSeconds: 5 });
        await insertSolution(h.app);
        const a = await newRater(h.app);
        const task = await taskFor(h, a.auth);
        h.clock.advance(5_000);
        await rejectedVote(h, a.auth, task.taskId, { value: 1 }, 409, 'task_expired');
      });

      it('no token or a forged one (401), an unknown task (404)', async () => {
        const h = await makeApp();
        await insertSolution(h.app);
        const a = await newRater(h.app);
        const task = await taskFor(h, a.auth);
        await rejectedVote(h, undefined, task.taskId, { value: 1 }, 401, 'unauthorized');
        await rejectedVote(h, `Bearer ${newToken()}`, task.taskId, { value: 1 }, 401, 'unauthorized');
        await rejectedVote(h, a.auth, task.taskId + 100, { value: 1 }, 404, 'not_found');
        await rejectedVote(h, a.auth, 'abc', { value: 1 }, 404, 'not_found');
        await rejectedVote(h, a.auth, '0', { value: 1 }, 404, 'not_found');
      });
    });

    it('many raters voting at once end with aggregates equal to a recount of the ratings table', async () => {
      const h = await makeApp({ targetVotes: 10, rateLimits: { perIp: 0, raterCreation: 0 } });
      for (let i = 0; i < 12; i++) await insertSolution(h.app);
      const server = createServer(h.app);
      await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
      const base = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
      try {
        const raters = await Promise.all(Array.from({ length: 40 }, () => newRater(h.app)));
        let acknowledged = 0;
        // Every rater loops: ask, vote, until nothing is left; all 40 at once over real sockets.
        await Promise.all(
          raters.map(async (rater, r) => {
            for (let round = 0; ; round++) {
              const res = await fetch(`${base}/api/tasks`, { method: 'POST', headers: { authorization: rater.auth } });
              if (res.status === 204) return;
              const task = (await res.json()) as TaskBody;
              const voted = await fetch(`${base}/api/tasks/${task.taskId}/rating`, {
                method: 'POST',
                headers: { authorization: rater.auth, 'content-type': 'application/json' },
                body: JSON.stringify({ value: (r + round) % 2 }),
              });
              expect(voted.status).toBe(201);
              acknowledged++;
            }
          }),
        );
        expect(acknowledged).toBe(120);
        for (const row of await recount(h)) {
          expect(row.stored).toEqual(row.counted);
          expect(row.stored[1]).toBe(10);
        }
        expect((await h.one('SELECT count(*) AS n FROM ratings'))).toEqual({ n: 120 });
        expect((await h.one('SELECT sum(open_leases) AS n FROM solutions'))).toEqual({ n: 0 });
      } finally {
        await new Promise((resolve) => server.close(resolve));
      }
    });
  });
});
