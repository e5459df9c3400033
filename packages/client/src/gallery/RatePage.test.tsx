import { act, fireEvent, render, screen, waitFor } from '@testing-library/react';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { voteQueue } from '../offline/votes';
import { fakeFetch, walkerClip, type FakeResponse } from '../../test/fixtures';
import { RatePage, UNDO_MS } from './RatePage';

interface Server {
  tasks: FakeResponse[];
  ratings: FakeResponse[];
  raters?: number;
  rejectToken?: string;
}

/** The contract's answers: raters, tasks (201 or 204), ratings (201, 409), clips. */
function serve(server: Server) {
  let raters = 0;
  const clip = walkerClip(12, 30);
  const fake = fakeFetch(({ method, path, headers }) => {
    if (method === 'POST' && path === '/api/raters') {
      raters++;
      return { status: 201, body: { raterId: `r${raters}`, token: `token-${raters}` } };
    }
    const auth = headers.Authorization;
    if (method === 'POST' && path.startsWith('/api/tasks')) {
      if (!auth?.startsWith('Bearer ') || auth === `Bearer ${server.rejectToken}`) return { status: 401, body: { error: { code: 'unauthorized', message: 'bad token' } } };
    }
    if (method === 'POST' && path === '/api/tasks') return server.tasks.shift() ?? { status: 204 };
    if (method === 'POST' && /^\/api\/tasks\/\d+\/rating$/.test(path)) return server.ratings.shift();
    if (method === 'GET' && /^\/api\/solutions\/\d+\/clip$/.test(path)) return { status: 200, bytes: clip };
    return undefined;
  });
  vi.stubGlobal('fetch', vi.fn(fake.fetch));
  return { ...fake, raterCount: () => raters };
}

const task = (taskId: number, solutionId: number): FakeResponse => ({
  status: 201,
  body: { taskId, solutionId, expiresAt: new Date(Date.now() + 600_000).toISOString() },
});
const rated = (solutionId: number, votes: number): FakeResponse => ({ status: 201, body: { solutionId, average: 1, votes, good: true } });

const yes = () => screen.getByRole('button', { name: 'Yes' }) as HTMLButtonElement;
const whenVotable = () => waitFor(() => expect(yes().disabled).toBe(false));

// The page's queue is a module of its own: what it knows of storage must not outlive a test's localStorage.
afterEach(() => voteQueue.forget());

