import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { newToken } from '../services/tokens.js';
import { errorCode, insertSolution, makeApp, newRater, snapshot, type Harness, forEachEngine } from '../test-support/harness.js';

type TaskBody = { taskId: number; solutionId: number; expiresAt: string };

async function ask(h: Harness, auth: string) {
  return request(h.app).post('/api/tasks').set('Authorization', auth);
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
      const open = new Map<string, TaskBody>();
      let seed = 12345;
      const random = () => ((seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
      for (let step = 0; step < 300; step++) {
        const rater = raters[Math.floor(random() * raters.length)]!;
        const roll = random();
        if (roll < 0.45) {
          const res = await ask(h, rater.auth);
          if (res.status === 201) open.set(rater.raterId, res.body as TaskBody);
        } else if (roll < 0.9) {
          const task = open.get(rater.raterId);
          if (task) {
            const res = await vote(h, rater.auth, task.taskId, random() < 0.5 ? 0 : 1);
            expect([201, 409]).toContain(res.status);
            open.delete(rater.raterId);
          }
        } else {
          h.clock.advance(31_000);
        }
        // The sweep runs on the next assignment; expired-but-unswept leases may still be counted, never fewer.
        for (const l of await loads(h)) {
          expect(l.votes + l.leases).toBeLessThanOrEqual(target);
          expect(l.leases).toBe(l.openTasks);
        }
      }
      const perRater = (await h.all('SELECT rater_id, solution_id, count(*) AS n FROM ratings GROUP BY 1, 2 HAVING count(*) > 1'));
      expect(perRater).toEqual([]);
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
