import { decodeClip, parseExperimentConfig, runEpisode, skeletonSpecOf } from '@crowdanim/core/sim';
import { skeletonTree } from '@crowdanim/core/export';
import { pino } from 'pino';
import request from 'supertest';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { Quaternion, Vector3 } from 'three';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
// @ts-expect-error gltf-validator ships no type declarations
import validator from 'gltf-validator';
import { loadDemoSet } from '../demo/load.js';
import type { Resimulator } from '../services/solutions.js';
import { binaryParser, errorCode, makeApp, snapshot, type Harness, forEachEngine } from '../test-support/harness.js';

/** Re-simulation in this thread: core's episode, as the pool's workers run it. */
const inlineResim: Resimulator = {
  run: (job) =>
    Promise.resolve().then(() => {
      const genome = new Float32Array(job.genome.buffer.slice(job.genome.byteOffset, job.genome.byteOffset + job.genome.byteLength));
      const result = runEpisode(job.config, genome);
      return { fitness: result.fitness, terms: { ...result.terms }, clip: result.clip, steps: result.steps, ms: 0 };
    }),
};

interface ValidationReport {
  issues: { numErrors: number; numWarnings: number; messages: { code: string; message: string; pointer?: string; severity: number }[] };
}
const validateGltf = (text: string) =>
  (validator as { validateString: (json: string, options: object) => Promise<ValidationReport> }).validateString(text, { uri: 'animation.gltf' });

