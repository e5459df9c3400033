import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { errorCode, insertSolution, makeApp, newRater, snapshot, type Harness, forEachEngine } from '../test-support/harness.js';

type PairTaskBody = { taskId: number; kind: 'pair'; left: number; right: number; expiresAt: string };
type SingleTaskBody = { taskId: number; solutionId: number; expiresAt: string };
type Tally = { solutionId: number; wins: number; losses: number; ties: number };

const ADMIN = 'pair-admin-token-0123456789';

const ask = (h: Harness, auth: string, query = 'pairs=1') => request(h.app).post(`/api/tasks?${query}`).set('Authorization', auth);
const answer = (h: Harness, auth: string, taskId: number, body: object) => request(h.app).post(`/api/tasks/${taskId}/rating`).set('Authorization', auth).send(body);

/** Per solution: the pair counters and the open pair tasks actually in the table. */
async function pairLoads(h: Harness) {
  return h.all<{ id: number; leases: number; load: number; wins: number; losses: number; ties: number; open: number }>(
    `SELECT s.id, s.pair_leases AS leases, s.pair_load AS load, s.pair_wins AS wins, s.pair_losses AS losses, s.pair_ties AS ties,
       (SELECT count(*) FROM tasks t WHERE (t.solution_id = s.id OR t.other_solution_id = s.id) AND t.other_solution_id IS NOT NULL AND t.used = 0 AND t.released = 0) AS open
     FROM solutions s ORDER BY s.id`,
  );
}

