import { Writable } from 'node:stream';
import { pino } from 'pino';
import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { makeSqliteApp } from '../test-support/harness.js';

describe('request logs', () => {
  it('write one JSON line per request with method, path, status and time, never the token', async () => {
    const lines: string[] = [];
    const sink = new Writable({
      write(chunk: Buffer, _encoding, done) {
        lines.push(...chunk.toString('utf8').trim().split('\n'));
        done();
      },
    });
    const { app } = await makeSqliteApp({ logger: pino({ level: 'info' }, sink) });
    const { token } = (await request(app).post('/api/raters').expect(201)).body as { token: string };
    await request(app).post('/api/tasks?x=secret').set('Authorization', `Bearer ${token}`).expect(204);
    await request(app).get('/api/nothing').expect(404);
    const entries = lines.map((l) => JSON.parse(l) as { level: number; req: { method: string; url: string; id: string }; res: { status: number }; responseTime: number });
    expect(entries.map((e) => [e.req.method, e.req.url, e.res.status])).toEqual([
      ['POST', '/api/raters', 201],
      ['POST', '/api/tasks', 204],
      ['GET', '/api/nothing', 404],
    ]);
    expect(entries[2]!.level).toBe(40);
    expect(typeof entries[0]!.responseTime).toBe('number');
    expect(entries[0]!.req.id).toMatch(/^[0-9a-f-]{36}$/);
    expect(lines.join('\n')).not.toContain(token);
    expect(lines.join('\n')).not.toContain('secret');
  });
});
