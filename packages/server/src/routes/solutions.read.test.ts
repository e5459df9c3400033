import request from 'supertest';
import { CURSOR_PATTERN } from '@crowdanim/core/api';
import { describe, expect, it } from 'vitest';
import { voteStanding } from '../domain/wilson.js';
import { errorCode, insertSolution, makeApp, type Harness, forEachEngine } from '../test-support/harness.js';

type Item = { id: number; skeleton: string; fitness: number; average: number | null; votes: number; good: boolean | null; score: number; createdAt: string };
type Page = { items: Item[]; nextCursor: string | null };

/** Sets a solution's votes directly (with its Wilson bound), as if rated. */
async function setVotes(h: Harness, id: number, sum: number, count: number): Promise<void> {
  await h.run('UPDATE solutions SET vote_sum = ?, vote_count = ?, load = ? + open_leases, wilson_lower = ? WHERE id = ?', sum, count, count, voteStanding(sum, count).wilsonLower, id);
}

async function allPages(h: Harness, query: string, limit: number): Promise<Item[]> {
  const items: Item[] = [];
  let cursor: string | null = null;
  for (let pages = 0; pages < 100; pages++) {
    const res = await request(h.app).get(`/api/solutions?${query}&limit=${limit}${cursor ? `&cursor=${cursor}` : ''}`).expect(200);
    const page = res.body as Page;
    expect(page.items.length).toBeLessThanOrEqual(limit);
    items.push(...page.items);
    cursor = page.nextCursor;
    if (cursor === null) return items;
  }
  throw new Error('too many pages');
}