forEachEngine(() => {
  let h: Harness;
  let ids: number[];

  beforeAll(async () => {
    h = await makeApp({ resim: inlineResim });
    const loaded = await loadDemoSet(h.app.locals.repos, h.app.locals.services.solutions, pino({ level: 'silent' }));
    expect(loaded.loaded).toBeGreaterThan(10);
    ids = ((await h.column('SELECT id FROM solutions ORDER BY id')) as number[]);
  });

  async function stored(id: number) {
    const detail = (await request(h.app).get(`/api/solutions/${id}`).expect(200)).body as { config: unknown };
    const clip = decodeClip(new Uint8Array((await request(h.app).get(`/api/solutions/${id}/clip`).buffer(true).parse(binaryParser).expect(200)).body as Buffer));
    return { spec: skeletonSpecOf(parseExperimentConfig(detail.config)), clip };
  }

  describe('GET /api/solutions/:id/animation.gltf', () => {
    it('passes the Khronos glTF-Validator with no errors and no warnings for every demo solution: a skinned mesh on a joint per body, the whole clip and its cycles', async () => {
      let withCycles = 0;
      for (const id of ids) {
        const res = await request(h.app).get(`/api/solutions/${id}/animation.gltf`).expect(200);
        expect(res.headers['content-type']).toMatch(/^model\/gltf\+json/);
        expect(res.headers['content-disposition']).toBe(`inline; filename="crowdanim-${id}.gltf"`);
        const report = await validateGltf(res.text);
        const problems = report.issues.messages.filter((m) => m.severity <= 1);
        expect(problems, `solution ${id}: ${JSON.stringify(problems.slice(0, 3))}`).toEqual([]);
        expect([report.issues.numErrors, report.issues.numWarnings]).toEqual([0, 0]);
        const { spec, clip } = await stored(id);
        const json = JSON.parse(res.text) as { skins: { joints: number[] }[]; nodes: { name: string }[]; animations: { name: string; channels: unknown[] }[]; accessors: { count: number }[] };
        expect(json.skins[0]!.joints.map((n) => json.nodes[n]!.name)).toEqual(skeletonTree(spec).map((b) => b.name));
        expect(json.animations[0]!.name).toBe('whole');
        for (const animation of json.animations) expect(animation.channels).toHaveLength(spec.bodies.length * 2);
        expect(['whole', 'whole,cycle_root,cycle_inplace']).toContain(json.animations.map((a) => a.name).join());
        if (json.animations.length === 3) withCycles++;
        expect(clip.frames.length).toBeGreaterThan(0);
      }
      expect(withCycles).toBeGreaterThanOrEqual(8);
    });
  });

  describe('GET /api/solutions/:id/animation.dragonbones', () => {
    it('is DragonBones JSON 5.5 for every demo solution, downloaded as crowdanim-<id>_ske.json: a bone and a slot per body, the whole clip at the clip\'s rate', async () => {
      for (const id of ids) {
        const res = await request(h.app).get(`/api/solutions/${id}/animation.dragonbones`).expect(200);
        expect(res.headers['content-type']).toMatch(/^application\/json/);
        expect(res.headers['content-disposition']).toBe(`attachment; filename="crowdanim-${id}_ske.json"`);
        const { spec, clip } = await stored(id);
        const data = JSON.parse(res.text) as { version: string; frameRate: number; armature: { bone: { name: string }[]; slot: unknown[]; animation: { name: string; duration: number }[] }[] };
        expect(data.version).toBe('5.5');
        expect(data.frameRate).toBe(clip.fps);
        expect(data.armature[0]!.bone.map((b) => b.name)).toEqual(skeletonTree(spec).map((b) => b.name));
        expect(data.armature[0]!.slot).toHaveLength(spec.bodies.length);
        expect(data.armature[0]!.animation[0]).toMatchObject({ name: 'whole', duration: clip.frames.length - 1 });
      }
    });
  });

  describe('GET /api/solutions/:id/animation.bvh', () => {
    it('is read back by three.js\'s BVHLoader with the clip\'s joints, frames, frame time and joint angles, for every demo solution', async () => {
      for (const id of ids) {
        const res = await request(h.app).get(`/api/solutions/${id}/animation.bvh`).expect(200);
        expect(res.headers['content-type']).toMatch(/^text\/plain/);
        const { spec, clip } = await stored(id);
        const { skeleton, clip: animation } = new BVHLoader().parse(res.text);
        const joints = skeleton.bones.filter((b) => b.name !== 'ENDSITE');
        expect(joints.map((b) => b.name)).toEqual(skeletonTree(spec).map((b) => b.name));
        const rotation = animation.tracks.find((t) => t.name === `${joints[1]!.name}.quaternion`)!;
        expect(rotation.times).toHaveLength(clip.frames.length);
        expect(rotation.times[1]! - rotation.times[0]!).toBeCloseTo(1 / clip.fps, 6);
        // A sampled joint angle: the second body's rotation relative to its parent, about Z.
        const tree = skeletonTree(spec);
        const body = tree[1]!;
        const parent = tree[body.parent]!;
        const f = Math.floor(clip.frames.length / 2);
        const q = new Quaternion().fromArray(Array.from(rotation.values.slice(f * 4, f * 4 + 4)));
        const axis = new Vector3(1, 0, 0).applyQuaternion(q);
        const expected = clip.frames[f]![body.index]![2] - clip.frames[f]![parent.index]![2];
        expect(Math.cos(Math.atan2(axis.y, axis.x) - expected)).toBeCloseTo(1, 6);
        // The root's position track follows the pelvis (centimetres).
        const position = animation.tracks.find((t) => t.name === `${joints[0]!.name}.position`)!;
        expect(position.values[f * 3]).toBeCloseTo(clip.frames[f]![tree[0]!.index]![0] * 100, 2);
      }
    });
  });

  describe('GET /api/solutions/:id/poster.png', () => {
    it('is a 1200 x 630 PNG of one frame, cacheable for good; 404 for an unknown solution', async () => {
      const res = await request(h.app).get(`/api/solutions/${ids[0]}/poster.png`).buffer(true).parse(binaryParser).expect(200);
      expect(res.headers['content-type']).toBe('image/png');
      expect(res.headers['cache-control']).toMatch(/immutable/);
      const png = res.body as Buffer;
      expect(png.subarray(1, 4).toString('latin1')).toBe('PNG');
      // IHDR: width and height, big-endian, at bytes 16 and 20.
      expect([png.readUInt32BE(16), png.readUInt32BE(20)]).toEqual([1200, 630]);
      expect(png.length).toBeGreaterThan(5000);
      expect(errorCode(await request(h.app).get('/api/solutions/9999/poster.png').expect(404))).toBe('not_found');
    });
  });

  describe('link previews', () => {
    it("a solution's page and its embed carry Open Graph and Twitter card tags with the poster; other pages do not", async () => {
      const dir = mkdtempSync(join(tmpdir(), 'crowdanim-client-'));
      writeFileSync(join(dir, 'index.html'), '<!doctype html><html><head><title>crowdanim</title></head><body></body></html>');
      const site = await h.another({ clientDir: dir });
      const id = ids[0]!;
      for (const path of [`/solutions/${id}`, `/embed/${id}`]) {
        const page = await request(site.app).get(path).set('Host', 'crowd.example').expect(200);
        expect(page.text).toContain(`<meta property="og:image" content="http://crowd.example/api/solutions/${id}/poster.png" />`);
        expect(page.text).toContain('<meta name="twitter:card" content="summary_large_image" />');
        expect(page.text).toMatch(/<meta property="og:title" content="crowdanim solution \d+: [a-z]+-v1" \/>/);
        expect(page.text).toMatch(/<meta property="og:description" content="A physically simulated [a-z]+, evolved: [-0-9.]+ m forward; (not rated yet|\d+% of \d+ raters? call it natural)\." \/>/);
      }
      for (const path of ['/', '/solutions/9999', '/rate']) expect((await request(site.app).get(path).expect(200)).text).not.toContain('og:image');
    });
  });

  describe('animation export errors', () => {
    it('an unknown solution is 404, an unsupported format 400 naming the formats; nothing changes', async () => {
      const before = await snapshot(h);
      expect(errorCode(await request(h.app).get('/api/solutions/9999/animation.gltf').expect(404))).toBe('not_found');
      expect(errorCode(await request(h.app).get('/api/solutions/abc/animation.bvh').expect(404))).toBe('not_found');
      const fbx = await request(h.app).get(`/api/solutions/${ids[0]}/animation.fbx`).expect(400);
      expect(errorCode(fbx)).toBe('invalid_request');
      expect((fbx.body as { error: { message: string } }).error.message).toMatch(/use one of animation.gltf, animation.bvh, animation.dragonbones/);
      expect(await snapshot(h)).toEqual(before);
    });
  });
});
