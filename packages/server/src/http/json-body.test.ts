import express from 'express';
import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { errorHandler } from './errors.js';
import { jsonBody } from './json-body.js';
import { pino } from 'pino';

/** An app that echoes what its body parser made of the request (or the error it answered). */
function echo(parser: express.RequestHandler) {
  const app = express();
  app.post('/', parser, (req, res) => {
    res.json({ body: req.body as unknown, has: Object.hasOwn(req, 'body') });
  });
  app.use(errorHandler(pino({ level: 'silent' })));
  return app;
}

const CASES: { type?: string; body: string }[] = [
  { type: 'application/json', body: '{"value":1}' },
  { type: 'application/json; charset=utf-8', body: '  {"value": 0}\n' },
  { type: 'Application/JSON; charset=UTF-8', body: '[1, 2]' },
  { type: 'application/json', body: '\uFEFF{"value":1}' },
  { type: 'application/json', body: '{"value": 1' },
  { type: 'application/json', body: '1' },
  { type: 'application/json', body: '"x"' },
  { type: 'application/json', body: '   ' },
  { type: 'application/json', body: '' },
  { type: 'application/json', body: '{"value":"\u00e9"}' },
  { type: 'application/json; charset=latin1', body: '{"value":1}' },
  { type: 'text/plain', body: '{"value":1}' },
  { type: 'application/vnd.api+json', body: '{"value":1}' },
  { body: '{"value":1}' },
  { type: 'application/json', body: `{"value":"${'x'.repeat(5000)}"}` },
];

describe('jsonBody', () => {
  it('parses (or rejects) every body as express.json does', async () => {
    const fast = echo(jsonBody(3072 * 1024));
    const reference = echo(express.json({ limit: 3072 * 1024, strict: true }));
    for (const { type, body } of CASES) {
      const send = (app: express.Express) => {
        const req = request(app).post('/');
        return (type === undefined ? req.unset('Content-Type') : req.set('Content-Type', type)).send(body);
      };
      const [a, b] = [await send(fast), await send(reference)];
      expect({ type, body, status: a.status, answer: a.body as unknown }).toEqual({ type, body, status: b.status, answer: b.body as unknown });
    }
  });

  it('keeps the body limit of the slow path', async () => {
    const app = echo(jsonBody(64));
    const res = await request(app).post('/').set('Content-Type', 'application/json').send(`{"v":"${'x'.repeat(100)}"}`);
    expect(res.status).toBe(413);
  });
});