forEachEngine(() => {
  describe('pair tasks', () => {
    it('gives a pair of two solutions of one skeleton, never the rater\'s own, the same pair until answered', async () => {
      const h = await makeApp({ pairShare: 1 });
      const rater = await newRater(h.app);
      await insertSolution(h.app, { contributorId: rater.raterId });
      const a = await insertSolution(h.app);
      const b = await insertSolution(h.app);
      await insertSolution(h.app, { skeleton: 'hopper-v1' });
      const first = await ask(h, rater.auth);
      expect(first.status).toBe(201);
      const task = first.body as PairTaskBody;
      expect(task.kind).toBe('pair');
      expect([task.left, task.right].sort()).toEqual([a, b].sort());
      expect((await ask(h, rater.auth)).body).toEqual(task);
      // Both sides hold a pair lease; the single queue's counters are untouched.
      expect((await pairLoads(h)).filter((r) => r.leases > 0).map((r) => r.id).sort()).toEqual([a, b].sort());
      expect(await h.column('SELECT load FROM solutions ORDER BY id')).toEqual([0, 0, 0, 0]);
    });

    it('gives single tasks only to a client that did not ask for pairs (and not its open pair)', async () => {
      const h = await makeApp({ pairShare: 1 });
      await insertSolution(h.app);
      await insertSolution(h.app);
      const rater = await newRater(h.app);
      expect((await ask(h, rater.auth)).body).toMatchObject({ kind: 'pair' });
      const single = await ask(h, rater.auth, 'ahead=0');
      expect(single.status).toBe(201);
      expect(Object.keys(single.body as object).sort()).toEqual(['expiresAt', 'solutionId', 'taskId']);
    });

    it('falls back to a single task when no pair is left (one solution per skeleton)', async () => {
      const h = await makeApp({ pairShare: 1 });
      const walker = await insertSolution(h.app);
      const hopper = await insertSolution(h.app, { skeleton: 'hopper-v1' });
      const rater = await newRater(h.app);
      const task = (await ask(h, rater.auth)).body as SingleTaskBody;
      expect(task).not.toHaveProperty('kind');
      expect([walker, hopper]).toContain(task.solutionId);
    });

    it('records a choice: tallies on both sides, the leases turned into comparisons, a pair_votes row', async () => {
      const h = await makeApp({ pairShare: 1 });
      await insertSolution(h.app);
      await insertSolution(h.app);
      const rater = await newRater(h.app);
      const task = (await ask(h, rater.auth)).body as PairTaskBody;
      const res = await answer(h, rater.auth, task.taskId, { choice: 'right' });
      expect(res.status).toBe(201);
      const body = res.body as { kind: 'pair'; left: Tally; right: Tally };
      expect(body).toEqual({
        kind: 'pair',
        left: { solutionId: task.left, wins: 0, losses: 1, ties: 0 },
        right: { solutionId: task.right, wins: 1, losses: 0, ties: 0 },
      });
      const loads = await pairLoads(h);
      expect(loads.map((r) => [r.leases, r.load, r.open])).toEqual([
        [0, 1, 0],
        [0, 1, 0],
      ]);
      expect(await h.all('SELECT left_id, right_id, choice, gold FROM pair_votes')).toEqual([{ left_id: task.left, right_id: task.right, choice: 'right', gold: 0 }]);
      // A tie counts once on each side.
      const other = await newRater(h.app);
      const second = (await ask(h, other.auth)).body as PairTaskBody;
      const tie = (await answer(h, other.auth, second.taskId, { choice: 'tie' })).body as { left: Tally };
      expect(tie.left.ties).toBe(1);
      // Answering again is task_used; the same two are never given to this rater again.
      expect(errorCode(await answer(h, rater.auth, task.taskId, { choice: 'left' }))).toBe('task_used');
      const next = await ask(h, rater.auth);
      expect(next.status).toBe(201);
      expect(next.body).not.toHaveProperty('kind');
    });

    it('rejects the wrong kind of vote, an unknown side and a vote with both: 4xx with a code, nothing stored', async () => {
      const h = await makeApp({ pairShare: 1 });
      await insertSolution(h.app);
      await insertSolution(h.app);
      const rater = await newRater(h.app);
      const pair = (await ask(h, rater.auth)).body as PairTaskBody;
      const single = (await ask(h, rater.auth, 'ahead=0')).body as SingleTaskBody;
      const before = await snapshot(h);
      const wrongValue = await answer(h, rater.auth, pair.taskId, { value: 1 });
      expect([wrongValue.status, errorCode(wrongValue)]).toEqual([409, 'wrong_task_kind']);
      expect((wrongValue.body as { error: { message: string } }).error.message).toContain('choice');
      const wrongChoice = await answer(h, rater.auth, single.taskId, { choice: 'left' });
      expect([wrongChoice.status, errorCode(wrongChoice)]).toEqual([409, 'wrong_task_kind']);
      for (const body of [{ choice: 'up' }, { choice: 'left', value: 1 }, {}, { choice: 'left', glitch: true }]) {
        const res = await answer(h, rater.auth, pair.taskId, body);
        expect([res.status, errorCode(res)], JSON.stringify(body)).toEqual([400, 'invalid_request']);
      }
      expect(await snapshot(h)).toEqual(before);
    });

    it('fetches the next task ahead on other solutions than the pair shown', async () => {
      const h = await makeApp({ pairShare: 1 });
      for (let i = 0; i < 4; i++) await insertSolution(h.app);
      const rater = await newRater(h.app);
      const shown = (await ask(h, rater.auth)).body as PairTaskBody;
      const ahead = (await ask(h, rater.auth, 'pairs=1&ahead=1')).body as PairTaskBody;
      expect(ahead.taskId).not.toBe(shown.taskId);
      expect([ahead.left, ahead.right]).not.toContain(shown.left);
      expect([ahead.left, ahead.right]).not.toContain(shown.right);
    });

    it('hands a released or expired pair lease back on both sides', async () => {
      const h = await makeApp({ pairShare: 1, leaseSeconds: 60 });
      await insertSolution(h.app);
      await insertSolution(h.app);
      const rater = await newRater(h.app);
      const task = (await ask(h, rater.auth)).body as PairTaskBody;
      expect((await request(h.app).post(`/api/tasks/${task.taskId}/release`).set('Authorization', rater.auth)).status).toBe(204);
      expect((await pairLoads(h)).map((r) => [r.leases, r.load])).toEqual([
        [0, 0],
        [0, 0],
      ]);
      const other = await newRater(h.app);
      await ask(h, other.auth);
      h.clock.advance(61_000);
      // The next lease sweeps the expired one first.
      const third = await newRater(h.app);
      expect((await ask(h, third.auth)).body).toMatchObject({ kind: 'pair' });
      expect((await pairLoads(h)).map((r) => [r.leases, r.load, r.open])).toEqual([
        [1, 1, 1],
        [1, 1, 1],
      ]);
    });

    it('respects the votes target: no solution is compared past it', async () => {
      const h = await makeApp({ pairShare: 1, targetVotes: 1 });
      await insertSolution(h.app);
      await insertSolution(h.app);
      const first = await newRater(h.app);
      expect((await ask(h, first.auth)).body).toMatchObject({ kind: 'pair' });
      const second = await newRater(h.app);
      // Both sides are at the target: a single task instead.
      expect((await ask(h, second.auth)).body).not.toHaveProperty('kind');
    });

    it('mixes pairs and single tasks at CROWDANIM_PAIR_SHARE', async () => {
      const h = await makeApp({ pairShare: 0.5, targetVotes: 1000 });
      for (let i = 0; i < 12; i++) await insertSolution(h.app);
      const rater = await newRater(h.app);
      let pairs = 0;
      for (let i = 0; i < 60; i++) {
        const task = (await ask(h, rater.auth)).body as { taskId: number; kind?: string };
        if (task.kind === 'pair') pairs++;
        // Handed back, so the next ask draws a new task.
        await request(h.app).post(`/api/tasks/${task.taskId}/release`).set('Authorization', rater.auth).expect(204);
      }
      expect(pairs).toBeGreaterThan(12);
      expect(pairs).toBeLessThan(48);
    });

    it('gives gold pairs (a poor gold against a good one) that score the rater and leave the tallies alone', async () => {
      const h = await makeApp({ pairShare: 1, goldRate: 1 });
      await insertSolution(h.app);
      await insertSolution(h.app);
      const poor = await insertSolution(h.app);
      const good = await insertSolution(h.app);
      await h.run('UPDATE solutions SET gold = 0 WHERE id = ?', poor);
      await h.run('UPDATE solutions SET gold = 1 WHERE id = ?', good);
      const rater = await newRater(h.app);
      const task = (await ask(h, rater.auth)).body as PairTaskBody;
      expect([task.left, task.right].sort()).toEqual([poor, good].sort());
      await answer(h, rater.auth, task.taskId, { choice: task.left === good ? 'left' : 'right' });
      expect(await h.all('SELECT gold FROM pair_votes')).toEqual([{ gold: 1 }]);
      expect((await pairLoads(h)).every((r) => r.wins + r.losses + r.ties + r.leases === 0)).toBe(true);
    });

    it('counts gold pair answers in the rater\'s gold accuracy, and a rater who keeps choosing the poor one is down-weighted', async () => {
      const h = await makeApp({ pairShare: 1, goldRate: 1, adminToken: ADMIN });
      for (let i = 0; i < 4; i++) await insertSolution(h.app);
      const golds: number[] = [];
      for (const gold of [0, 0, 1, 1]) {
        const id = await insertSolution(h.app);
        await h.run('UPDATE solutions SET gold = ? WHERE id = ?', gold, id);
        golds.push(id);
      }
      const good = new Set(golds.slice(2));
      const rater = await newRater(h.app);
      for (let i = 0; i < 3; i++) {
        const task = (await ask(h, rater.auth)).body as PairTaskBody;
        expect(golds).toContain(task.left);
        // Always the poor one.
        await answer(h, rater.auth, task.taskId, { choice: good.has(task.left) ? 'right' : 'left' }).expect(201);
      }
      const profile = async () => (await request(h.app).get('/api/raters/me').set('Authorization', rater.auth)).body as { goldVotes: number; goldAccuracy: number | null; downWeighted: boolean };
      expect(await profile()).toMatchObject({ goldVotes: 3, goldAccuracy: 0, downWeighted: false });
      await request(h.app).post('/api/admin/reliability/refit').set('Authorization', `Bearer ${ADMIN}`).expect(200);
      expect(await profile()).toMatchObject({ downWeighted: true });
    });

    it('fits Bradley–Terry scores: on the solution, as a gallery sort, and exported with the votes\' pseudonyms', async () => {
      const h = await makeApp({ pairShare: 1, adminToken: ADMIN, targetVotes: 100 });
      const ids = [await insertSolution(h.app), await insertSolution(h.app), await insertSolution(h.app)];
      expect((await request(h.app).get(`/api/solutions/${ids[0]}`)).body.comparison).toBeNull();
      // The best is the third, the worst the first: every rater prefers the higher id.
      const raters: { raterId: string }[] = [];
      for (let i = 0; i < 6; i++) {
        const rater = await newRater(h.app);
        raters.push(rater);
        const task = (await ask(h, rater.auth)).body as PairTaskBody;
        await answer(h, rater.auth, task.taskId, { choice: task.left > task.right ? 'left' : 'right' });
      }
      const fit = await request(h.app).post('/api/admin/comparisons/refit').set('Authorization', `Bearer ${ADMIN}`);
      expect(fit.status).toBe(200);
      expect(fit.body).toMatchObject({ pairVotes: 6, solutions: 3, skeletons: 1 });
      const scores = await Promise.all(ids.map(async (id) => (await request(h.app).get(`/api/solutions/${id}`)).body.comparison as { score: number; sd: number; wins: number }));
      expect(scores[0]!.score).toBeLessThan(scores[1]!.score);
      expect(scores[1]!.score).toBeLessThan(scores[2]!.score);
      expect(scores.every((s) => s.sd > 0)).toBe(true);
      const page = await request(h.app).get('/api/solutions?sort=comparison&limit=2');
      expect((page.body.items as { id: number }[]).map((s) => s.id)).toEqual([ids[2], ids[1]]);
      const rest = await request(h.app).get(`/api/solutions?sort=comparison&limit=2&cursor=${page.body.nextCursor as string}`);
      expect((rest.body.items as { id: number }[]).map((s) => s.id)).toEqual([ids[0]]);

      const exported = (await request(h.app).get('/api/export/pair-votes')).body as { rater: string; left: number; right: number; choice: string }[];
      expect(exported).toHaveLength(6);
      expect(exported.every((row) => /^[0-9a-f]{16}$/.test(row.rater) && !raters.some((r) => r.raterId === row.rater))).toBe(true);
      const csv = await request(h.app).get('/api/export/pair-votes?format=csv');
      expect(csv.text.split('\r\n')[0]).toBe('id,rater,left,right,choice,createdAt,simulated');
    });
  });
});
