import { decodeClip, genomeToBytes, runEpisode } from '@crowdanim/core/sim';
import request from 'supertest';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ResimTimeoutError } from '../resim/errors.js';
import { ResimPool } from '../resim/pool.js';
import { binaryParser, errorCode, makeApp, newRater, snapshot, type Harness, forEachEngine } from '../test-support/harness.js';
import { FIXTURE_CONFIG, uploadFixture, type UploadFixture } from '../test-support/upload-fixture.js';
import { newToken } from '../services/tokens.js';

let pool: ResimPool;
let fixture: UploadFixture;

beforeAll(async () => {
  pool = new ResimPool({ size: 1 });
  fixture = uploadFixture();
  await pool.ready();
});
afterAll(() => pool.close());

function harness(options: Parameters<typeof makeApp>[0] = {}): Promise<Harness> {
  return makeApp({ resim: pool, ...options });
}

function body(overrides: Record<string, unknown> = {}): Record<string, unknown> {
  return { config: fixture.config, genome: fixture.genome, fitness: fixture.fitness, ...overrides };
}

/** Little-endian float32 bytes of values, base64. */
function base64Of(values: number[]): string {
  return Buffer.from(genomeToBytes(Float32Array.from(values))).toString('base64');
}

/** Sends a rejected upload and checks its status, code, and that the database did not change. */
async function rejected(h: Harness, auth: string | undefined, payload: unknown, status: number, code: string, raw?: string) {
  const before = await snapshot(h);
  let req = request(h.app).post('/api/solutions');
  if (auth) req = req.set('Authorization', auth);
  const res = raw !== undefined ? await req.set('Content-Type', 'application/json').send(raw) : await req.send(payload as object);
  expect(res.status).toBe(status);
  expect(res.headers['content-type']).toMatch(/application\/json/);
  expect(errorCode(res)).toBe(code);
  expect(typeof (res.body as { error: { message: unknown } }).error.message).toBe('string');
  expect(JSON.stringify(res.body)).not.toMatch(/at .*\.ts:\d+|SELECT|INSERT/);
  expect(await snapshot(h)).toEqual(before);
  return res;
}

