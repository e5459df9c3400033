import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { newToken } from '../services/tokens.js';
import { errorCode, insertSolution, makeApp, newRater, snapshot, type Harness, forEachEngine } from '../test-support/harness.js';

type TaskBody = { taskId: number; solutionId: number; expiresAt: string };

async function ask(h: Harness, auth: string) {
  return request(h.app).post('/api/tasks').set('Authorization', auth);
}

async function release(h: Harness, auth: string, taskId: number) {
  return request(h.app).post(`/api/tasks/${taskId}/release`).set('Authorization', auth);
}

/** The task after the rater's open one (POST /api/tasks?ahead=1). */
async function askAhead(h: Harness, auth: string) {
  return request(h.app).post('/api/tasks?ahead=1').set('Authorization', auth);
}

async function vote(h: Harness, auth: string, taskId: number, value: 0 | 1) {
  return request(h.app).post(`/api/tasks/${taskId}/rating`).set('Authorization', auth).send({ value });
}

/** Per solution: votes, the stored open-lease count, and the open tasks actually in the table. */
async function loads(h: Harness) {
  return (await h.all(
      `SELECT s.id, s.vote_count AS votes, s.open_leases AS leases,
        (SELECT count(*) FROM tasks t WHERE t.solution_id = s.id AND t.used = 0 AND t.released = 0) AS "openTasks"
       FROM solutions s ORDER BY s.id`,
    )) as { id: number; votes: number; leases: number; openTasks: number }[];
}

