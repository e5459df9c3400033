import { act, fireEvent, render, screen, waitFor } from '@testing-library/react';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { voteQueue } from '../offline/votes';
import { fakeFetch, walkerClip, type FakeResponse } from '../../test/fixtures';
import { STACKED_QUERY } from './pair';
import { RatePage, UNDO_MS } from './RatePage';

interface Server {
  tasks: FakeResponse[];
  ratings: FakeResponse[];
  raters?: number;
  rejectToken?: string;
}

/** The contract's answers: raters, tasks (201 or 204), ratings (201, 409), clips (solution id + 10 frames each, so a test can tell them apart). */
function serve(server: Server) {
  let raters = 0;
  const fake = fakeFetch(({ method, path, headers }) => {
    if (method === 'POST' && path === '/api/raters') {
      raters++;
      return { status: 201, body: { raterId: `r${raters}`, token: `token-${raters}` } };
    }
    const auth = headers.Authorization;
    if (method === 'POST' && path.startsWith('/api/tasks')) {
      if (!auth?.startsWith('Bearer ') || auth === `Bearer ${server.rejectToken}`) return { status: 401, body: { error: { code: 'unauthorized', message: 'bad token' } } };
    }
    // The page shows pairs: its plain task request carries pairs=1 (a fetch ahead, ?ahead=1&pairs=1, finds no route here).
    if (method === 'POST' && path === '/api/tasks?pairs=1') return server.tasks.shift() ?? { status: 204 };
    if (method === 'POST' && /^\/api\/tasks\/\d+\/rating$/.test(path)) return server.ratings.shift();
    const clip = /^\/api\/solutions\/(\d+)\/clip$/.exec(path);
    if (method === 'GET' && clip) return { status: 200, bytes: walkerClip(Number(clip[1]) + 10, 30) };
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
const pairTask = (taskId: number, left: number, right: number): FakeResponse => ({
  status: 201,
  body: { taskId, kind: 'pair', left, right, expiresAt: new Date(Date.now() + 600_000).toISOString() },
});
const tally = (solutionId: number, wins: number, losses: number, ties: number) => ({ solutionId, wins, losses, ties });
const pairRated = (left: number, right: number): FakeResponse => ({ status: 201, body: { kind: 'pair', left: tally(left, 1, 0, 0), right: tally(right, 0, 1, 0) } });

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

/** The viewport as an upright phone (STACKED_QUERY matches) or a wide screen; other media queries (reduced motion) do not match. */
function viewport(stacked: boolean) {
  vi.spyOn(window, 'matchMedia').mockImplementation(
    (query: string) =>
      ({ matches: stacked && query === STACKED_QUERY, media: query, addEventListener: () => undefined, removeEventListener: () => undefined }) as unknown as MediaQueryList,
  );
}

const button = (name: string) => screen.getByRole('button', { name }) as HTMLButtonElement;
const ratingBodies = (requests: { path: string; body: unknown }[]) => requests.filter((r) => r.path.endsWith('/rating')).map((r) => [r.path, r.body]);
const press = (key: string) => act(() => void fireEvent.keyDown(window, { key }));

describe('RatePage with pair tasks', () => {
  it('shows a pair side by side on a wide screen, named and described per side, and answers by button and by key', async () => {
    viewport(false);
    const server = serve({ tasks: [pairTask(1, 7, 8), pairTask(2, 9, 11), pairTask(3, 12, 13)], ratings: [pairRated(7, 8), pairRated(9, 11), pairRated(12, 13)] });
    render(<RatePage />);
    await screen.findByRole('heading', { name: 'Which of these two looks more natural?' });
    await waitFor(() => expect(button('Left').disabled).toBe(false));
    const left = screen.getByRole('img', { name: 'Left animation' });
    const right = screen.getByRole('img', { name: 'Right animation' });
    expect(screen.queryByRole('img', { name: 'Animation to rate' })).toBeNull();
    // Each canvas is described by its own clip's summary (17 and 18 frames at 30 fps).
    expect(document.getElementById(left.getAttribute('aria-describedby')!)!.textContent).toMatch(/^In 0\.6 s it moves/);
    expect(document.getElementById(right.getAttribute('aria-describedby')!)!.textContent).toMatch(/^In 0\.6 s it moves/);
    expect(left.getAttribute('aria-describedby')).not.toBe(right.getAttribute('aria-describedby'));
    expect(['Left', "Can't tell", 'Right'].map((name) => button(name).getAttribute('aria-keyshortcuts'))).toEqual(['ArrowLeft L', 'C', 'ArrowRight R']);
    expect(screen.queryByRole('button', { name: 'Yes' })).toBeNull();
    const stage = left.closest('.rate-stage')!;
    expect([stage.getAttribute('data-left-solution-id'), stage.getAttribute('data-right-solution-id'), stage.getAttribute('data-solution-id')]).toEqual(['7', '8', null]);

    fireEvent.click(button('Left'));
    await screen.findByText('Your votes: 1');
    await waitFor(() => expect(button('Left').disabled).toBe(false));
    // The single task's keys mean nothing on a pair.
    press('y');
    press('g');
    press('c');
    await screen.findByText('Your votes: 2');
    await waitFor(() => expect(button('Right').disabled).toBe(false));
    press('ArrowRight');
    await screen.findByText('Nothing left to rate');
    expect(ratingBodies(server.requests)).toEqual([
      ['/api/tasks/1/rating', { choice: 'left' }],
      ['/api/tasks/2/rating', { choice: 'tie' }],
      ['/api/tasks/3/rating', { choice: 'right' }],
    ]);
    expect(localStorage.getItem('crowdanim.votes')).toBe('3');
  });

  it('stacks the pair on an upright phone: Top and Bottom, their keys, and a swipe up or down that can be undone', async () => {
    viewport(true);
    const server = serve({ tasks: [pairTask(1, 7, 8), pairTask(2, 9, 11)], ratings: [pairRated(7, 8), pairRated(9, 11)] });
    render(<RatePage />);
    await waitFor(() => expect(button('Top').disabled).toBe(false));
    expect(screen.getByRole('img', { name: 'Top animation' })).toBeTruthy();
    expect(screen.getByRole('img', { name: 'Bottom animation' })).toBeTruthy();
    expect(button('Bottom').getAttribute('aria-keyshortcuts')).toBe('ArrowDown B');
    expect(screen.getByText(/Swipe toward the more natural one \(up or down\)/)).toBeTruthy();
    const stage = screen.getByRole('img', { name: 'Top animation' }).closest('.rate-stage')!;
    const drag = (dx: number, dy: number) => {
      fireEvent.pointerDown(stage, { pointerId: 1, isPrimary: true, button: 0, clientX: 100, clientY: 300 });
      fireEvent.pointerMove(stage, { pointerId: 1, isPrimary: true, clientX: 100 + dx / 2, clientY: 300 + dy / 2 });
      fireEvent.pointerUp(stage, { pointerId: 1, isPrimary: true, clientX: 100 + dx, clientY: 300 + dy });
    };
    vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout'] });
    // Sideways is not this layout's swipe.
    act(() => drag(200, 4));
    expect(button('Top').disabled).toBe(false);
    act(() => drag(3, 200));
    expect(screen.getByRole('status').textContent).toBe('You answered Bottom. It is sent in a few seconds unless you undo it.');
    expect(button('Bottom').disabled).toBe(true);
    press('u');
    expect(screen.getByRole('status').textContent).toContain('Vote undone');
    act(() => void vi.advanceTimersByTime(UNDO_MS + 1000));
    expect(ratingBodies(server.requests)).toEqual([]);

    act(() => drag(-3, -200));
    expect(screen.getByRole('status').textContent).toContain('You answered Top.');
    act(() => void vi.advanceTimersByTime(UNDO_MS));
    vi.useRealTimers();
    await screen.findByText('Your votes: 1');
    await waitFor(() => expect(button('Top').disabled).toBe(false));
    // The keys follow the layout: B is the bottom clip, the API's right.
    press('b');
    await screen.findByText('Nothing left to rate');
    expect(ratingBodies(server.requests)).toEqual([
      ['/api/tasks/1/rating', { choice: 'left' }],
      ['/api/tasks/2/rating', { choice: 'right' }],
    ]);
  });

  it('queues a pair vote cast offline and sends it once when the network returns; a single task after a pair has Yes and No', async () => {
    viewport(false);
    let online = false;
    const server = serve({ tasks: [pairTask(1, 7, 8), task(2, 9)], ratings: [pairRated(7, 8)] });
    const fake = vi.mocked(fetch).getMockImplementation()!;
    vi.stubGlobal(
      'fetch',
      vi.fn((input: string, init?: RequestInit) => (!online && String(input).endsWith('/rating') ? Promise.reject(new TypeError('Failed to fetch')) : fake(input, init))),
    );
    render(<RatePage />);
    await waitFor(() => expect(button('Right').disabled).toBe(false));
    fireEvent.click(button('Right'));
    await screen.findByText(/your vote is saved on this device/);
    expect(screen.getByText('(1 waiting for the network)')).toBeTruthy();
    expect(JSON.parse(localStorage.getItem('crowdanim.voteQueue')!).votes).toEqual([{ taskId: 1, choice: 'right', castAt: expect.any(String) }]);

    online = true;
    act(() => void window.dispatchEvent(new Event('online')));
    await screen.findByText('Your votes: 1');
    await whenVotable();
    expect(screen.getByRole('heading', { name: 'Does this motion look natural and life-like?' })).toBeTruthy();
    expect(screen.getByRole('img', { name: 'Animation to rate' })).toBeTruthy();
    expect(screen.queryByRole('button', { name: 'Left' })).toBeNull();
    expect(localStorage.getItem('crowdanim.voteQueue')).toBeNull();
    expect(server.requests.filter((r) => r.path === '/api/tasks/1/rating').map((r) => r.body)).toEqual([{ choice: 'right' }]);
  });
});
