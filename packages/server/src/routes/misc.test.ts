import type { CrowdApp } from '../http/app.js';
import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { errorCode, insertSolution, makeApp, newRater, forEachEngine } from '../test-support/harness.js';

forEachEngine(() => {
  describe('GET /api/health', () => {
    it('is ok with the version', async () => {
      const { app } = await makeApp();
      const res = await request(app).get('/api/health').expect(200);
      expect(res.body).toEqual({ ok: true, version: '0.1.0' });
    });
  });

  describe('GET /api/stats', () => {
    it('counts solutions, raters, ratings, complete solutions and open tasks', async () => {
      const h = await makeApp({ targetVotes: 1 });
      await insertSolution(h.app);
      await insertSolution(h.app);
      const a = await newRater(h.app);
      await newRater(h.app);
      const task = (await request(h.app).post('/api/tasks').set('Authorization', a.auth)).body as { taskId: number };
      expect((await request(h.app).get('/api/stats')).body).toEqual({ solutions: 2, raters: 2, ratings: 0, complete: 0, openTasks: 1, targetVotes: 1, simulation: false, simulatedRatings: 0 });
      await request(h.app).post(`/api/tasks/${task.taskId}/rating`).set('Authorization', a.auth).send({ value: 1 }).expect(201);
      expect((await request(h.app).get('/api/stats')).body).toEqual({ solutions: 2, raters: 2, ratings: 1, complete: 1, openTasks: 0, targetVotes: 1, simulation: false, simulatedRatings: 0 });
    });
  });

  interface RouterLayer {
    rawPath?: string;
    route?: { path: string; methods: Record<string, boolean> };
    handle: { stack?: RouterLayer[] };
  }

  /** Every route Express actually serves, as "METHOD /path/{param}", read from the app's router. */
  function expressRoutes(app: CrowdApp): string[] {
    const routes: string[] = [];
    const walk = (stack: RouterLayer[], prefix: string) => {
      for (const layer of stack) {
        if (layer.route) {
          const path = `${prefix}${layer.route.path}`.replace(/:(\w+)/g, '{$1}');
          for (const method of Object.keys(layer.route.methods)) routes.push(`${method.toUpperCase()} ${path}`);
        } else if (layer.handle.stack) {
          walk(layer.handle.stack, `${prefix}${layer.rawPath && layer.rawPath !== '/' ? layer.rawPath : ''}`);
        }
      }
    };
    walk((app as unknown as { router: { stack: RouterLayer[] } }).router.stack, '');
    return routes.filter((r) => r.split(' ')[1]!.startsWith('/api/'));
  }

  describe('GET /api/openapi.json', () => {
    it('describes exactly the routes Express serves, as OpenAPI 3', async () => {
      const { app } = await makeApp();
      const doc = (await request(app).get('/api/openapi.json').expect(200).expect('Content-Type', /json/)).body as {
        openapi: string;
        paths: Record<string, Record<string, { responses?: Record<string, unknown> }>>;
        components: { schemas: Record<string, unknown> };
      };
      expect(doc.openapi).toMatch(/^3\./);
      const documented = Object.entries(doc.paths).flatMap(([path, methods]) => Object.keys(methods).map((m) => `${m.toUpperCase()} ${path}`));
      const served = expressRoutes(app);
      expect(served.length).toBeGreaterThan(20);
      expect([...new Set(served)].sort()).toEqual([...new Set(documented)].sort());
      expect(served).toContain('POST /api/admin/solutions/{id}/gold');
      for (const [path, methods] of Object.entries(doc.paths)) {
        for (const [method, operation] of Object.entries(methods)) {
          expect(Object.keys(operation.responses ?? {}), `${method} ${path} documents its responses`).not.toHaveLength(0);
        }
      }
      // Every $ref points at a defined schema.
      for (const [, name] of JSON.stringify(doc).matchAll(/"#\/components\/schemas\/(\w+)"/g)) expect(doc.components.schemas).toHaveProperty(name!);
      expect(doc.components.schemas.ExperimentConfig).toMatchObject({ type: 'object' });
      expect(JSON.stringify(doc)).not.toContain('"$schema"');
    });
  });

  describe('GET /api/export/*', () => {
    async function withVotes() {
      const h = await makeApp();
      const s1 = await insertSolution(h.app, { fitness: 1.5 });
      await insertSolution(h.app, { fitness: 2 });
      const raters = [await newRater(h.app), await newRater(h.app)];
      for (const [i, rater] of raters.entries()) {
        const task = (await request(h.app).post('/api/tasks').set('Authorization', rater.auth)).body as { taskId: number };
        await request(h.app).post(`/api/tasks/${task.taskId}/rating`).set('Authorization', rater.auth).send({ value: i % 2 }).expect(201);
      }
      return { h, s1, raters };
    }

    it('streams every solution with its aggregates, as JSON or CSV', async () => {
      const { h } = await withVotes();
      const json = await request(h.app).get('/api/export/solutions?format=json').expect(200).expect('Content-Type', /application\/json/);
      const rows = json.body as { id: number; votes: number; average: number | null; fitness: number; terms: Record<string, number> }[];
      expect(rows.map((r) => r.id)).toEqual([1, 2]);
      expect(rows.reduce((n, r) => n + r.votes, 0)).toBe(2);
      expect(rows[0]).toMatchObject({ fitness: 1.5, terms: { distance: 1.5 } });
      const csv = await request(h.app).get('/api/export/solutions?format=csv').expect(200).expect('Content-Type', /text\/csv/);
      const lines = csv.text.trim().split('\r\n');
      expect(lines[0]).toBe('id,skeleton,network,fitness,average,votes,good,score,weighted,glitchFlags,hidden,source,generation,parentId,createdAt,terms,character');
      expect(lines).toHaveLength(3);
      expect(lines[1]).toContain('"{""distance"":1.5}"');
      expect(csv.headers['content-disposition']).toContain('crowdanim-solutions.csv');
    });

    it('streams every vote with a pseudonymous rater id', async () => {
      const { h, raters } = await withVotes();
      const rows = (await request(h.app).get('/api/export/votes').expect(200)).body as { rater: string; solutionId: number; value: number; createdAt: string }[];
      expect(rows).toHaveLength(2);
      expect(rows.map((r) => r.value).sort()).toEqual([0, 1]);
      for (const row of rows) {
        expect(row.rater).toMatch(/^[0-9a-f]{16}$/);
        expect(raters.map((r) => r.raterId)).not.toContain(row.rater);
      }
      expect(new Set(rows.map((r) => r.rater)).size).toBe(2);
      // Stable: the same rater has the same pseudonym in every export.
      const again = (await request(h.app).get('/api/export/votes')).body as { rater: string }[];
      expect(again.map((r) => r.rater)).toEqual(rows.map((r) => r.rater));
      const csv = await request(h.app).get('/api/export/votes?format=csv').expect(200);
      expect(csv.text.split('\r\n')[0]).toBe('id,rater,solutionId,value,createdAt,simulated,glitch');
      expect(JSON.stringify(rows) + csv.text).not.toContain(raters[0]!.raterId);
    });

    it('streams more rows than one chunk, and an empty export is an empty array', async () => {
      const h = await makeApp();
      expect((await request(h.app).get('/api/export/solutions')).body).toEqual([]);
      expect((await request(h.app).get('/api/export/votes?format=csv')).text).toBe('id,rater,solutionId,value,createdAt,simulated,glitch\r\n');
      for (let i = 0; i < 1234; i++) await insertSolution(h.app);
      const rows = (await request(h.app).get('/api/export/solutions')).body as { id: number }[];
      expect(rows).toHaveLength(1234);
      expect(rows[1233]!.id).toBe(1234);
      expect((await request(h.app).get('/api/export/solutions?format=xml')).status).toBe(400);
    });
  });

  describe('unknown API paths', () => {
    it('are 404 not_found in JSON', async () => {
      const { app } = await makeApp();
      for (const [method, path] of [
        ['get', '/api/nothing'],
        ['post', '/api/nothing'],
        ['get', '/api'],
        ['get', '/api/solutions/1/nothing'],
      ] as const) {
        const res = await request(app)[method](path);
        expect(res.status, `${method} ${path}`).toBe(404);
        expect(errorCode(res)).toBe('not_found');
      }
    });

    it('a method a path does not serve is 405 with an Allow header naming the ones it does', async () => {
      const { app } = await makeApp();
      for (const [method, path, allow] of [
        ['post', '/api/health', 'GET, HEAD'],
        ['delete', '/api/solutions/1', 'GET, HEAD'],
        ['put', '/api/solutions', 'GET, HEAD, POST'],
        ['get', '/api/tasks', 'POST'],
        ['get', '/api/admin/critic/retrain', 'POST'],
        ['patch', '/api/critic/3', 'GET, HEAD'],
        ['delete', '/api/raters/me', 'GET, HEAD, PATCH'],
      ] as const) {
        const res = await request(app)[method](path);
        expect(res.status, `${method} ${path}`).toBe(405);
        expect(res.headers.allow, `${method} ${path}`).toBe(allow);
        expect(errorCode(res)).toBe('method_not_allowed');
      }
    });
  });
});
