import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { apiRoutes, ApiError, checkResponse, createApiClient, type ApiClient, type OperationId } from '@crowdanim/core/api';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ResimPool } from '../resim/pool.js';
import { answeredOperations } from '../test-support/contract-check.js';
import { forEachEngine, makeApp } from '../test-support/harness.js';
import { uploadFixture } from '../test-support/upload-fixture.js';

/**
 * A tour of the whole HTTP API through core's typed client against a real
 * listening server: every operation of the route table is called at least
 * once, each answer is checked twice (by the server-side contract check
 * against the generated OpenAPI document, and by the client against core's
 * schemas), and a route added to the table without a call here fails.
 */

let pool: ResimPool;
beforeAll(async () => {
  pool = new ResimPool({ size: 1 });
  await pool.ready();
});
afterAll(() => pool.close());

const ADMIN_TOKEN = 'contract-tour-admin-token-0123456789';

async function listening(): Promise<{ base: string; server: Server }> {
  const h = await makeApp({ resim: pool, adminToken: ADMIN_TOKEN });
  const server = createServer(h.app);
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  return { base: `http://127.0.0.1:${(server.address() as AddressInfo).port}`, server };
}

async function raw(url: string): Promise<Response> {
  const response = await fetch(url);
  await response.arrayBuffer();
  return response;
}

const rejection = (promise: Promise<unknown>): Promise<ApiError> =>
  promise.then(
    () => {
      throw new Error('expected an error answer');
    },
    (error: unknown) => error as ApiError,
  );

forEachEngine(() => {
  describe('the HTTP contract, route by route', () => {
    it('every operation answers as the contract says, through the typed client', async () => {
      const { base, server } = await listening();
      try {
        const anonymous = createApiClient({ baseUrl: base, check: checkResponse });
        expect((await anonymous.health()).ok).toBe(true);
        expect((await raw(`${base}/api/openapi.json`)).status).toBe(200);
        expect((await anonymous.stats()).solutions).toBe(0);

        const rater = await anonymous.createRater();
        const api: ApiClient = anonymous.withToken(rater.token);
        const fixture = uploadFixture();
        const { id } = await api.upload({ config: fixture.config, genome: fixture.genome, fitness: fixture.fitness, source: 'batch' });

        expect((await anonymous.listSolutions({ sort: 'recent', limit: 5 })).items.map((s) => s.id)).toEqual([id]);
        expect((await anonymous.solution(id)).source).toBe('batch');
        expect((await anonymous.clip(id)).length).toBeGreaterThan(0);
        expect((await anonymous.genome(id)).length).toBe(fixture.genomeLength * 4);
        for (const url of [anonymous.urls.poster(id), anonymous.urls.animation(id, 'gltf'), anonymous.urls.animation(id, 'bvh')]) expect((await raw(url)).status, url).toBe(200);
        // The fixture's short episode has no gait cycle: the answer says why, and a cycle export is 422.
        const cycle = await anonymous.cycle(id);
        expect(cycle.solutionId).toBe(id);
        if (!cycle.found) expect((await raw(anonymous.urls.animation(id, 'bvh', 'root'))).status).toBe(422);

        // Nobody rates their own solution: a second rater does.
        expect(await api.requestTask()).toBeNull();
        const voter = anonymous.withToken((await anonymous.createRater()).token);
        const task = await voter.requestTask();
        expect(task?.solutionId).toBe(id);
        // The only solution is the open task's: nothing to fetch ahead.
        expect(await voter.requestTask({ ahead: true })).toBeNull();
        // Handed back and asked for again: the same solution, a new task.
        await voter.releaseTask(task!.taskId);
        const again = await voter.requestTask();
        expect(again?.solutionId).toBe(id);
        expect(again?.taskId).not.toBe(task!.taskId);
        expect((await voter.rate(again!.taskId, { value: 1 })).votes).toBe(1);
        expect((await rejection(voter.rate(again!.taskId, { value: 1 }))).code).toBe('task_used');
        expect((await rejection(voter.releaseTask(again!.taskId))).code).toBe('task_used');

        expect((await voter.ownProfile()).votes).toBe(1);
        expect((await api.setDisplayName('Tour Guide')).displayName).toBe('Tour Guide');
        expect((await api.leaderboards({ limit: 3 })).contributors.map((row) => [row.name, row.you])).toEqual([['Tour Guide', true]]);

        expect((await anonymous.criticStatus()).critic).toBeNull();
        expect(await anonymous.newestCritic()).toBeNull();
        expect((await rejection(anonymous.critic(1))).status).toBe(404);
        for (const path of ['/api/critic/model.json', '/api/critic/weights.bin']) expect((await raw(`${base}${path}`)).status, path).toBe(404);

        for (const path of ['/api/export/solutions', '/api/export/votes', '/api/export/pair-votes', '/api/export/solutions?format=csv', '/api/export/votes?format=csv'])
          expect((await raw(`${base}${path}`)).status, path).toBe(200);

        const admin = anonymous.withToken(ADMIN_TOKEN);
        expect((await admin.admin.setHidden(id, false)).action).toBeTruthy();
        expect((await admin.admin.setBanned(rater.raterId, false)).target).toContain(rater.raterId);
        expect((await admin.admin.refitReliability()).votes).toBe(1);
        expect((await admin.admin.refitComparisons()).pairVotes).toBe(0);
        expect((await admin.admin.retrainCritic()).outcome).toBe('rejected');
        expect((await admin.admin.setGold(id, 'good')).action).toBeTruthy();
        expect((await admin.admin.log({ limit: 10 })).items.map((entry) => entry.action)).toEqual(['gold', 'critic_retrain', 'unban', 'unhide']);
        expect((await rejection(api.admin.log())).code).toBe('forbidden');

        const missed = (Object.keys(apiRoutes) as OperationId[]).filter((operation) => !answeredOperations().has(operation));
        expect(missed, 'operations the tour did not call').toEqual([]);
      } finally {
        await new Promise<void>((resolve) => server.close(() => resolve()));
      }
    });
  });
});