forEachEngine(() => {
  describe('POST /api/solutions', () => {
    it('re-simulates scenarios (terrain and pushes) exactly, and stores the clip with its world', async () => {
      const h = await harness();
      const { auth } = await newRater(h.app);
      const scenarios = [{ terrain: { kind: 'stairs', start: 0.6 } }, { pushes: [{ time: 0.2, body: 'torso', impulse: { x: 20 } }] }];
      const withWorld = uploadFixture(2, { ...FIXTURE_CONFIG, scenarios, fitness: { terminate: false, acrossScenarios: 'worst' } });
      const res = await request(h.app).post('/api/solutions').set('Authorization', auth).send({ config: withWorld.config, genome: withWorld.genome, fitness: withWorld.fitness }).expect(201);
      expect((res.body as { fitness: number }).fitness).toBe(withWorld.fitness);
      const { id } = res.body as { id: number };
      const clip = decodeClip(new Uint8Array((await request(h.app).get(`/api/solutions/${id}/clip`).buffer(true).parse(binaryParser).expect(200)).body as Buffer));
      expect(clip.version).toBe(2);
      expect(clip.world?.terrain).toBe('stairs');
      const detail = (await request(h.app).get(`/api/solutions/${id}`).expect(200)).body as { config: { scenarios: unknown[] } };
      expect(detail.config.scenarios).toHaveLength(2);
      // A fitness that is not the scenarios' worst is refused as any mismatch.
      await rejected(h, auth, { config: withWorld.config, genome: withWorld.genome, fitness: withWorld.fitness + 1 }, 422, 'fitness_mismatch');
    });

    it('stores a verified upload with the server\'s own fitness, terms and clip', async () => {
      const h = await harness();
      const { auth, raterId } = await newRater(h.app);
      const res = await request(h.app).post('/api/solutions').set('Authorization', auth).send(body({ generation: 7, source: 'browser' })).expect(201);
      const { id, fitness, terms } = res.body as { id: number; fitness: number; terms: Record<string, number> };
      expect(fitness).toBe(fixture.fitness);
      expect(terms).toEqual(fixture.terms);
      expect(res.headers.location).toBe(`/api/solutions/${id}`);

      const detail = (await request(h.app).get(`/api/solutions/${id}`).expect(200)).body as Record<string, unknown>;
      expect(detail).toMatchObject({
        id,
        skeleton: 'walker-v1',
        network: '21:4:4',
        fitness: fixture.fitness,
        terms: fixture.terms,
        average: null,
        votes: 0,
        good: null,
        source: 'browser',
        generation: 7,
        parentId: null,
        children: [],
      });
      expect((detail.config as { episodeSeconds: number }).episodeSeconds).toBe(0.5);
      expect(new Date(detail.createdAt as string).toISOString()).toBe(detail.createdAt);

      const clip = await request(h.app).get(`/api/solutions/${id}/clip`).buffer(true).parse(binaryParser).expect(200);
      expect(clip.headers['content-type']).toBe('application/octet-stream');
      const expected = runEpisode(FIXTURE_CONFIG, fixture.genomeValues);
      expect(Buffer.compare(clip.body as Buffer, Buffer.from(expected.clip))).toBe(0);
      expect(decodeClip(new Uint8Array(clip.body as Buffer)).skeleton).toBe('walker-v1');

      const genome = await request(h.app).get(`/api/solutions/${id}/genome`).buffer(true).parse(binaryParser).expect(200);
      expect(genome.headers['content-type']).toBe('application/octet-stream');
      expect((genome.body as Buffer).toString('base64')).toBe(fixture.genome);

      const row = (await h.one<{ contributor_id: string; config: string }>('SELECT s.contributor_id, p.config FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id'))!;
      expect({ contributor: row.contributor_id, initial: (JSON.parse(row.config) as { initialPopulation: unknown }).initialPopulation }).toEqual({ contributor: raterId, initial: [] });
    });

    it('links a child to an existing parent', async () => {
      const h = await harness();
      const { auth } = await newRater(h.app);
      const parent = (await request(h.app).post('/api/solutions').set('Authorization', auth).send(body()).expect(201)).body as { id: number };
      const child = (await request(h.app).post('/api/solutions').set('Authorization', auth).send(body({ parentId: parent.id })).expect(201)).body as { id: number };
      expect((await request(h.app).get(`/api/solutions/${parent.id}`)).body).toMatchObject({ children: [child.id] });
      expect((await request(h.app).get(`/api/solutions/${child.id}`)).body).toMatchObject({ parentId: parent.id, source: 'api' });
    });

    it('accepts a whole SkeletonSpec equal to a built-in and stores it by id', async () => {
      const { builtInSkeletons } = await import('@crowdanim/core/schema');
      const h = await harness();
      const { auth } = await newRater(h.app);
      const config = { ...FIXTURE_CONFIG, skeleton: structuredClone(builtInSkeletons['walker-v1']) };
      const res = await request(h.app).post('/api/solutions').set('Authorization', auth).send(body({ config })).expect(201);
      expect((await request(h.app).get(`/api/solutions/${(res.body as { id: number }).id}`)).body).toMatchObject({ skeleton: 'walker-v1' });
    });

    describe('rejects, changing nothing', () => {
      it('without a token, or with a forged or malformed one (401)', async () => {
        const h = await harness();
        await newRater(h.app);
        await rejected(h, undefined, body(), 401, 'unauthorized');
        await rejected(h, `Bearer ${newToken()}`, body(), 401, 'unauthorized');
        await rejected(h, 'Bearer not-a-token', body(), 401, 'unauthorized');
        await rejected(h, 'Basic dXNlcjpwYXNz', body(), 401, 'unauthorized');
      });

      it('malformed JSON (400 invalid_json)', async () => {
        const h = await harness();
        const { auth } = await newRater(h.app);
        await rejected(h, auth, undefined, 400, 'invalid_json', '{"config": {}, "genome": ');
        await rejected(h, auth, undefined, 400, 'invalid_json', '{"fitness": NaN}');
      });

      it('a body over the limit (413 payload_too_large)', async () => {
        const h = await harness({ bodyLimitBytes: 64 * 1024 });
        const { auth } = await newRater(h.app);
        await rejected(h, auth, body({ genome: 'A'.repeat(70 * 1024) }), 413, 'payload_too_large');
      });

      it('a body over the default limit of 3 MB', async () => {
        const h = await harness();
        const { auth } = await newRater(h.app);
        await rejected(h, auth, body({ genome: 'A'.repeat(3 * 1024 * 1024 + 10) }), 413, 'payload_too_large');
      });

      it('missing or mistyped fields (400 invalid_request naming the field)', async () => {
        const h = await harness();
        const { auth } = await newRater(h.app);
        const noFitness = await rejected(h, auth, { config: fixture.config, genome: fixture.genome }, 400, 'invalid_request');
        expect((noFitness.body as { error: { message: string } }).error.message).toContain('fitness');
        const noConfig = await rejected(h, auth, { genome: fixture.genome, fitness: 1 }, 400, 'invalid_request');
        expect((noConfig.body as { error: { message: string } }).error.message).toContain('config');
        await rejected(h, auth, body({ config: 'walker' }), 400, 'invalid_request');
        // What the document's genome pattern refuses: not base64, not whole float32 values, not canonical.
        for (const genome of ['not base64!', '0', 'AAAA', Buffer.from([1, 2, 3]).toString('base64'), 'AAAAAB==', 'AAAAAA=', '']) {
          const refused = await rejected(h, auth, body({ genome }), 400, 'invalid_request');
          expect((refused.body as { error: { message: string } }).error.message, genome).toContain('genome');
        }
        await rejected(h, auth, body({ fitness: '1.5' }), 400, 'invalid_request');
        await rejected(h, auth, body({ source: 'demo' }), 400, 'invalid_request');
        await rejected(h, auth, body({ generation: -1 }), 400, 'invalid_request');
        await rejected(h, auth, body({ parentId: 0 }), 400, 'invalid_request');
        await rejected(h, auth, [body()], 400, 'invalid_request');
      });

      it('a genome of the wrong length for the network (422 invalid_genome)', async () => {
        const h = await harness();
        const { auth } = await newRater(h.app);
        const short = await rejected(h, auth, body({ genome: base64Of(Array.from(fixture.genomeValues).slice(1)) }), 422, 'invalid_genome');
        expect((short.body as { error: { message: string } }).error.message).toContain(`needs ${fixture.genomeLength}`);
        await rejected(h, auth, body({ genome: base64Of([1, 2, 3]) }), 422, 'invalid_genome');
        // The paper's 21:30:30:30:4 network needs 2644 values, not the fixture's.
        await rejected(h, auth, body({ config: { ...FIXTURE_CONFIG, network: { hidden: [30, 30, 30] } } }), 422, 'invalid_genome');
      });

      it('NaN or an infinity in the genome (422 invalid_genome)', async () => {
        const h = await harness();
        const { auth } = await newRater(h.app);
        for (const bad of [NaN, Infinity, -Infinity]) {
          const values = Array.from(fixture.genomeValues);
          values[3] = bad;
          const res = await rejected(h, auth, body({ genome: base64Of(values) }), 422, 'invalid_genome');
          expect((res.body as { error: { message: string } }).error.message).toContain('value 3');
        }
      });

      it('an unknown skeleton (422 unknown_skeleton)', async () => {
        const h = await harness();
        const { auth } = await newRater(h.app);
        const res = await rejected(h, auth, body({ config: { ...FIXTURE_CONFIG, skeleton: 'centipede-v1' } }), 422, 'unknown_skeleton');
        expect((res.body as { error: { message: string } }).error.message).toContain('centipede-v1');
      });

      it('a config out of bounds or with unknown fields (422 invalid_config naming the field)', async () => {
        const h = await harness();
        const { auth } = await newRater(h.app);
        const long = await rejected(h, auth, body({ config: { ...FIXTURE_CONFIG, episodeSeconds: 61 } }), 422, 'invalid_config');
        expect((long.body as { error: { message: string } }).error.message).toContain('config.episodeSeconds');
        await rejected(h, auth, body({ config: { ...FIXTURE_CONFIG, network: { hidden: [4, 4, 4, 4, 4, 4, 4] } } }), 422, 'invalid_config');
        await rejected(h, auth, body({ config: { ...FIXTURE_CONFIG, network: { hidden: [257] } } }), 422, 'invalid_config');
        await rejected(h, auth, body({ config: { ...FIXTURE_CONFIG, colour: 'red' } }), 422, 'invalid_config');
      });

      it('a changed spec under a built-in skeleton id (422 invalid_config)', async () => {
        const { builtInSkeletons } = await import('@crowdanim/core/schema');
        const h = await harness();
        const { auth } = await newRater(h.app);
        const spec = structuredClone(builtInSkeletons['walker-v1']!) as { bodies: { density: number }[] };
        spec.bodies[0]!.density *= 2;
        const res = await rejected(h, auth, body({ config: { ...FIXTURE_CONFIG, skeleton: spec } }), 422, 'invalid_config');
        expect((res.body as { error: { message: string } }).error.message).toContain('own id');
      });

      it('a parent that does not exist (422 unknown_parent)', async () => {
        const h = await harness();
        const { auth } = await newRater(h.app);
        await rejected(h, auth, body({ parentId: 999 }), 422, 'unknown_parent');
      });

      it('a fitness claim that is not exactly the re-simulated one (422 fitness_mismatch)', async () => {
        const h = await harness();
        const { auth } = await newRater(h.app);
        // The nearest double above the true fitness: off by one unit in the last place.
        const view = new DataView(new ArrayBuffer(8));
        view.setFloat64(0, fixture.fitness);
        view.setBigUint64(0, view.getBigUint64(0) + 1n);
        const nextUp = view.getFloat64(0);
        expect(nextUp).not.toBe(fixture.fitness);
        const res = await rejected(h, auth, body({ fitness: nextUp }), 422, 'fitness_mismatch');
        expect((res.body as { error: { message: string } }).error.message).toContain(String(fixture.fitness));
        await rejected(h, auth, body({ fitness: fixture.fitness + 1 }), 422, 'fitness_mismatch');
      });

      it('when re-simulation times out (503 resimulation_timeout with Retry-After)', async () => {
        const h = await makeApp({ resim: { run: () => Promise.reject(new ResimTimeoutError('re-simulation took longer than 10 ms')) } });
        const { auth } = await newRater(h.app);
        const res = await rejected(h, auth, body(), 503, 'resimulation_timeout');
        expect(res.headers['retry-after']).toBeDefined();
      });

      it('past the per-rater upload limit (429 rate_limited)', async () => {
        const h = await harness({ rateLimits: { upload: 2 } });
        const { auth } = await newRater(h.app);
        await request(h.app).post('/api/solutions').set('Authorization', auth).send(body()).expect(201);
        await request(h.app).post('/api/solutions').set('Authorization', auth).send(body()).expect(201);
        await rejected(h, auth, body(), 429, 'rate_limited');
        const other = await newRater(h.app);
        await request(h.app).post('/api/solutions').set('Authorization', other.auth).send(body()).expect(201);
      });
    });
  });
});
