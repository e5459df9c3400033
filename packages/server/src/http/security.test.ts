import { mkdtempSync, mkdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { openDatabase } from '../db/open.js';
import { errorCode, forEachEngine, makeApp, makeSqliteApp } from '../test-support/harness.js';

describe('security headers', () => {
  it('sends helmet\'s headers with a CSP the client works under, and no X-Powered-By', async () => {
    const { app } = await makeSqliteApp();
    const res = await request(app).get('/api/health');
    const csp = res.headers['content-security-policy'] as string;
    expect(csp).toContain("default-src 'self'");
    expect(csp).toContain("script-src 'self'");
    expect(csp).toContain("worker-src 'self' blob:");
    expect(csp).toContain("style-src 'self' 'unsafe-inline'");
    expect(csp).toContain("connect-src 'self'");
    expect(csp).toContain("frame-ancestors 'none'");
    expect(csp).not.toContain('upgrade-insecure-requests');
    expect(res.headers['x-content-type-options']).toBe('nosniff');
    expect(res.headers['x-frame-options']).toBe('SAMEORIGIN');
    expect(res.headers['referrer-policy']).toBe('no-referrer');
    expect(res.headers['x-powered-by']).toBeUndefined();
    expect(res.headers['x-request-id']).toMatch(/^[0-9a-f-]{36}$/);
  });
});

describe('framing', () => {
  it('only the embeddable player may be framed, by any site; every other page and the API by none', async () => {
    const { app } = await makeSqliteApp();
    const embed = await request(app).get('/embed/3');
    expect(embed.headers['content-security-policy']).toContain('frame-ancestors *');
    expect(embed.headers['content-security-policy']).toContain("script-src 'self'");
    expect(embed.headers['x-frame-options']).toBeUndefined();
    for (const path of ['/solutions/3', '/', '/embed/3/more', '/api/solutions/3']) {
      const res = await request(app).get(path);
      expect(res.headers['content-security-policy'], path).toContain("frame-ancestors 'none'");
      expect(res.headers['x-frame-options'], path).toBe('SAMEORIGIN');
    }
  });
});

describe('CORS', () => {
  it('is off unless configured', async () => {
    const { app } = await makeSqliteApp();
    const res = await request(app).get('/api/health').set('Origin', 'https://elsewhere.example');
    expect(res.headers['access-control-allow-origin']).toBeUndefined();
    const preflight = await request(app).options('/api/tasks').set('Origin', 'https://elsewhere.example').set('Access-Control-Request-Method', 'POST');
    expect(preflight.headers['access-control-allow-origin']).toBeUndefined();
  });

  it('allows the configured origins only', async () => {
    const { app } = await makeSqliteApp({ corsOrigins: ['https://studio.example'] });
    const ok = await request(app).get('/api/health').set('Origin', 'https://studio.example');
    expect(ok.headers['access-control-allow-origin']).toBe('https://studio.example');
    const preflight = await request(app)
      .options('/api/tasks')
      .set('Origin', 'https://studio.example')
      .set('Access-Control-Request-Method', 'POST')
      .expect(204);
    expect(preflight.headers['access-control-allow-headers']).toContain('Authorization');
    const other = await request(app).get('/api/health').set('Origin', 'https://evil.example');
    expect(other.headers['access-control-allow-origin']).toBeUndefined();
  });
});

describe('rate limits', () => {
  // On PostgreSQL the buckets are shared (PgRateLimiter) and a request's per-IP and per-rater takes are answered together.
  forEachEngine(() => {
    it('limits requests per IP address (429 rate_limited)', async () => {
      const { app, clock } = await makeApp({ rateLimits: { perIp: 5, windowMs: 10_000 } });
      for (let i = 0; i < 5; i++) await request(app).get('/api/health').expect(200);
      const res = await request(app).get('/api/stats').expect(429);
      expect(errorCode(res)).toBe('rate_limited');
      expect(res.headers['retry-after']).toBe('2');
      clock.advance(2_000);
      await request(app).get('/api/health').expect(200);
    });

    it('answers an empty per-IP bucket first: before a bad token, an unknown path or a wrong method', async () => {
      const { app } = await makeApp({ rateLimits: { perIp: 1, windowMs: 60_000 } });
      await request(app).get('/api/health').expect(200);
      for (const res of [
        await request(app).post('/api/tasks').set('Authorization', 'Bearer not-a-token'),
        await request(app).get('/api/no-such-thing'),
        await request(app).delete('/api/health'),
      ]) {
        expect(res.status).toBe(429);
        expect(errorCode(res)).toBe('rate_limited');
      }
    });

    it('limits requests per rater', async () => {
      const { app } = await makeApp({ rateLimits: { perRater: 3 } });
      const { token } = (await request(app).post('/api/raters').expect(201)).body as { token: string };
      for (let i = 0; i < 3; i++) await request(app).post('/api/tasks').set('Authorization', `Bearer ${token}`).expect(204);
      const res = await request(app).post('/api/tasks').set('Authorization', `Bearer ${token}`).expect(429);
      expect(errorCode(res)).toBe('rate_limited');
      // Without a token the per-rater bucket is not asked: the answer is 401.
      await request(app).post('/api/tasks').expect(401);
    });
  });
});

describe('unexpected errors', () => {
  it('are a plain 500 internal, without stack trace or SQL', async () => {
    const db = openDatabase(':memory:');
    const { app } = await makeSqliteApp({ db });
    db.close();
    const res = await request(app).get('/api/stats').expect(500);
    expect(res.body).toEqual({ error: { code: 'internal', message: 'internal server error' } });
  });
});

describe('the client', () => {
  it('without a build, serves a page saying the client is not built yet (and never for /api)', async () => {
    const { app } = await makeSqliteApp();
    for (const path of ['/', '/gallery/12']) {
      const res = await request(app).get(path).expect(200).expect('Content-Type', /html/);
      expect(res.text).toContain('not built yet');
      expect(res.headers['content-security-policy']).toBeDefined();
    }
    expect((await request(app).get('/api/unknown')).status).toBe(404);
  });

  it('serves the build with an SPA fallback', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'crowdanim-client-'));
    mkdirSync(join(dir, 'assets'));
    writeFileSync(join(dir, 'index.html'), '<!doctype html><title>studio</title><div id="root"></div>');
    writeFileSync(join(dir, 'assets', 'app-1234.js'), 'console.log(1)');
    const { app } = await makeSqliteApp({ clientDir: dir });
    const index = await request(app).get('/').expect(200).expect('Content-Type', /html/);
    expect(index.text).toContain('<title>studio</title>');
    expect(index.headers['cache-control']).toBe('no-cache');
    const deep = await request(app).get('/rate/5').expect(200);
    expect(deep.text).toContain('<title>studio</title>');
    const asset = await request(app).get('/assets/app-1234.js').expect(200).expect('Content-Type', /javascript/);
    expect(asset.headers['cache-control']).toContain('immutable');
    await request(app).get('/assets/missing-1.js').expect(404);
    expect((await request(app).post('/')).status).toBe(404);
  });

  it('compresses the build for clients that accept it, and not the API', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'crowdanim-client-'));
    mkdirSync(join(dir, 'assets'));
    writeFileSync(join(dir, 'index.html'), '<!doctype html><title>studio</title><div id="root"></div>');
    const script = `export const frames = [${Array.from({ length: 2000 }, (_, i) => i % 17).join(',')}];`;
    writeFileSync(join(dir, 'assets', 'big-1234.js'), script);
    const { app } = await makeSqliteApp({ clientDir: dir });
    const gzipped = await request(app).get('/assets/big-1234.js').set('Accept-Encoding', 'gzip').expect(200);
    expect(gzipped.headers['content-encoding']).toBe('gzip');
    expect(gzipped.text).toBe(script);
    const plain = await request(app).get('/assets/big-1234.js').set('Accept-Encoding', 'identity').expect(200);
    expect(plain.headers['content-encoding']).toBeUndefined();
    const solutions = await request(app).get('/api/solutions').set('Accept-Encoding', 'gzip').expect(200);
    expect(solutions.headers['content-encoding']).toBeUndefined();
  });
});
