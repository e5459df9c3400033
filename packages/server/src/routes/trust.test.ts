import { createSeededRng } from '@crowdanim/core/sim';
import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { errorCode, insertSolution, makeApp, newRater, recount, snapshot, type Harness, forEachEngine } from '../test-support/harness.js';

type TaskBody = { taskId: number; solutionId: number; expiresAt: string };
const ADMIN = 'test-admin-token-0123456789';
const adminAuth = `Bearer ${ADMIN}`;

async function task(h: Harness, auth: string): Promise<TaskBody | undefined> {
  const res = await request(h.app).post('/api/tasks').set('Authorization', auth);
  if (res.status === 204) return undefined;
  expect(res.status).toBe(201);
  return res.body as TaskBody;
}

async function vote(h: Harness, auth: string, taskId: number, value: 0 | 1, glitch?: boolean) {
  return request(h.app)
    .post(`/api/tasks/${taskId}/rating`)
    .set('Authorization', auth)
    .send(glitch === undefined ? { value } : { value, glitch })
    .expect(201);
}

const markGold = (h: Harness, id: number, label: 'good' | 'poor' | null) =>
  request(h.app).post(`/api/admin/solutions/${id}/gold`).set('Authorization', adminAuth).send({ label });

forEachEngine(() => {
  describe('gold checks', () => {
    it('are mixed into tasks, look like any task, score the rater and stay out of the average', async () => {
      const h = await makeApp({ goldRate: 1, adminToken: ADMIN });
      const gold = await insertSolution(h.app);
      const normal = await insertSolution(h.app);
      await markGold(h, gold, 'poor').expect(200);
      const a = await newRater(h.app);

      // With goldRate 1 the first task is the gold check; it answers like any other.
      const first = (await task(h, a.auth))!;
      expect(first.solutionId).toBe(gold);
      expect(Object.keys(first).sort()).toEqual(['expiresAt', 'solutionId', 'taskId']);
      const answer = await vote(h, a.auth, first.taskId, 1);
      expect(answer.body).toEqual({ solutionId: gold, average: 1, votes: 1, good: true });

      // Not counted: the vote is stored as a gold vote; the public page shows the gold tally and never says "gold".
      const page = (await request(h.app).get(`/api/solutions/${gold}`)).body as Record<string, unknown>;
      expect(page).toMatchObject({ votes: 1, average: 1, weighted: null });
      expect(page).not.toHaveProperty('gold');
      expect((await h.all('SELECT gold, value FROM ratings'))).toEqual([{ gold: 1, value: 1 }]);
      expect((await h.one('SELECT vote_count, gold_count FROM solutions WHERE id = ?', gold))).toEqual({ vote_count: 0, gold_count: 1 });
      // Nor do the public exports: no gold solution, no gold vote.
      expect(((await request(h.app).get('/api/export/solutions')).body as { id: number }[]).map((r) => r.id)).toEqual([normal]);
      expect((await request(h.app).get('/api/export/votes')).body).toEqual([]);

      // No gold left for this rater: the real solution; then nothing (gold checks never keep a rater busy).
      const second = (await task(h, a.auth))!;
      expect(second.solutionId).toBe(normal);
      await vote(h, a.auth, second.taskId, 1);
      expect(await task(h, a.auth)).toBeUndefined();

      const me = (await request(h.app).get('/api/raters/me').set('Authorization', a.auth).expect(200)).body as Record<string, unknown>;
      expect(me).toMatchObject({ votes: 1, goldVotes: 1, goldAccuracy: 0 });
      expect(await recount(h)).toEqual([
        { id: gold, stored: [0, 0], counted: [0, 0] },
        { id: normal, stored: [1, 1], counted: [1, 1] },
      ]);
      // Loads and leases stay consistent (the table's CHECK would have refused otherwise).
      expect((await h.all('SELECT load, open_leases, gold_sum, gold_count FROM solutions ORDER BY id'))).toEqual([
        { load: 0, open_leases: 0, gold_sum: 1, gold_count: 1 },
        { load: 1, open_leases: 0, gold_sum: 0, gold_count: 0 },
      ]);
    });

    it('are given only while the rater has real work left, and never when the rate is 0', async () => {
      const h = await makeApp({ goldRate: 0, adminToken: ADMIN });
      const gold = await insertSolution(h.app);
      const normal = await insertSolution(h.app);
      await markGold(h, gold, 'good').expect(200);
      const a = await newRater(h.app);
      const t = (await task(h, a.auth))!;
      expect(t.solutionId).toBe(normal);
      await vote(h, a.auth, t.taskId, 1);
      expect(await task(h, a.auth)).toBeUndefined();
    });

    it('marking a rated solution gold turns its votes into gold votes, and unmarking restores them', async () => {
      const h = await makeApp({ goldRate: 0, adminToken: ADMIN });
      const id = await insertSolution(h.app);
      for (const value of [1, 1, 0] as const) {
        const r = await newRater(h.app);
        await vote(h, r.auth, (await task(h, r.auth))!.taskId, value);
      }
      await markGold(h, id, 'good').expect(200);
      expect((await h.one('SELECT vote_sum, vote_count, gold_sum, gold_count FROM solutions'))).toEqual({ vote_sum: 0, vote_count: 0, gold_sum: 2, gold_count: 3 });
      expect((await h.value('SELECT count(*) FROM ratings WHERE gold = 1'))).toBe(3);
      // Gold solutions leave the rating queue and the gallery.
      expect((await request(h.app).get('/api/solutions')).body.items).toEqual([]);
      await markGold(h, id, null).expect(200);
      expect((await request(h.app).get(`/api/solutions/${id}`)).body).toMatchObject({ votes: 3, average: 2 / 3 });
      expect((await h.one('SELECT vote_count, gold_count FROM solutions'))).toEqual({ vote_count: 3, gold_count: 0 });
      expect(await recount(h)).toEqual([{ id, stored: [2, 3], counted: [2, 3] }]);
    });

    it('keep lease counts right: an expired gold check, a lease on a solution marked gold meanwhile, a gold check unmarked meanwhile', async () => {
      const counts = async (h: Harness, id: number) => (await h.one('SELECT load, open_leases, vote_count, gold_count FROM solutions WHERE id = ?', id));
      const h = await makeApp({ goldRate: 1, adminToken: ADMIN, leaseSeconds: 60 });
      const gold = await insertSolution(h.app);
      const normal = await insertSolution(h.app);
      await markGold(h, gold, 'good').expect(200);
      const a = await newRater(h.app);
      expect((await task(h, a.auth))!.solutionId).toBe(gold);
      expect(await counts(h, gold)).toEqual({ load: 0, open_leases: 0, vote_count: 0, gold_count: 0 });
      h.clock.advance(61_000);
      // The sweep releases the expired gold check without touching any count; the rater gets it again.
      const again = (await task(h, a.auth))!;
      expect(again.solutionId).toBe(gold);
      expect(await counts(h, gold)).toEqual({ load: 0, open_leases: 0, vote_count: 0, gold_count: 0 });
      // Unmarked while the gold check is open: the vote counts, and adds to the load it never leased.
      await markGold(h, gold, null).expect(200);
      await vote(h, a.auth, again.taskId, 1);
      expect(await counts(h, gold)).toEqual({ load: 1, open_leases: 0, vote_count: 1, gold_count: 0 });

      // A normal lease, then the solution is marked gold: the vote is a gold vote and the lease is handed back.
      const b = await newRater(h.app);
      const leased = (await task(h, b.auth))!;
      expect(await counts(h, leased.solutionId)).toMatchObject({ open_leases: 1 });
      await markGold(h, leased.solutionId, 'poor').expect(200);
      await vote(h, b.auth, leased.taskId, 0);
      expect(await counts(h, leased.solutionId)).toMatchObject({ open_leases: 0, gold_count: 1 });
      expect((await recount(h)).every((r) => r.stored[0] === r.counted[0] && r.stored[1] === r.counted[1])).toBe(true);
      expect([gold, normal]).toContain(leased.solutionId);
    });
  });

  describe('glitch flags', () => {
    it('are counted and shown; a solution flagged by enough raters leaves the default views and is marked', async () => {
      const h = await makeApp({ goldRate: 0, glitchThreshold: 2 });
      const id = await insertSolution(h.app);
      const kept = await insertSolution(h.app, { fitness: 2 });
      const raters = [await newRater(h.app), await newRater(h.app)];
      for (const r of raters) {
        // Each rater gets both solutions; only `id` is flagged.
        for (let i = 0; i < 2; i++) {
          const t = (await task(h, r.auth))!;
          await vote(h, r.auth, t.taskId, 0, t.solutionId === id);
        }
      }
      const detail = (await request(h.app).get(`/api/solutions/${id}`)).body as Record<string, unknown>;
      expect(detail).toMatchObject({ glitchFlags: 2, flagged: true, votes: 2 });
      const list = (await request(h.app).get('/api/solutions')).body as { items: { id: number }[] };
      expect(list.items.map((s) => s.id)).toEqual([kept]);
      const all = (await request(h.app).get('/api/solutions?flagged=include')).body as { items: { id: number; flagged: boolean }[] };
      expect(all.items.map((s) => [s.id, s.flagged]).sort()).toEqual([
        [id, true],
        [kept, false],
      ]);
      const profile = (await request(h.app).get('/api/raters/me').set('Authorization', raters[0]!.auth)).body as { glitchFlags: number };
      expect(profile.glitchFlags).toBe(1);
    });

    it('rejects a glitch flag that is not a boolean, changing nothing', async () => {
      const h = await makeApp({ goldRate: 0 });
      await insertSolution(h.app);
      const a = await newRater(h.app);
      const t = (await task(h, a.auth))!;
      const before = await snapshot(h);
      const res = await request(h.app).post(`/api/tasks/${t.taskId}/rating`).set('Authorization', a.auth).send({ value: 0, glitch: 'yes' });
      expect(res.status).toBe(400);
      expect(errorCode(res)).toBe('invalid_request');
      expect((res.body as { error: { message: string } }).error.message).toContain('glitch');
      expect(await snapshot(h)).toEqual(before);
    });
  });

  describe('the reliability-weighted aggregate through the API', () => {
    /** One crowd on a fresh server: 7 honest raters at 0.85, 3 random, 3 always-yes; 7 votes per solution; 6 gold of 48. */
    async function crowdRound(seed: number) {
      const rng = createSeededRng(seed);
      const h = await makeApp({ goldRate: 0.2, adminToken: ADMIN, targetVotes: 7 });
      const items = 48;
      const truth = new Map<number, 0 | 1>();
      const goldIds: number[] = [];
      for (let i = 0; i < items; i++) {
        const id = await insertSolution(h.app);
        truth.set(id, rng.next() < 0.5 ? 1 : 0);
        if (i < 6) goldIds.push(id);
      }
      for (const id of goldIds) await markGold(h, id, truth.get(id) === 1 ? 'good' : 'poor').expect(200);
      type Kind = 'honest' | 'random' | 'always-yes';
      const kinds: Kind[] = [...Array<Kind>(7).fill('honest'), ...Array<Kind>(3).fill('random'), ...Array<Kind>(3).fill('always-yes')];
      const raters = await Promise.all(kinds.map(async (kind) => ({ kind, ...(await newRater(h.app)) })));
      // Round-robin until nobody has anything left.
      for (let active = true; active; ) {
        active = false;
        for (const r of raters) {
          const t = await task(h, r.auth);
          if (!t) continue;
          active = true;
          const right = truth.get(t.solutionId)!;
          const value: 0 | 1 = r.kind === 'honest' ? (rng.next() < 0.85 ? right : ((1 - right) as 0 | 1)) : r.kind === 'random' ? (rng.next() < 0.5 ? 1 : 0) : 1;
          await vote(h, r.auth, t.taskId, value);
        }
      }
      const refit = (await request(h.app).post('/api/admin/reliability/refit').set('Authorization', adminAuth).expect(200)).body as { votes: number };
      expect(refit.votes).toBeGreaterThan(200);
      const list = (await request(h.app).get('/api/solutions?limit=100&flagged=include')).body as {
        items: { id: number; average: number; weighted: number }[];
      };
      expect(list.items).toHaveLength(items - goldIds.length);
      const plainRight = list.items.filter((s) => (s.average >= 0.5 ? 1 : 0) === truth.get(s.id)).length;
      const weightedRight = list.items.filter((s) => (s.weighted >= 0.5 ? 1 : 0) === truth.get(s.id)).length;
      const profiles = await Promise.all(
        raters.map(async (r) => ({ kind: r.kind, ...((await request(h.app).get('/api/raters/me').set('Authorization', r.auth)).body as { reliability: number; downWeighted: boolean }) })),
      );
      return { plainRight, weightedRight, solutions: list.items.length, votes: refit.votes, profiles };
    }

    it('recovers the true class better than the plain average with spammers and always-yes raters (figures printed)', async () => {
      // Assignment is random (the server's CSPRNG), so one crowd's margin varies (one in a few crowds has the plain
      // average ahead); three crowds together show the weighted estimate ahead. The seeded domain test asserts a clear margin.
      const rounds: Awaited<ReturnType<typeof crowdRound>>[] = [];
      for (const seed of [11, 12, 13]) rounds.push(await crowdRound(seed));
      for (const round of rounds) {
        console.log(
          `API crowd (7 honest at 0.85, 3 random, 3 always-yes; 7 votes per solution, 6 gold): class accuracy plain ${(round.plainRight / round.solutions).toFixed(3)}, weighted ${(round.weightedRight / round.solutions).toFixed(3)} over ${round.solutions} solutions, ${round.votes} votes`,
        );
      }
      const profiles = rounds.flatMap((r) => r.profiles);
      const meanOf = (kind: (k: string) => boolean) => {
        const xs = profiles.filter((p) => kind(p.kind)).map((p) => p.reliability);
        return xs.reduce((a, b) => a + b, 0) / xs.length;
      };
      expect(meanOf((k) => k === 'honest')).toBeGreaterThan(meanOf((k) => k !== 'honest') + 0.15);
      // At most one honest rater per crowd down-weighted, on average. (That each kind is down-weighted is
      // asserted by the seeded domain test: here assignment is random.)
      expect(profiles.filter((p) => p.kind === 'honest' && p.downWeighted).length).toBeLessThanOrEqual(rounds.length);
      const total = (key: 'plainRight' | 'weightedRight') => rounds.reduce((sum, r) => sum + r[key], 0);
      expect(total('weightedRight')).toBeGreaterThan(total('plainRight'));
      // Three crowds of ~1000 requests each: about 30 s per engine alone, twice that beside the rest of the suite on two cores.
    }, 180_000);
  });

  describe('admin actions', () => {
    it('need the admin token: none is 401, a rater token is 403, and a server without one is 403 admin_disabled; nothing changes', async () => {
      const h = await makeApp({ adminToken: ADMIN });
      const id = await insertSolution(h.app);
      const a = await newRater(h.app);
      const attempts: [string, string, object][] = [
        ['post', `/api/admin/solutions/${id}/gold`, { label: 'good' }],
        ['post', `/api/admin/solutions/${id}/hidden`, { hidden: true }],
        ['post', `/api/admin/raters/${a.raterId}/ban`, { banned: true }],
        ['post', '/api/admin/reliability/refit', {}],
        ['get', '/api/admin/log', {}],
      ];
      const before = await snapshot(h);
      for (const [method, path, body] of attempts) {
        const send = (auth?: string) => {
          const req = method === 'get' ? request(h.app).get(path) : request(h.app).post(path).send(body);
          return auth ? req.set('Authorization', auth) : req;
        };
        expect((await send()).status).toBe(401);
        const asRater = await send(a.auth);
        expect(asRater.status).toBe(403);
        expect(errorCode(asRater)).toBe('forbidden');
        expect((await send('Bearer not-a-token')).status).toBe(401);
      }
      const off = await makeApp();
      const res = await request(off.app).post(`/api/admin/solutions/1/hidden`).set('Authorization', adminAuth).send({ hidden: true });
      expect(res.status).toBe(403);
      expect(errorCode(res)).toBe('admin_disabled');
      expect(await snapshot(h)).toEqual(before);
    });

    it('hide a solution (gallery and queue), ban a rater (403 banned, votes kept), and are logged', async () => {
      const h = await makeApp({ goldRate: 0, adminToken: ADMIN });
      const hidden = await insertSolution(h.app);
      const shown = await insertSolution(h.app);
      const a = await newRater(h.app);
      await request(h.app).post(`/api/admin/solutions/${hidden}/hidden`).set('Authorization', adminAuth).send({ hidden: true }).expect(200);
      expect(((await request(h.app).get('/api/solutions')).body as { items: { id: number }[] }).items.map((s) => s.id)).toEqual([shown]);
      expect((await request(h.app).get(`/api/solutions/${hidden}`)).body).toMatchObject({ hidden: true });
      const t = (await task(h, a.auth))!;
      expect(t.solutionId).toBe(shown);
      await vote(h, a.auth, t.taskId, 1);

      await request(h.app).post(`/api/admin/raters/${a.raterId}/ban`).set('Authorization', adminAuth).send({ banned: true }).expect(200);
      const refused = await request(h.app).post('/api/tasks').set('Authorization', a.auth);
      expect(refused.status).toBe(403);
      expect(errorCode(refused)).toBe('banned');
      // Their page still works, and their vote is kept.
      expect((await request(h.app).get('/api/raters/me').set('Authorization', a.auth).expect(200)).body).toMatchObject({ banned: true, votes: 1 });
      expect((await request(h.app).get(`/api/solutions/${shown}`)).body).toMatchObject({ votes: 1 });

      // A ban made on the database by another process (pnpm crowd:admin) reaches the server at its next refresh of the ban list.
      const b = await newRater(h.app);
      await h.run('UPDATE raters SET banned = 1 WHERE id = ?', b.raterId);
      expect((await request(h.app).post('/api/tasks').set('Authorization', b.auth)).status).not.toBe(403);
      await h.app.locals.services.raters.refreshBans();
      expect(errorCode(await request(h.app).post('/api/tasks').set('Authorization', b.auth))).toBe('banned');

      const log = (await request(h.app).get('/api/admin/log').set('Authorization', adminAuth).expect(200)).body as { items: { action: string; target: string; via: string }[] };
      expect(log.items.map((e) => [e.action, e.target, e.via])).toEqual([
        ['ban', `rater:${a.raterId}`, 'api'],
        ['hide', `solution:${hidden}`, 'api'],
      ]);
    });

    it('reject unknown targets (404) and bad bodies (400), changing nothing', async () => {
      const h = await makeApp({ adminToken: ADMIN });
      const id = await insertSolution(h.app);
      const before = await snapshot(h);
      const cases: [string, object, number, string][] = [
        [`/api/admin/solutions/999/gold`, { label: 'good' }, 404, 'not_found'],
        [`/api/admin/solutions/${id}/gold`, { label: 'great' }, 400, 'invalid_request'],
        [`/api/admin/solutions/${id}/gold`, {}, 400, 'invalid_request'],
        [`/api/admin/solutions/${id}/hidden`, { hidden: 'yes' }, 400, 'invalid_request'],
        [`/api/admin/raters/00000000-0000-4000-8000-000000000000/ban`, { banned: true }, 404, 'not_found'],
        [`/api/admin/raters/not-a-uuid/ban`, { banned: true }, 404, 'not_found'],
      ];
      for (const [path, body, status, code] of cases) {
        const res = await request(h.app).post(path).set('Authorization', adminAuth).send(body);
        expect([path, res.status, errorCode(res)]).toEqual([path, status, code]);
      }
      expect(await snapshot(h)).toEqual(before);
    });
  });

  describe("a rater's page and the leaderboards", () => {
    it('shows votes, a streak over days, agreement with the crowd and gold accuracy', async () => {
      const h = await makeApp({ goldRate: 0 });
      const ids = [await insertSolution(h.app), await insertSolution(h.app), await insertSolution(h.app)];
      const others = [await newRater(h.app), await newRater(h.app)];
      const me = await newRater(h.app);
      // Two others say yes to everything.
      for (const r of others) for (let i = 0; i < 3; i++) await vote(h, r.auth, (await task(h, r.auth))!.taskId, 1);
      // I vote on three days in a row: yes, yes, no.
      const values: (0 | 1)[] = [1, 1, 0];
      for (const value of values) {
        await vote(h, me.auth, (await task(h, me.auth))!.taskId, value);
        h.clock.advance(86_400_000);
      }
      const page = (await request(h.app).get('/api/raters/me').set('Authorization', me.auth).expect(200)).body as Record<string, unknown>;
      expect(page).toMatchObject({
        raterId: me.raterId,
        displayName: null,
        votes: 3,
        goldVotes: 0,
        goldAccuracy: null,
        streak: { current: 3, best: 3 },
        agreement: { compared: 3, agreed: 2, rate: 2 / 3 },
        published: 0,
      });
      expect(ids).toHaveLength(3);
      h.clock.advance(3 * 86_400_000);
      expect(((await request(h.app).get('/api/raters/me').set('Authorization', me.auth)).body as { streak: unknown }).streak).toEqual({ current: 0, best: 3 });
    });

    it('sets an opt-in display name (validated, 400 otherwise, changing nothing) shown on the leaderboards', async () => {
      const h = await makeApp({ goldRate: 0, adminToken: ADMIN });
      const contributor = await newRater(h.app);
      const voter = await newRater(h.app);
      const best = await insertSolution(h.app, { contributorId: contributor.raterId });
      await insertSolution(h.app, { contributorId: contributor.raterId });
      for (let i = 0; i < 2; i++) await vote(h, voter.auth, (await task(h, voter.auth))!.taskId, 1);
      await request(h.app).post('/api/admin/reliability/refit').set('Authorization', adminAuth).expect(200);

      const before = await snapshot(h);
      for (const displayName of ['<script>alert(1)</script>', 'x', 'a'.repeat(33), ' ', 'bad\u0000name', 42, 'Anonymous 1a2b3c']) {
        const res = await request(h.app).patch('/api/raters/me').set('Authorization', contributor.auth).send({ displayName });
        expect([displayName, res.status, errorCode(res)]).toEqual([displayName, 400, 'invalid_request']);
      }
      expect(await snapshot(h)).toEqual(before);
      const named = await request(h.app).patch('/api/raters/me').set('Authorization', contributor.auth).send({ displayName: '  Ada L.  ' }).expect(200);
      expect((named.body as { displayName: string }).displayName).toBe('Ada L.');

      const boards = (await request(h.app).get('/api/leaderboards').set('Authorization', voter.auth).expect(200)).body as {
        contributors: { name: string; anonymous: boolean; you: boolean; solutions: number; rated: number; good: number; bestScore: number }[];
        raters: { name: string; anonymous: boolean; you: boolean; usefulVotes: number }[];
      };
      expect(boards.contributors).toEqual([expect.objectContaining({ rank: 1, name: 'Ada L.', anonymous: false, you: false, solutions: 2, rated: 2, good: 2 })]);
      expect(boards.contributors[0]!.bestScore).toBeGreaterThan(0);
      expect(boards.raters).toEqual([expect.objectContaining({ rank: 1, anonymous: true, you: true, usefulVotes: 2 })]);
      expect(boards.raters[0]!.name).toMatch(/^anonymous [0-9a-f]{6}$/);
      expect(best).toBeGreaterThan(0);
      // Removing the name makes the contributor anonymous again.
      await request(h.app).patch('/api/raters/me').set('Authorization', contributor.auth).send({ displayName: null }).expect(200);
      expect(((await request(h.app).get('/api/leaderboards')).body as { contributors: { anonymous: boolean }[] }).contributors[0]!.anonymous).toBe(true);
    });
  });
});
