import { afterEach, describe, expect, it, vi } from 'vitest';
import { fakeFetch, walkerClip, type FakeResponse } from '../../test/fixtures';
import { fetchTaskAhead, releasePrefetch, stillAnswerable, MIN_LEASE_LEFT_MS } from './task-ahead';

const expiresIn = (ms: number) => new Date(Date.now() + ms).toISOString();

/** A server whose ahead answer is `ahead` and whose clips answer `clip` (per solution id); it records every request. */
function serve(ahead: FakeResponse, clip: FakeResponse | ((solutionId: number) => FakeResponse) = { status: 200, bytes: walkerClip(12, 30) }) {
  localStorage.setItem('crowdanim.rater', JSON.stringify({ raterId: 'r1', token: 'token-1' }));
  const fake = fakeFetch(({ method, path }) => {
    // This client shows pairs: every task request says so.
    if (method === 'POST' && path === '/api/tasks?ahead=1&pairs=1') return ahead;
    if (method === 'POST' && /^\/api\/tasks\/\d+\/release$/.test(path)) return { status: 204 };
    const clipOf = /^\/api\/solutions\/(\d+)\/clip$/.exec(path);
    if (method === 'GET' && clipOf) return typeof clip === 'function' ? clip(Number(clipOf[1])) : clip;
    return undefined;
  });
  vi.stubGlobal('fetch', vi.fn(fake.fetch));
  return fake;
}

const releases = (requests: { method: string; path: string }[]) => requests.filter((r) => r.path.endsWith('/release')).map((r) => r.path);

afterEach(() => {
  vi.unstubAllGlobals();
  localStorage.clear();
});

describe('fetchTaskAhead', () => {
  it('brings the next task with its clip, and knows the task before the clip has arrived', async () => {
    const server = serve({ status: 201, body: { taskId: 8, solutionId: 3, expiresAt: expiresIn(600_000) } });
    const prefetch = fetchTaskAhead(7);
    expect((await prefetch.task)?.taskId).toBe(8);
    expect(prefetch.known?.taskId).toBe(8);
    const ready = await prefetch.ready;
    expect(ready?.task).toMatchObject({ solutionId: 3 });
    expect(ready?.scenes.map((s) => s.clip.frames.length)).toEqual([12]);
    expect(server.requests.map((r) => `${r.method} ${r.path}`)).toEqual(['POST /api/tasks?ahead=1&pairs=1', 'GET /api/solutions/3/clip']);
  });

  it('brings a pair task with both clips, left first', async () => {
    const server = serve({ status: 201, body: { taskId: 8, kind: 'pair', left: 4, right: 6, expiresAt: expiresIn(600_000) } }, (id) => ({
      status: 200,
      bytes: walkerClip(id * 2, 30),
    }));
    const ready = await fetchTaskAhead(7).ready;
    expect(ready?.task).toMatchObject({ kind: 'pair', left: 4, right: 6 });
    // Frame counts tell the clips apart: the left one (solution 4) first.
    expect(ready?.scenes.map((s) => s.clip.frames.length)).toEqual([8, 12]);
    expect(server.requests.filter((r) => r.method === 'GET').map((r) => r.path).sort()).toEqual(['/api/solutions/4/clip', '/api/solutions/6/clip']);
  });

  it('hands back a pair task when either clip could not be loaded', async () => {
    const server = serve({ status: 201, body: { taskId: 9, kind: 'pair', left: 4, right: 6, expiresAt: expiresIn(600_000) } }, (id) =>
      id === 6 ? { status: 404, body: { error: { code: 'not_found', message: 'gone' } } } : { status: 200, bytes: walkerClip(12, 30) },
    );
    expect(await fetchTaskAhead(7).ready).toBeNull();
    expect(releases(server.requests)).toEqual(['/api/tasks/9/release']);
  });

  it('is empty when nothing else is left (204) or the server answers with the current task', async () => {
    serve({ status: 204 });
    expect(await fetchTaskAhead(7).ready).toBeNull();
    serve({ status: 201, body: { taskId: 7, solutionId: 3, expiresAt: expiresIn(600_000) } });
    expect(await fetchTaskAhead(7).ready).toBeNull();
  });

  it('hands back a task whose clip could not be loaded', async () => {
    const server = serve({ status: 201, body: { taskId: 8, solutionId: 3, expiresAt: expiresIn(600_000) } }, { status: 500, body: { error: { code: 'internal', message: 'boom' } } });
    expect(await fetchTaskAhead(7).ready).toBeNull();
    expect(releases(server.requests)).toEqual(['/api/tasks/8/release']);
  });

  it('releasePrefetch hands the task back at once once its id is known, and after the answer otherwise', async () => {
    const server = serve({ status: 201, body: { taskId: 8, solutionId: 3, expiresAt: expiresIn(600_000) } });
    const known = fetchTaskAhead(7);
    await known.task;
    const before = server.requests.length;
    releasePrefetch(known);
    // Within the microtasks that follow (the token is read asynchronously): the keepalive request leaves while the page is being left.
    for (let i = 0; i < 10; i++) await Promise.resolve();
    expect(releases(server.requests.slice(before))).toEqual(['/api/tasks/8/release']);

    const pending = fetchTaskAhead(7);
    releasePrefetch(pending);
    await pending.ready;
    await vi.waitFor(() => expect(releases(server.requests)).toEqual(['/api/tasks/8/release', '/api/tasks/8/release']));
  });
});

describe('stillAnswerable', () => {
  it('needs MIN_LEASE_LEFT_MS of the lease left', () => {
    const now = Date.UTC(2026, 0, 1);
    const task = (left: number) => ({ taskId: 1, solutionId: 1, expiresAt: new Date(now + left).toISOString() });
    expect(stillAnswerable(task(MIN_LEASE_LEFT_MS), now)).toBe(true);
    expect(stillAnswerable(task(MIN_LEASE_LEFT_MS - 1), now)).toBe(false);
  });
});
