import { apiRoutes, cycleSchema } from '@crowdanim/core/api';
import { runEpisode } from '@crowdanim/core/sim';
import { pino } from 'pino';
import request from 'supertest';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadDemoSet } from '../demo/load.js';
import type { Resimulator } from '../services/solutions.js';
import { errorCode, makeApp, type Harness, forEachEngine } from '../test-support/harness.js';

/** Re-simulation in this thread: core's episode, as the pool's workers run it. */
const inlineResim: Resimulator = {
  run: (job) =>
    Promise.resolve().then(() => {
      const genome = new Float32Array(job.genome.buffer.slice(job.genome.byteOffset, job.genome.byteOffset + job.genome.byteLength));
      const result = runEpisode(job.config, genome);
      return { fitness: result.fitness, terms: { ...result.terms }, clip: result.clip, steps: result.steps, ms: 0 };
    }),
};

/** The frames of a BVH's MOTION section, each as its numbers. */
const bvhFrames = (text: string) => {
  const lines = text.split('\n');
  const at = lines.findIndex((l) => l.startsWith('Frame Time:'));
  return lines.slice(at + 1).filter((l) => l.trim() !== '').map((l) => l.trim().split(/\s+/).map(Number));
};

forEachEngine(() => {
  let h: Harness;
  let cycles: { id: number; fell: boolean; distance: number; body: ReturnType<typeof cycleSchema.parse> }[];

  beforeAll(async () => {
    h = await makeApp({ resim: inlineResim });
    await loadDemoSet(h.app.locals.repos, h.app.locals.services.solutions, pino({ level: 'silent' }));
    const ids = (await h.column('SELECT id FROM solutions ORDER BY id')) as number[];
    cycles = [];
    for (const id of ids) {
      const detail = (await request(h.app).get(`/api/solutions/${id}`).expect(200)).body as { terms: Record<string, number> };
      const res = await request(h.app).get(`/api/solutions/${id}/cycle`).expect(200);
      cycles.push({ id, fell: (detail.terms.fell ?? 0) > 0, distance: detail.terms.distance ?? 0, body: cycleSchema.parse(res.body) });
    }
  });

  describe('GET /api/solutions/:id/cycle', () => {
    it('answers every demo solution with its cycle or the reason; the walkers that walk have one, the falls none', () => {
      for (const { id, fell, body } of cycles) {
        expect(body.solutionId).toBe(id);
        if (fell) expect(body).toMatchObject({ found: false, reason: 'fell' });
      }
      const found = cycles.filter((c) => c.body.found);
      expect(found.length).toBeGreaterThanOrEqual(8);
      for (const { body } of found) {
        if (!body.found) continue;
        expect(body.seamErrorRad).toBeLessThanOrEqual(0.15);
        expect(body.endFrame).toBeGreaterThan(body.startFrame);
        expect(body.periodS).toBeCloseTo((body.endFrame - body.startFrame) / body.periods / body.fps, 9);
      }
      const seams = found.flatMap((c) => (c.body.found ? [c.body.seamErrorRad] : [])).sort((a, b) => a - b);
      expect(seams[Math.floor(seams.length / 2)]!).toBeLessThanOrEqual(0.05);
      const notFound = cycles.filter((c) => !c.body.found);
      expect(notFound.length).toBeGreaterThanOrEqual(5);
      for (const { body } of notFound) if (!body.found) expect(body.message.length).toBeGreaterThan(10);
    });

    it('is 404 for a solution that does not exist', async () => {
      const res = await request(h.app).get('/api/solutions/999999/cycle').expect(404);
      expect(errorCode(res)).toBe('not_found');
    });
  });

  describe('GET /api/solutions/:id/animation.gltf|bvh|dragonbones?cycle=', () => {
    const walking = () => cycles.find((c) => c.body.found && c.distance >= 10)!;
    const length = (c: { body: ReturnType<typeof cycleSchema.parse> }) => (c.body.found ? c.body.endFrame - c.body.startFrame : 0);

    it('whole is the default: the same file with and without it, cacheable for good', async () => {
      const { id } = walking();
      const plain = await request(h.app).get(`/api/solutions/${id}/animation.bvh`).expect(200);
      const whole = await request(h.app).get(`/api/solutions/${id}/animation.bvh?cycle=whole`).expect(200);
      expect(whole.text).toBe(plain.text);
      expect(whole.headers['cache-control']).toMatch(/immutable/);
    });

    it('root: the cycle\'s frames, both ends, the pelvis travelling by the stride; inplace: its first and last position equal', async () => {
      const c = walking();
      if (!c.body.found) throw new Error('no cycle');
      const root = bvhFrames((await request(h.app).get(`/api/solutions/${c.id}/animation.bvh?cycle=root`).expect(200)).text);
      expect(root).toHaveLength(length(c) + 1);
      // Xposition of the root in centimetres.
      expect((root.at(-1)![0]! - root[0]![0]!) / 100).toBeCloseTo(c.body.travel.x, 3);
      const inplaceRes = await request(h.app).get(`/api/solutions/${c.id}/animation.bvh?cycle=inplace`).expect(200);
      expect(inplaceRes.headers['content-disposition']).toMatch(/cycle-inplace\.bvh/);
      expect(inplaceRes.headers['cache-control']).not.toMatch(/immutable/);
      const inplace = bvhFrames(inplaceRes.text);
      expect(inplace).toHaveLength(length(c) + 1);
      expect(inplace.at(-1)![0]!).toBeCloseTo(inplace[0]![0]!, 2);
      // The joints' rotations are the root variant's.
      expect(inplace[5]!.slice(3)).toEqual(root[5]!.slice(3));
    });

    it('gltf and dragonbones: one file holds the whole clip and both cycles, the one ?cycle= names first, each lasting its part', async () => {
      const c = walking();
      if (!c.body.found) throw new Error('no cycle');
      const orders = { whole: ['whole', 'cycle_root', 'cycle_inplace'], root: ['cycle_root', 'whole', 'cycle_inplace'], inplace: ['cycle_inplace', 'whole', 'cycle_root'] } as const;
      for (const [variant, order] of Object.entries(orders)) {
        const gltf = await request(h.app).get(`/api/solutions/${c.id}/animation.gltf${variant === 'whole' ? '' : `?cycle=${variant}`}`).expect(200);
        expect(gltf.headers['cache-control']).not.toMatch(/immutable/);
        const json = JSON.parse(gltf.text) as { animations: { name: string; samplers: { input: number }[] }[]; accessors: { max?: number[] }[] };
        expect(json.animations.map((a) => a.name)).toEqual(order);
        for (const animation of json.animations.filter((a) => a.name !== 'whole')) {
          expect(json.accessors[animation.samplers[0]!.input]!.max![0]!).toBeCloseTo(length(c) / c.body.fps, 4);
        }
        const dragonbones = await request(h.app).get(`/api/solutions/${c.id}/animation.dragonbones${variant === 'whole' ? '' : `?cycle=${variant}`}`).expect(200);
        expect(dragonbones.headers['content-disposition']).toBe(`attachment; filename="crowdanim-${c.id}${variant === 'whole' ? '' : `-cycle-${variant}`}_ske.json"`);
        const data = JSON.parse(dragonbones.text) as { armature: { animation: { name: string; duration: number }[]; defaultActions: { gotoAndPlay: string }[] }[] };
        expect(data.armature[0]!.animation.map((a) => a.name)).toEqual(order);
        expect(data.armature[0]!.defaultActions).toEqual([{ gotoAndPlay: order[0] }]);
        expect(data.armature[0]!.animation.find((a) => a.name === 'cycle_root')!.duration).toBe(length(c));
      }
    });

    it('is 400 naming the valid values for any other cycle, and 422 no_cycle for a motion without one', async () => {
      const { id } = walking();
      for (const format of ['gltf', 'bvh', 'dragonbones']) {
        const res = await request(h.app).get(`/api/solutions/${id}/animation.${format}?cycle=loop`).expect(400);
        expect(errorCode(res)).toBe('invalid_request');
        expect(JSON.stringify(res.body)).toMatch(/whole, root, inplace/);
      }
      const none = cycles.find((c) => !c.body.found)!;
      for (const format of ['gltf', 'bvh', 'dragonbones']) {
        const res = await request(h.app).get(`/api/solutions/${none.id}/animation.${format}?cycle=root`).expect(422);
        expect(errorCode(res)).toBe('no_cycle');
        expect(res.body.error.message).toMatch(none.body.found ? /./ : new RegExp(none.body.reason));
      }
      // The whole clip is still there, alone in a file that holds several.
      const whole = JSON.parse((await request(h.app).get(`/api/solutions/${none.id}/animation.gltf`).expect(200)).text) as { animations: { name: string }[] };
      expect(whole.animations.map((a) => a.name)).toEqual(['whole']);
      await request(h.app).get(`/api/solutions/${none.id}/animation.dragonbones`).expect(200);
    });

    it('is in the route table with its query and its 422', () => {
      expect(apiRoutes.getAnimation.query).toBeDefined();
      expect(apiRoutes.getAnimation.errors[422].codes).toEqual(['no_cycle']);
      expect(apiRoutes.getCycle.path).toBe('/api/solutions/:id/cycle');
    });
  });
});
