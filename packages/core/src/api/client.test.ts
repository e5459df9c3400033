import { describe, expect, it } from 'vitest';
import { checkResponse, findOperation } from './answers.js';
import { ApiError, createApiClient, type ApiClient, type FetchInit, type FetchLike, type FetchResponse } from './client.js';
import type { OperationId } from './routes.js';

interface Sent {
  url: string;
  init: FetchInit;
}

function answer(status: number, body?: unknown, headers: Record<string, string> = {}): FetchResponse {
  const text = body === undefined ? '' : JSON.stringify(body);
  return {
    ok: status >= 200 && status < 300,
    status,
    statusText: '',
    headers: { get: (name) => headers[name] ?? null },
    body: { cancel: () => Promise.resolve() },
    json: () => (text === '' ? Promise.reject(new Error('no body')) : Promise.resolve(JSON.parse(text) as unknown)),
    arrayBuffer: () => Promise.resolve(new Uint8Array([1, 2, 3]).buffer),
  };
}

function fakeServer(reply: (sent: Sent) => FetchResponse): { fetch: FetchLike; sent: Sent[] } {
  const sent: Sent[] = [];
  return {
    sent,
    fetch: (url, init) => {
      sent.push({ url, init });
      return Promise.resolve(reply({ url, init }));
    },
  };
}

const summary = { id: 1, skeleton: 'walker-v1', character: "The paper's walker", network: '21:4', fitness: 1, average: null, votes: 0, good: null, score: 0, weighted: null, glitchFlags: 0, flagged: false, comparison: null, createdAt: '2026-01-01T00:00:00.000Z' };