describe('RatePage', () => {
  it('creates a rater, shows the task, counts a Yes vote, and ends with nothing left', async () => {
    const server = serve({ tasks: [task(1, 7), task(2, 8)], ratings: [rated(7, 1), rated(8, 1)] });
    render(<RatePage />);
    expect(screen.getByRole('heading', { name: 'Does this motion look natural and life-like?' })).toBeTruthy();
    expect(screen.getByRole('img', { name: 'Animation to rate' })).toBeTruthy();
    expect(screen.getByText('Your votes: 0')).toBeTruthy();
    await whenVotable();
    expect(JSON.parse(localStorage.getItem('crowdanim.rater')!)).toEqual({ raterId: 'r1', token: 'token-1' });

    fireEvent.click(yes());
    await screen.findByText('Your votes: 1');
    const vote = server.requests.find((r) => r.path === '/api/tasks/1/rating')!;
    expect(vote.body).toEqual({ value: 1 });
    expect(vote.headers.Authorization).toBe('Bearer token-1');
    expect(localStorage.getItem('crowdanim.votes')).toBe('1');

    await whenVotable();
    fireEvent.click(screen.getByRole('button', { name: 'No' }));
    await screen.findByText('Nothing left to rate');
    expect(screen.getByText('Your votes: 2')).toBeTruthy();
    expect(server.requests.find((r) => r.path === '/api/tasks/2/rating')!.body).toEqual({ value: 0 });
    expect(screen.queryByRole('button', { name: 'Yes' })).toBeNull();
    expect(server.raterCount()).toBe(1);
  });

  it('shows "Nothing left to rate" when the first task request answers 204', async () => {
    serve({ tasks: [{ status: 204 }], ratings: [] });
    render(<RatePage />);
    await screen.findByText('Nothing left to rate');
    expect(screen.getByText('Your votes: 0')).toBeTruthy();
  });

  it('takes votes from the keyboard: Y, N and the arrow keys', async () => {
    const server = serve({ tasks: [task(1, 7), task(2, 8), task(3, 9)], ratings: [rated(7, 1), rated(8, 1), rated(9, 1)] });
    localStorage.setItem('crowdanim.votes', '5');
    render(<RatePage />);
    expect(screen.getByText('Your votes: 5')).toBeTruthy();
    await whenVotable();
    act(() => void fireEvent.keyDown(window, { key: 'n' }));
    await screen.findByText('Your votes: 6');
    await whenVotable();
    act(() => void fireEvent.keyDown(window, { key: 'ArrowRight' }));
    await screen.findByText('Your votes: 7');
    await whenVotable();
    act(() => void fireEvent.keyDown(window, { key: 'ArrowLeft' }));
    await screen.findByText('Nothing left to rate');
    const values = server.requests.filter((r) => r.path.endsWith('/rating')).map((r) => r.body);
    expect(values).toEqual([{ value: 0 }, { value: 1 }, { value: 0 }]);
    expect(localStorage.getItem('crowdanim.votes')).toBe('8');
  });

  it('shows a used task (409 task_used) as an error and does not count it', async () => {
    serve({
      tasks: [task(1, 7), task(2, 8)],
      ratings: [{ status: 409, body: { error: { code: 'task_used', message: 'this task already has a vote' } } }],
    });
    render(<RatePage />);
    await whenVotable();
    fireEvent.click(yes());
    const alert = await screen.findByRole('alert');
    expect(alert.textContent).toContain('task_used: this task already has a vote');
    expect(screen.getByText('Your votes: 0')).toBeTruthy();
    // A fresh task follows.
    await whenVotable();
  });

  it('keeps an existing rater, and replaces one the server no longer knows', async () => {
    localStorage.setItem('crowdanim.rater', JSON.stringify({ raterId: 'old', token: 'stale' }));
    const server = serve({ tasks: [task(1, 7)], ratings: [], rejectToken: 'stale' });
    render(<RatePage />);
    await whenVotable();
    expect(server.raterCount()).toBe(1);
    expect(JSON.parse(localStorage.getItem('crowdanim.rater')!).token).toBe('token-1');
  });

  it('flags a physics glitch with the Glitch button or G: a No vote with glitch true', async () => {
    const server = serve({ tasks: [task(1, 7), task(2, 8)], ratings: [rated(7, 1), rated(8, 1)] });
    render(<RatePage />);
    await whenVotable();
    fireEvent.click(screen.getByRole('button', { name: 'Glitch: No, and flag a physics exploit' }));
    await screen.findByText('Your votes: 1');
    expect(server.requests.find((r) => r.path === '/api/tasks/1/rating')!.body).toEqual({ value: 0, glitch: true });
    await whenVotable();
    act(() => {
      fireEvent.keyDown(window, { key: 'g' });
    });
    await screen.findByText('Nothing left to rate');
    expect(server.requests.find((r) => r.path === '/api/tasks/2/rating')!.body).toEqual({ value: 0, glitch: true });
  });

  it('a swipe right is a Yes sent after the undo time; Undo within it sends nothing', async () => {
    const server = serve({ tasks: [task(1, 7), task(2, 8)], ratings: [rated(8, 1)] });
    render(<RatePage />);
    await whenVotable();
    const stage = screen.getByRole('img', { name: 'Animation to rate' });
    const drag = (dx: number) => {
      fireEvent.pointerDown(stage, { pointerId: 1, isPrimary: true, button: 0, clientX: 100, clientY: 100 });
      fireEvent.pointerMove(stage, { pointerId: 1, isPrimary: true, clientX: 100 + dx / 2, clientY: 102 });
      fireEvent.pointerUp(stage, { pointerId: 1, isPrimary: true, clientX: 100 + dx, clientY: 104 });
    };
    vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout'] });
    act(() => drag(200));
    expect(screen.getByRole('status').textContent).toContain('You answered Yes');
    expect(yes().disabled).toBe(true);
    fireEvent.click(screen.getByRole('button', { name: 'Undo' }));
    act(() => void vi.advanceTimersByTime(UNDO_MS + 1000));
    vi.useRealTimers();
    expect(server.requests.filter((r) => r.path.endsWith('/rating'))).toEqual([]);
    expect(yes().disabled).toBe(false);
    expect(screen.getByText('Your votes: 0')).toBeTruthy();

    // A swipe left, left alone: a No, sent when the undo time is over.
    vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout'] });
    act(() => drag(-200));
    expect(screen.getByRole('status').textContent).toContain('You answered No');
    act(() => void vi.advanceTimersByTime(UNDO_MS));
    vi.useRealTimers();
    await screen.findByText('Your votes: 1');
    expect(server.requests.filter((r) => r.path.endsWith('/rating')).map((r) => [r.path, r.body])).toEqual([['/api/tasks/1/rating', { value: 0 }]]);
  });

  it('a vote the network cannot send waits in the queue and is sent when the browser is online again', async () => {
    let online = false;
    const server = serve({ tasks: [task(1, 7), task(2, 8)], ratings: [rated(7, 1)] });
    const fake = vi.mocked(fetch).getMockImplementation()!;
    vi.stubGlobal(
      'fetch',
      vi.fn((input: string, init?: RequestInit) => (!online && String(input).endsWith('/rating') ? Promise.reject(new TypeError('Failed to fetch')) : fake(input, init))),
    );
    render(<RatePage />);
    await whenVotable();
    fireEvent.click(yes());
    await screen.findByText(/your vote is saved on this device/);
    expect(screen.getByText('(1 waiting for the network)')).toBeTruthy();
    expect(screen.getByText(/Your votes: 0/)).toBeTruthy();
    expect(JSON.parse(localStorage.getItem('crowdanim.voteQueue')!).votes).toEqual([expect.objectContaining({ taskId: 1, value: 1, glitch: false })]);

    online = true;
    act(() => void window.dispatchEvent(new Event('online')));
    await screen.findByText('Your votes: 1');
    await whenVotable();
    expect(localStorage.getItem('crowdanim.voteQueue')).toBeNull();
    // The offline attempts never reached the server; the one that did is the only vote.
    expect(server.requests.filter((r) => r.path === '/api/tasks/1/rating' && r.method === 'POST').length).toBe(1);
  });
});