forEachEngine(() => {
  describe('POST /api/tasks', () => {
    it('needs a rater (401)', async () => {
      const h = await makeApp();
      await insertSolution(h.app);
      const before = await snapshot(h);
      expect(errorCode(await request(h.app).post('/api/tasks'))).toBe('unauthorized');
      expect((await request(h.app).post('/api/tasks').set('Authorization', `Bearer ${newToken()}`)).status).toBe(401);
      expect(await snapshot(h)).toEqual(before);
    });

    it('issues a lease, and asking again returns the same open task', async () => {
      const h = await makeApp({ leaseSeconds: 600 });
      const id = await insertSolution(h.app);
      const { auth } = await newRater(h.app);
      const first = await ask(h, auth);
      expect(first.status).toBe(201);
      const task = first.body as TaskBody;
      expect(task.solutionId).toBe(id);
      expect(task.expiresAt).toBe(new Date(h.clock.now() + 600_000).toISOString());
      h.clock.advance(10_000);
      const again = await ask(h, auth);
      expect(again.status).toBe(201);
      expect(again.body).toEqual(task);
      expect(await loads(h)).toEqual([{ id, votes: 0, leases: 1, openTasks: 1 }]);
    });

    it('answers 204 when nothing is left: no solutions, only the rater\'s own, or all rated', async () => {
      const h = await makeApp();
      const a = await newRater(h.app);
      expect((await ask(h, a.auth)).status).toBe(204);
      await insertSolution(h.app, { contributorId: a.raterId });
      expect((await ask(h, a.auth)).status).toBe(204);
      const other = await insertSolution(h.app);
      const task = (await ask(h, a.auth)).body as TaskBody;
      expect(task.solutionId).toBe(other);
      await vote(h, a.auth, task.taskId, 1);
      expect((await ask(h, a.auth)).status).toBe(204);
    });

    it('gives the solution with the fewest votes plus open leases first', async () => {
      const h = await makeApp();
      const s1 = await insertSolution(h.app);
      const s2 = await insertSolution(h.app);
      const s3 = await insertSolution(h.app);
      const r1 = await newRater(h.app);
      const r2 = await newRater(h.app);
      const r3 = await newRater(h.app);
      const t1 = (await ask(h, r1.auth)).body as TaskBody;
      const t2 = (await ask(h, r2.auth)).body as TaskBody;
      const t3 = (await ask(h, r3.auth)).body as TaskBody;
      // Three raters, three solutions at load 0: each gets a different one.
      expect(new Set([t1.solutionId, t2.solutionId, t3.solutionId])).toEqual(new Set([s1, s2, s3]));
      await vote(h, r1.auth, t1.taskId, 1);
      await vote(h, r2.auth, t2.taskId, 1);
      // r1 has rated t1's solution; of the two left at load 1 it gets one it has not rated.
      const next = (await ask(h, r1.auth)).body as TaskBody;
      expect(next.solutionId).not.toBe(t1.solutionId);
      expect((await loads(h)).every((l) => l.leases === l.openTasks)).toBe(true);
    });

    it('breaks ties at random', async () => {
      const h = await makeApp({ leaseSeconds: 1 });
      const ids = [await insertSolution(h.app), await insertSolution(h.app), await insertSolution(h.app), await insertSolution(h.app)];
      const counts = new Map(ids.map((id) => [id, 0]));
      const { auth } = await newRater(h.app);
      for (let i = 0; i < 200; i++) {
        const task = (await ask(h, auth)).body as TaskBody;
        counts.set(task.solutionId, counts.get(task.solutionId)! + 1);
        h.clock.advance(1000); // the lease expires; every load is 0 again
      }
      // Uniform would be 50 each; a fixed order would give one of them all 200.
      for (const count of counts.values()) expect(count).toBeGreaterThan(20);
    });

    it('never lets votes plus open leases exceed the target', async () => {
      const h = await makeApp({ targetVotes: 2 });
      const id = await insertSolution(h.app);
      const raters = [await newRater(h.app), await newRater(h.app), await newRater(h.app)];
      const t0 = (await ask(h, raters[0]!.auth)).body as TaskBody;
      const t1 = (await ask(h, raters[1]!.auth)).body as TaskBody;
      expect([t0.solutionId, t1.solutionId]).toEqual([id, id]);
      expect((await ask(h, raters[2]!.auth)).status).toBe(204);
      await vote(h, raters[0]!.auth, t0.taskId, 1);
      await vote(h, raters[1]!.auth, t1.taskId, 0);
      expect((await ask(h, raters[2]!.auth)).status).toBe(204);
      expect(await loads(h)).toEqual([{ id, votes: 2, leases: 0, openTasks: 0 }]);
      expect((await request(h.app).get('/api/stats')).body).toMatchObject({ solutions: 1, ratings: 2, complete: 1, openTasks: 0 });
    });

    it('hands an expired lease back: the slot goes to another rater, and the old task is 409 task_expired', async () => {
      const h = await makeApp({ targetVotes: 1, leaseSeconds: 60 });
      const id = await insertSolution(h.app);
      const slow = await newRater(h.app);
      const quick = await newRater(h.app);
      const stale = (await ask(h, slow.auth)).body as TaskBody;
      expect((await ask(h, quick.auth)).status).toBe(204);
      h.clock.advance(60_000);
      const fresh = (await ask(h, quick.auth)).body as TaskBody;
      expect(fresh.solutionId).toBe(id);
      expect(await loads(h)).toEqual([{ id, votes: 0, leases: 1, openTasks: 1 }]);

      const before = await snapshot(h);
      const late = await vote(h, slow.auth, stale.taskId, 1);
      expect(late.status).toBe(409);
      expect(errorCode(late)).toBe('task_expired');
      expect(await snapshot(h)).toEqual(before);
      expect((await vote(h, quick.auth, fresh.taskId, 1)).status).toBe(201);
    });

    it('keeps the invariants through a random mix of asking, voting and expiring', async () => {
      const target = 3;
      const h = await makeApp({ targetVotes: target, leaseSeconds: 30 });
      for (let i = 0; i < 5; i++) await insertSolution(h.app);
      const raters = await Promise.all(Array.from({ length: 8 }, () => newRater(h.app)));
      // Per rater, the tasks it was given (plain or ahead) and has not answered yet.
      const open = new Map<string, TaskBody[]>();
      let seed = 12345;
      const random = () => ((seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
      for (let step = 0; step < 300; step++) {
        const rater = raters[Math.floor(random() * raters.length)]!;
        const mine = open.get(rater.raterId) ?? [];
        const roll = random();
        if (roll < 0.45) {
          const res = await (roll < 0.2 ? askAhead(h, rater.auth) : ask(h, rater.auth));
          const task = res.body as TaskBody;
          if (res.status === 201 && !mine.some((t) => t.taskId === task.taskId)) open.set(rater.raterId, [...mine, task]);
        } else if (roll < 0.9) {
          const task = mine[Math.floor(random() * mine.length)];
          if (task) {
            // Mostly votes; now and then the rater hands the task back instead.
            if (roll < 0.8) expect([201, 409]).toContain((await vote(h, rater.auth, task.taskId, random() < 0.5 ? 0 : 1)).status);
            else expect((await release(h, rater.auth, task.taskId)).status).toBe(204);
            open.set(rater.raterId, mine.filter((t) => t !== task));
          }
        } else {
          h.clock.advance(31_000);
        }
        // The sweep runs on the next assignment; expired-but-unswept leases may still be counted, never fewer.
        for (const l of await loads(h)) {
          expect(l.votes + l.leases).toBeLessThanOrEqual(target);
          expect(l.leases).toBe(l.openTasks);
        }
        // At most two open tasks per rater, never two on one solution.
        const crowded = await h.all(
          `SELECT rater_id, count(*) AS n, count(DISTINCT solution_id) AS solutions FROM tasks
           WHERE used = 0 AND released = 0 AND expires_at > ? GROUP BY rater_id HAVING count(*) > 2 OR count(*) <> count(DISTINCT solution_id)`,
          h.clock.now(),
        );
        expect(crowded).toEqual([]);
      }
      const perRater = (await h.all('SELECT rater_id, solution_id, count(*) AS n FROM ratings GROUP BY 1, 2 HAVING count(*) > 1'));
      expect(perRater).toEqual([]);
    });
  });

  describe('POST /api/tasks?ahead=1', () => {
    it('gives a second open task on another solution; the plain call keeps giving the older one', async () => {
      const h = await makeApp();
      const ids = [await insertSolution(h.app), await insertSolution(h.app), await insertSolution(h.app)];
      const { auth } = await newRater(h.app);
      const current = (await ask(h, auth)).body as TaskBody;
      const ahead = await askAhead(h, auth);
      expect(ahead.status).toBe(201);
      const next = ahead.body as TaskBody;
      expect(next.taskId).not.toBe(current.taskId);
      expect(next.solutionId).not.toBe(current.solutionId);
      expect(ids).toContain(current.solutionId);
      expect(ids).toContain(next.solutionId);
      // Asking again changes nothing: at most two open tasks per rater.
      expect((await askAhead(h, auth)).body).toEqual(next);
      expect((await ask(h, auth)).body).toEqual(current);
      expect((await h.one('SELECT count(*) AS n FROM tasks WHERE used = 0 AND released = 0'))).toEqual({ n: 2 });
      for (const l of await loads(h)) expect(l.leases).toBe(l.openTasks);
    });

    it('after a vote the task fetched ahead is the current one, and the next ahead is a third solution', async () => {
      const h = await makeApp();
      const ids = [await insertSolution(h.app), await insertSolution(h.app), await insertSolution(h.app)];
      const { auth } = await newRater(h.app);
      const current = (await ask(h, auth)).body as TaskBody;
      const next = (await askAhead(h, auth)).body as TaskBody;
      expect((await vote(h, auth, current.taskId, 1)).status).toBe(201);
      expect((await ask(h, auth)).body).toEqual(next);
      const after = (await askAhead(h, auth)).body as TaskBody;
      expect(new Set([current.solutionId, next.solutionId, after.solutionId])).toEqual(new Set(ids));
      // Either open task may be answered first.
      expect((await vote(h, auth, after.taskId, 0)).status).toBe(201);
      expect((await vote(h, auth, next.taskId, 1)).status).toBe(201);
      expect((await ask(h, auth)).status).toBe(204);
      expect((await askAhead(h, auth)).status).toBe(204);
      expect(await loads(h)).toEqual(ids.map((id) => ({ id, votes: 1, leases: 0, openTasks: 0 })));
    });

    it('answers 204 when the open task holds the only solution left, and gives the first task when none is open', async () => {
      const h = await makeApp();
      const only = await insertSolution(h.app);
      const { auth } = await newRater(h.app);
      const first = await askAhead(h, auth);
      expect(first.status).toBe(201);
      expect((first.body as TaskBody).solutionId).toBe(only);
      expect((await ask(h, auth)).body).toEqual(first.body);
      expect((await askAhead(h, auth)).status).toBe(204);
      expect(await loads(h)).toEqual([{ id: only, votes: 0, leases: 1, openTasks: 1 }]);
    });

    it('never gives the open gold check again as the task ahead', async () => {
      const admin = 'ahead-admin-token-0123456789abcdef';
      const h = await makeApp({ goldRate: 1, adminToken: admin });
      const golds = [await insertSolution(h.app), await insertSolution(h.app)];
      for (const id of golds) {
        await request(h.app).post(`/api/admin/solutions/${id}/gold`).set('Authorization', `Bearer ${admin}`).send({ label: 'good' }).expect(200);
      }
      const real = await insertSolution(h.app);
      const { auth } = await newRater(h.app);
      const current = (await ask(h, auth)).body as TaskBody;
      const next = (await askAhead(h, auth)).body as TaskBody;
      expect(golds).toContain(current.solutionId);
      expect(golds).toContain(next.solutionId);
      expect(next.solutionId).not.toBe(current.solutionId);
      expect(await loads(h)).toContainEqual({ id: real, votes: 0, leases: 0, openTasks: 0 });
    });

    it('refuses another value of ahead (400) and stores nothing', async () => {
      const h = await makeApp();
      await insertSolution(h.app);
      const { auth } = await newRater(h.app);
      const before = await snapshot(h);
      const res = await request(h.app).post('/api/tasks?ahead=yes').set('Authorization', auth);
      expect(res.status).toBe(400);
      expect(errorCode(res)).toBe('invalid_request');
      expect((res.body as { error: { message: string } }).error.message).toMatch(/ahead/);
      expect(await snapshot(h)).toEqual(before);
    });
  });

  describe('POST /api/tasks/:taskId/release', () => {
    it('hands the slot back at once: another rater gets the solution, and the released task cannot be rated', async () => {
      const h = await makeApp({ targetVotes: 1, leaseSeconds: 600 });
      const id = await insertSolution(h.app);
      const leaving = await newRater(h.app);
      const waiting = await newRater(h.app);
      const task = (await ask(h, leaving.auth)).body as TaskBody;
      expect((await ask(h, waiting.auth)).status).toBe(204);
      expect((await release(h, leaving.auth, task.taskId)).status).toBe(204);
      expect(await loads(h)).toEqual([{ id, votes: 0, leases: 0, openTasks: 0 }]);
      // Twice is no error, and changes nothing.
      expect((await release(h, leaving.auth, task.taskId)).status).toBe(204);
      const taken = (await ask(h, waiting.auth)).body as TaskBody;
      expect(taken.solutionId).toBe(id);
      const late = await vote(h, leaving.auth, task.taskId, 1);
      expect(late.status).toBe(409);
      expect(errorCode(late)).toBe('task_expired');
      // Past the lease's expiry the sweep must not hand the released task back a second time.
      h.clock.advance(600_000);
      await ask(h, leaving.auth);
      for (const l of await loads(h)) expect(l.leases).toBe(l.openTasks);
    });

    it("refuses another rater's task (403), an unknown one (404) and a rated one (409 task_used), changing nothing", async () => {
      const h = await makeApp();
      await insertSolution(h.app);
      const owner = await newRater(h.app);
      const other = await newRater(h.app);
      const task = (await ask(h, owner.auth)).body as TaskBody;
      const before = await snapshot(h);
      expect((await release(h, other.auth, task.taskId)).status).toBe(403);
      const unknown = await release(h, owner.auth, task.taskId + 1000);
      expect(unknown.status).toBe(404);
      expect(errorCode(unknown)).toBe('not_found');
      expect(errorCode(await request(h.app).post(`/api/tasks/${task.taskId}/release`))).toBe('unauthorized');
      expect(await snapshot(h)).toEqual(before);
      expect((await vote(h, owner.auth, task.taskId, 1)).status).toBe(201);
      const rated = await snapshot(h);
      const used = await release(h, owner.auth, task.taskId);
      expect(used.status).toBe(409);
      expect(errorCode(used)).toBe('task_used');
      expect(await snapshot(h)).toEqual(rated);
    });

    it('hands back a task fetched ahead, leaving the current one open', async () => {
      const h = await makeApp();
      await insertSolution(h.app);
      await insertSolution(h.app);
      const { auth } = await newRater(h.app);
      const current = (await ask(h, auth)).body as TaskBody;
      const next = (await askAhead(h, auth)).body as TaskBody;
      expect((await release(h, auth, next.taskId)).status).toBe(204);
      expect((await ask(h, auth)).body).toEqual(current);
      expect(await loads(h)).toContainEqual({ id: next.solutionId, votes: 0, leases: 0, openTasks: 0 });
      expect(await loads(h)).toContainEqual({ id: current.solutionId, votes: 0, leases: 1, openTasks: 1 });
    });
  });

  describe('policy active', () => {
    it("asks first about the solution the critic is least sure of, among equally loaded uncertain ones", async () => {
      const h = await makeApp({ assignment: 'active', targetVotes: 10 });
      const ids = [await insertSolution(h.app), await insertSolution(h.app), await insertSolution(h.app)];
      // Margins |score - 0.5| as pnpm critic:train stores them.
      const margins = [0.4, 0.05, 0.2];
      for (const [i, id] of ids.entries()) await h.run('UPDATE solutions SET critic_margin = ? WHERE id = ?', margins[i], id);
      const order: number[] = [];
      for (let i = 0; i < 3; i++) {
        const rater = await newRater(h.app);
        order.push(((await ask(h, rater.auth)).body as TaskBody).solutionId);
      }
      expect(order).toEqual([ids[1], ids[2], ids[0]]);
    });

    it('prefers uncertain solutions and retires one once its interval excludes 0.5 after 5 votes', async () => {
      const h = await makeApp({ assignment: 'active', targetVotes: 10 });
      const clear = await insertSolution(h.app);
      const raters = await Promise.all(Array.from({ length: 8 }, () => newRater(h.app)));
      // Five votes of 1 on the only solution: the 95% interval is [0.57, 1].
      for (const rater of raters.slice(0, 5)) {
        const task = (await ask(h, rater.auth)).body as TaskBody;
        expect(task.solutionId).toBe(clear);
        expect((await vote(h, rater.auth, task.taskId, 1)).status).toBe(201);
      }
      expect((await ask(h, raters[5]!.auth)).status).toBe(204);
      // A new solution (uncertain: no votes) is served.
      const fresh = await insertSolution(h.app);
      expect(((await ask(h, raters[5]!.auth)).body as TaskBody).solutionId).toBe(fresh);
    });

    it('asks about a split solution before a clear one with fewer votes', async () => {
      const h = await makeApp({ assignment: 'active', targetVotes: 10 });
      const split = await insertSolution(h.app);
      const clear = await insertSolution(h.app);
      const set = 'UPDATE solutions SET vote_sum = ?, vote_count = ?, load = ?, wilson_lower = ?, uncertain = ?, settled = 0 WHERE id = ?';
      await h.run(set, 3, 6, 6, 0.19, 1, split); // 3 of 6: interval spans 0.5
      await h.run(set, 4, 4, 4, 0.51, 0, clear); // 4 of 4: excludes 0.5 but fewer than 5 votes, so not settled
      const rater = await newRater(h.app);
      expect(((await ask(h, rater.auth)).body as TaskBody).solutionId).toBe(split);
    });
  });
});
