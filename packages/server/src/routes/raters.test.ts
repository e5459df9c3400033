import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { hashToken } from '../services/tokens.js';
import { errorCode, makeApp, snapshot, forEachEngine } from '../test-support/harness.js';

forEachEngine(() => {
  describe('POST /api/raters', () => {
    it('creates an anonymous rater whose token is stored only as a hash', async () => {
      const h = await makeApp();
      const { app } = h;
      const res = await request(app).post('/api/raters').expect(201).expect('Content-Type', /json/);
      const { raterId, token } = res.body as { raterId: string; token: string };
      expect(raterId).toMatch(/^[0-9a-f-]{36}$/);
      // 32 random bytes, base64url: 256 bits.
      expect(Buffer.from(token, 'base64url')).toHaveLength(32);
      const row = (await h.one<{ token_hash: Buffer }>('SELECT * FROM raters WHERE id = ?', raterId))!;
      expect(row.token_hash.equals(hashToken(token))).toBe(true);
      expect(JSON.stringify(await h.all('SELECT * FROM raters'))).not.toContain(token);
    });

    it('gives every rater a different token', async () => {
      const { app } = await makeApp();
      const tokens = new Set<string>();
      for (let i = 0; i < 20; i++) tokens.add(((await request(app).post('/api/raters').expect(201)).body as { token: string }).token);
      expect(tokens.size).toBe(20);
    });

    it('limits rater creation per IP address (429 rate_limited with Retry-After) and creates nothing more', async () => {
      const h = await makeApp({ rateLimits: { raterCreation: 3, windowMs: 60_000 } });
      const { app, clock } = h;
      for (let i = 0; i < 3; i++) await request(app).post('/api/raters').expect(201);
      const before = await snapshot(h);
      const res = await request(app).post('/api/raters').expect(429);
      expect(errorCode(res)).toBe('rate_limited');
      expect(Number(res.headers['retry-after'])).toBeGreaterThan(0);
      expect(await snapshot(h)).toEqual(before);
      clock.advance(20_001);
      await request(app).post('/api/raters').expect(201);
    });
  });
});
