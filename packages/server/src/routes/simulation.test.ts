import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { errorCode, insertSolution, makeApp, snapshot, forEachEngine } from '../test-support/harness.js';

forEachEngine(() => {
  describe('simulated crowd (CROWDANIM_SIMULATION)', () => {
    it('a normal server refuses simulated raters and changes nothing', async () => {
      const h = await makeApp();
      const { app } = h;
      const before = await snapshot(h);
      const res = await request(app).post('/api/raters').send({ simulated: true }).expect(403);
      expect(errorCode(res)).toBe('simulation_disabled');
      expect(await snapshot(h)).toEqual(before);
      await request(app).post('/api/raters').send({}).expect(201);
      expect(errorCode(await request(app).post('/api/raters').send({ simulated: 'yes' }).expect(400))).toBe('invalid_request');
    });

    it('a simulated-crowd server admits only simulated raters and marks them and their votes', async () => {
      const h = await makeApp({ simulation: true });
      const { app } = h;
      const before = await snapshot(h);
      expect(errorCode(await request(app).post('/api/raters').expect(403))).toBe('simulation_server');
      expect(await snapshot(h)).toEqual(before);
      const { raterId, token } = (await request(app).post('/api/raters').send({ simulated: true }).expect(201)).body as { raterId: string; token: string };
      expect(await h.value('SELECT simulated FROM raters WHERE id = ?', raterId)).toBe(1);
      const solutionId = await insertSolution(app);
      const auth = `Bearer ${token}`;
      const task = (await request(app).post('/api/tasks').set('Authorization', auth).expect(201)).body as { taskId: number; solutionId: number };
      expect(task.solutionId).toBe(solutionId);
      await request(app).post(`/api/tasks/${task.taskId}/rating`).set('Authorization', auth).send({ value: 1 }).expect(201);
      expect(await h.column('SELECT simulated FROM ratings')).toEqual([1]);
      const stats = (await request(app).get('/api/stats').expect(200)).body as { simulation: boolean; ratings: number; simulatedRatings: number };
      expect(stats).toMatchObject({ simulation: true, ratings: 1, simulatedRatings: 1 });
      const votes = (await request(app).get('/api/export/votes?format=json').expect(200)).body as { simulated: boolean }[];
      expect(votes.map((v) => v.simulated)).toEqual([true]);
    });
  });
});