forEachEngine(() => {
  describe('GET /api/solutions', () => {
    it("names each solution's character: its own skeleton's description, a built-in's description, or the skeleton id", async () => {
      const h = await makeApp();
      const drawn = await insertSolution(h.app, { skeleton: 'lizard-v1', characterName: 'A lizard drawn in the editor' });
      const walker = await insertSolution(h.app);
      const unnamed = await insertSolution(h.app, { skeleton: 'blob-v2' });
      const items = ((await request(h.app).get('/api/solutions?sort=recent').expect(200)).body as Page).items as (Item & { character: string })[];
      const character = (id: number) => items.find((i) => i.id === id)?.character;
      expect(character(drawn)).toBe('A lizard drawn in the editor');
      expect(character(walker)).toMatch(/^The paper's walker/);
      expect(character(unnamed)).toBe('blob-v2');
      expect(((await request(h.app).get(`/api/solutions/${drawn}`).expect(200)).body as { character: string }).character).toBe('A lizard drawn in the editor');
    });

    it('ranks by the Wilson lower bound: many good votes beat one', async () => {
      const h = await makeApp();
      const one = await insertSolution(h.app);
      const many = await insertSolution(h.app);
      const none = await insertSolution(h.app);
      const bad = await insertSolution(h.app);
      await setVotes(h, one, 1, 1);
      await setVotes(h, many, 9, 10);
      await setVotes(h, bad, 0, 10);
      const page = (await request(h.app).get('/api/solutions?sort=rating').expect(200)).body as Page;
      expect(page.items.map((i) => i.id)).toEqual([many, one, bad, none]);
      expect(page.items[0]).toMatchObject({ average: 0.9, votes: 10, good: true });
      expect(page.items.find((i) => i.id === none)).toMatchObject({ average: null, votes: 0, good: null, score: 0 });
      expect(page.nextCursor).toBeNull();
    });

    it('sorts by fitness and by recency, and filters by skeleton (id or short name)', async () => {
      const h = await makeApp();
      const a = await insertSolution(h.app, { fitness: 2 });
      const b = await insertSolution(h.app, { fitness: 5, skeleton: 'hopper-v1' });
      const c = await insertSolution(h.app, { fitness: 3 });
      expect(((await request(h.app).get('/api/solutions?sort=fitness')).body as Page).items.map((i) => i.id)).toEqual([b, c, a]);
      expect(((await request(h.app).get('/api/solutions?sort=recent')).body as Page).items.map((i) => i.id)).toEqual([c, b, a]);
      expect(((await request(h.app).get('/api/solutions?sort=fitness&skeleton=walker')).body as Page).items.map((i) => i.id)).toEqual([c, a]);
      expect(((await request(h.app).get('/api/solutions?skeleton=hopper-v1')).body as Page).items.map((i) => i.id)).toEqual([b]);
      expect(((await request(h.app).get('/api/solutions?skeleton=nothing-v9')).body as Page).items).toEqual([]);
    });

    it('pages with a cursor through every solution exactly once, ties included', async () => {
      const h = await makeApp();
      const ids: number[] = [];
      for (let i = 0; i < 23; i++) ids.push(await insertSolution(h.app, { fitness: i % 4 }));
      for (const [i, id] of ids.entries()) await setVotes(h, id, Math.min(i % 3, i % 5), i % 5);
      for (const sort of ['rating', 'fitness', 'recent']) {
        const items = await allPages(h, `sort=${sort}`, 5);
        expect(items.map((i) => i.id).sort((x, y) => x - y)).toEqual(ids);
      }
      const byRating = await allPages(h, 'sort=rating', 4);
      for (let i = 1; i < byRating.length; i++) {
        const [p, q] = [byRating[i - 1]!, byRating[i]!];
        expect(p.score > q.score || (p.score === q.score && (p.votes > q.votes || (p.votes === q.votes && p.id > q.id)))).toBe(true);
      }
    });

    it('rejects a bad query (400 invalid_request)', async () => {
      const h = await makeApp();
      await insertSolution(h.app);
      for (const query of ['limit=101', 'limit=0', 'limit=abc', 'sort=best', 'cursor=%%%', 'cursor=bm9wZQ', 'cursor=0', 'cursor=1_2_3', 'cursor=0.5_1_2_3_4_5', 'cursor=0.5_1_2_3_x', 'cursor=0.5_-1_2_3', 'limit=1&limit=2']) {
        const res = await request(h.app).get(`/api/solutions?${query}`);
        expect(res.status, query).toBe(400);
        expect(errorCode(res)).toBe('invalid_request');
      }
      const page = (await request(h.app).get('/api/solutions?sort=recent&limit=1')).body as Page;
      await insertSolution(h.app);
      const cursor = ((await request(h.app).get('/api/solutions?sort=recent&limit=1')).body as Page).nextCursor!;
      expect(page.nextCursor).toBeNull();
      expect(cursor).toMatch(CURSOR_PATTERN);
    });

    it('takes any cursor of the documented form, in every sort, as a position in that sort', async () => {
      const h = await makeApp();
      for (let i = 0; i < 3; i++) await insertSolution(h.app);
      const all = (await request(h.app).get('/api/solutions?sort=recent').expect(200)).body as Page;
      const [newest, middle, oldest] = all.items.map((item) => item.id);
      // A cursor made by hand: after the newest in id order.
      const recent = (await request(h.app).get(`/api/solutions?sort=recent&cursor=0_0_0_${newest}`).expect(200)).body as Page;
      expect(recent.items.map((item) => item.id)).toEqual([middle, oldest]);
      // A recent page's cursor read by the fitness sort: the rows after that position in fitness order.
      const first = (await request(h.app).get('/api/solutions?sort=recent&limit=1').expect(200)).body as Page;
      const byFitness = await request(h.app).get(`/api/solutions?sort=fitness&cursor=${first.nextCursor}`);
      expect(byFitness.status).toBe(200);
      for (const query of ['cursor=1e-7_0_-2.5e%2B21_1', 'cursor=0_0_1e308_999999999999999', 'sort=rating&cursor=1_5_0_1']) {
        expect((await request(h.app).get(`/api/solutions?${query}`)).status, query).toBe(200);
      }
    });
  });

  describe('GET /api/solutions/:id and its binaries', () => {
    it('is 404 not_found for an unknown or malformed id', async () => {
      const h = await makeApp();
      for (const path of ['/api/solutions/9', '/api/solutions/abc', '/api/solutions/0', '/api/solutions/9/clip', '/api/solutions/-1/genome']) {
        const res = await request(h.app).get(path);
        expect(res.status, path).toBe(404);
        expect(errorCode(res)).toBe('not_found');
      }
    });
  });
});