describe('createApiClient', () => {
  it('calls each operation at the method and path the route table gives it', async () => {
    const calls: [OperationId, (api: ApiClient) => Promise<unknown>][] = [
      ['getHealth', (api) => api.health()],
      ['getStats', (api) => api.stats()],
      ['createRater', (api) => api.createRater({ simulated: true })],
      ['getOwnProfile', (api) => api.ownProfile()],
      ['updateOwnProfile', (api) => api.setDisplayName('Ada')],
      ['getLeaderboards', (api) => api.leaderboards({ limit: 5 })],
      ['listSolutions', (api) => api.listSolutions({ sort: 'recent', limit: 3, flagged: true, skeleton: 'walker-v1', cursor: 'abc' })],
      ['getSolution', (api) => api.solution(4)],
      ['getClip', (api) => api.clip(4)],
      ['getGenome', (api) => api.genome(4)],
      ['uploadSolution', (api) => api.upload({ config: {}, genome: 'AAAA', fitness: 1 })],
      ['requestTask', (api) => api.requestTask()],
      ['requestTask', (api) => api.requestTask({ ahead: true })],
      ['requestTask', (api) => api.requestTask({ ahead: true, pairs: true })],
      ['rateTask', (api) => api.rate(9, { choice: 'tie' })],
      ['rateTask', (api) => api.rate(9, { value: 1 })],
      ['releaseTask', (api) => api.releaseTask(9)],
      ['getCritic', (api) => api.newestCritic()],
      ['getCriticById', (api) => api.critic(2)],
      ['getCriticStatus', (api) => api.criticStatus()],
      ['retrainCritic', (api) => api.admin.retrainCritic()],
      ['refitReliability', (api) => api.admin.refitReliability()],
      ['markGold', (api) => api.admin.setGold(3, 'good')],
      ['setHidden', (api) => api.admin.setHidden(3, true)],
      ['banRater', (api) => api.admin.setBanned('0b6f2a4e-5d8c-4c7e-9a1b-3f2e1d0c9b8a', true)],
      ['adminLog', (api) => api.admin.log({ limit: 7 })],
    ];
    for (const [operation, call] of calls) {
      const server = fakeServer(() => answer(200, {}));
      await call(createApiClient({ baseUrl: 'http://crowd.test/', token: 't', fetch: server.fetch }));
      const { url, init } = server.sent[0]!;
      const parsed = new URL(url);
      expect(parsed.origin).toBe('http://crowd.test');
      expect(findOperation(init.method, parsed.pathname), `${operation}: ${init.method} ${url}`).toBe(operation);
    }
  });

  it('sends the token, JSON bodies and query strings as the server reads them', async () => {
    const server = fakeServer(() => answer(200, { items: [], nextCursor: null }));
    const api = createApiClient({ baseUrl: '', token: () => 'secret', fetch: server.fetch });
    await api.listSolutions({ skeleton: 'my walker', limit: 5, flagged: true });
    await api.rate(3, { value: 0, glitch: true });
    expect(server.sent[0]!.url).toBe('/api/solutions?skeleton=my+walker&limit=5&flagged=include');
    expect(server.sent[1]!.init.headers.Authorization).toBe('Bearer secret');
    expect(server.sent[1]!.init.headers['Content-Type']).toBe('application/json');
    expect(JSON.parse(server.sent[1]!.init.body!)).toEqual({ value: 0, glitch: true });
    // Creating a rater never sends a token (it would be someone else's).
    await api.createRater();
    expect(server.sent[2]!.init.headers.Authorization).toBeUndefined();
    await api.requestTask({ ahead: true });
    await api.requestTask();
    expect(server.sent.slice(3).map((s) => s.url)).toEqual(['/api/tasks?ahead=1', '/api/tasks']);
  });

  it('turns error answers into ApiError with the status, code and message', async () => {
    const server = fakeServer(() => answer(409, { error: { code: 'task_used', message: 'task 3 has already been rated' } }));
    const error = await createApiClient({ baseUrl: '', fetch: server.fetch }).rate(3, { value: 1 }).catch((e: unknown) => e);
    expect(error).toBeInstanceOf(ApiError);
    expect(error).toMatchObject({ status: 409, code: 'task_used', message: 'task 3 has already been rated' });
    const bare = await createApiClient({ baseUrl: '', fetch: fakeServer(() => answer(502)).fetch }).stats().catch((e: unknown) => e);
    expect(bare).toMatchObject({ status: 502, code: 'http_502' });
  });

  it('says when the server cannot be reached', async () => {
    const refused: FetchLike = () => Promise.reject(Object.assign(new TypeError('fetch failed'), { cause: { code: 'ECONNREFUSED' } }));
    const error = await createApiClient({ baseUrl: 'http://127.0.0.1:9', fetch: refused }).health().catch((e: unknown) => e);
    expect(error).toMatchObject({ status: 0, code: 'network' });
    expect((error as Error).message).toMatch(/could not reach the server at http:\/\/127\.0\.0\.1:9 \(ECONNREFUSED\)/);
  });

  it('waits out Retry-After on 429 and 503 only when asked to', async () => {
    let calls = 0;
    const busy = () => fakeServer(() => (++calls === 1 ? answer(503, { error: { code: 'server_busy', message: 'busy' } }, { 'Retry-After': '0' }) : answer(200, { ok: true, version: '1' })));
    const once = await createApiClient({ baseUrl: '', fetch: busy().fetch }).health().catch((e: unknown) => e);
    expect(once).toMatchObject({ status: 503, code: 'server_busy', retryAfterS: 0 });
    calls = 0;
    const retried = createApiClient({ baseUrl: '', fetch: busy().fetch, retries: 2 });
    await expect(retried.health()).resolves.toEqual({ ok: true, version: '1' });
    expect(calls).toBe(2);
  });

  it('answers null for 204 (no task) and 404 (no critic yet)', async () => {
    expect(await createApiClient({ baseUrl: '', fetch: fakeServer(() => answer(204)).fetch }).requestTask()).toBeNull();
    expect(await createApiClient({ baseUrl: '', fetch: fakeServer(() => answer(404, { error: { code: 'not_found', message: 'none' } })).fetch }).newestCritic()).toBeNull();
  });

  it('pages through a listing by nextCursor', async () => {
    const pages: Record<string, { items: unknown[]; nextCursor: string | null }> = {
      '': { items: [summary, { ...summary, id: 2 }], nextCursor: 'p2' },
      p2: { items: [{ ...summary, id: 3 }], nextCursor: null },
    };
    const server = fakeServer(({ url }) => answer(200, pages[new URL(url, 'http://x').searchParams.get('cursor') ?? '']));
    const ids: number[] = [];
    for await (const item of createApiClient({ baseUrl: '', fetch: server.fetch }).eachSolution({ sort: 'rating' })) ids.push(item.id);
    expect(ids).toEqual([1, 2, 3]);
    expect(server.sent.map((s) => new URL(s.url, 'http://x').searchParams.get('limit'))).toEqual(['100', '100']);
  });

  it('checks answers with the contract when given checkResponse', async () => {
    const api = (body: unknown) => createApiClient({ baseUrl: '', fetch: fakeServer(() => answer(200, body)).fetch, check: checkResponse });
    await expect(api({ items: [summary], nextCursor: null }).listSolutions()).resolves.toMatchObject({ items: [{ id: 1 }] });
    const broken = await api({ items: [{ ...summary, votes: -1 }], nextCursor: null }).listSolutions().catch((e: unknown) => e);
    expect(broken).toMatchObject({ code: 'bad_response' });
    expect((broken as Error).message).toMatch(/items\[0\]\.votes/);
  });
});

describe('checkResponse', () => {
  it('refuses a status or an error code a route does not document', () => {
    expect(() => checkResponse('getHealth', 404, { error: { code: 'not_found', message: 'x' } })).toThrow(/not documented to answer 404/);
    expect(() => checkResponse('rateTask', 409, { error: { code: 'task_used', message: 'x' } })).not.toThrow();
    expect(() => checkResponse('rateTask', 409, { error: { code: 'not_found', message: 'x' } })).toThrow(/code not_found is not among/);
    // Every route may be rate limited or fail.
    expect(() => checkResponse('getStats', 429, { error: { code: 'rate_limited', message: 'x' } })).not.toThrow();
  });

  it('finds the literal route before a parameter one', () => {
    expect(findOperation('GET', '/api/critic/status')).toBe('getCriticStatus');
    expect(findOperation('GET', '/api/critic/12')).toBe('getCriticById');
    expect(findOperation('GET', '/api/solutions/3/animation.gltf')).toBe('getAnimation');
    expect(findOperation('DELETE', '/api/solutions/3')).toBeUndefined();
  });
});
