import { parseExperimentConfig } from '@crowdanim/core/schema';
import { fireEvent, render, screen, waitFor, within } from '@testing-library/react';
import { describe, expect, it, vi } from 'vitest';
import { criticModel, fakeFetch, walkerClip, walkingClip } from '../../test/fixtures';
import { BrowsePage } from './BrowsePage';
import { LeaderboardsPage } from './LeaderboardsPage';
import { RaterPage } from './RaterPage';
import { SolutionPage } from './SolutionPage';

const config = parseExperimentConfig({ population: 8, generations: 3 });
// Evolved with the crowd's critic-3 at the naturalness weight the studio offers.
const criticConfig = parseExperimentConfig({ population: 8, generations: 3, fitness: { critic: criticModel('critic-3'), weights: { naturalness: 0.5 } } });
const terms = { distance: 1.5, uprightness: 0.9, footHeight: 0.1, energy: 2, jumpHeight: 0, timeStanding: 3, naturalness: 0 };
const summary = (id: number, average: number | null, votes: number) => ({
  id,
  skeleton: 'walker-v1',
  character: id === 1 ? 'A lizard drawn in the editor' : "The paper's walker",
  fitness: id / 10,
  average,
  votes,
  good: average === null ? null : average >= 0.5,
  score: 0,
  weighted: average,
  glitchFlags: id === 2 ? 3 : 0,
  flagged: id === 2,
  // Solution 1 has been compared in pairs; the others not yet.
  comparison: id === 1 ? { score: 0.4213, sd: 0.3071, wins: 3, losses: 1, ties: 2 } : null,
  createdAt: new Date(0).toISOString(),
});

function serve() {
  const fake = fakeFetch(({ method, path }) => {
    if (method !== 'GET') return undefined;
    const url = new URL(path, 'http://x');
    if (url.pathname === '/api/solutions') {
      if (url.searchParams.get('cursor') === 'page2') return { status: 200, body: { items: [summary(3, null, 0)], nextCursor: null } };
      return { status: 200, body: { items: [summary(1, 0.75, 4), summary(2, 0.2, 5)], nextCursor: 'page2' } };
    }
    if (url.pathname === '/api/solutions/8/clip') return { status: 200, bytes: walkingClip() };
    if (/^\/api\/solutions\/\d+\/clip$/.test(url.pathname)) return { status: 200, bytes: walkerClip(10) };
    if (url.pathname === '/api/solutions/2') {
      return {
        status: 200,
        body: { ...summary(2, 0.2, 5), config, terms, source: 'browser', generation: 2, parentId: 1, children: [5, 6], hidden: false, critic: null },
      };
    }
    if (url.pathname === '/api/solutions/8') {
      return { status: 200, body: { ...summary(8, null, 0), config, terms: { ...terms, fell: 0 }, source: 'browser', generation: 1, parentId: null, children: [], hidden: false, critic: null } };
    }
    if (url.pathname === '/api/solutions/7') {
      return {
        status: 200,
        body: { ...summary(7, 0.75, 4), comparison: { score: -0.004, sd: 1.2, wins: 1, losses: 1, ties: 0 }, config: criticConfig, terms: { ...terms, naturalness: 0.64 }, source: 'browser', generation: 3, parentId: null, children: [], hidden: false, critic: { criticId: 4, score: 0.714 } },
      };
    }
    return undefined;
  });
  vi.stubGlobal('fetch', vi.fn(fake.fetch));
  return fake;
}

describe('BrowsePage', () => {
  it('lists solutions as links with a preview, their rating and badge, and loads more', async () => {
    const server = serve();
    window.history.replaceState(null, '', '/');
    render(<BrowsePage />);
    const first = await screen.findByRole('link', { name: /Solution 1\b/ });
    expect(first.getAttribute('href')).toBe('/solutions/1');
    expect(first.querySelector('canvas')).not.toBeNull();
    expect(within(first).getByText('Average 0.75')).toBeTruthy();
    // Named by its character, with its number and skeleton beside.
    expect(within(first).getByText('A lizard drawn in the editor')).toBeTruthy();
    expect(within(first).getByText('Solution 1 · walker-v1')).toBeTruthy();
    expect(within(first).getByText('4 votes')).toBeTruthy();
    expect(within(first).getByText('good')).toBeTruthy();
    expect(within(screen.getByRole('link', { name: /Solution 2\b/ })).getByText('poor')).toBeTruthy();

    fireEvent.click(screen.getByRole('button', { name: 'Load more' }));
    const third = await screen.findByRole('link', { name: /Solution 3\b/ });
    expect(within(third).getByText('no votes')).toBeTruthy();
    expect(within(third).getByText('unrated')).toBeTruthy();
    await waitFor(() => expect(screen.queryByRole('button', { name: 'Load more' })).toBeNull());

    fireEvent.change(screen.getByRole('combobox', { name: 'Sort by' }), { target: { value: 'fitness' } });
    await waitFor(() => expect(server.requests.some((r) => r.path.includes('sort=fitness'))).toBe(true));
    fireEvent.change(screen.getByRole('combobox', { name: 'Skeleton' }), { target: { value: 'hopper-v1' } });
    await waitFor(() => expect(server.requests.some((r) => r.path.includes('skeleton=hopper-v1'))).toBe(true));
    expect(window.location.search).toBe('?sort=fitness&skeleton=hopper-v1');
    // Glitch-flagged solutions are marked, and the checkbox asks for them.
    expect(within(screen.getByRole('link', { name: /Solution 2\b/ })).getByText('flagged as glitch')).toBeTruthy();
    fireEvent.click(screen.getByRole('checkbox', { name: 'Show glitches' }));
    await waitFor(() => expect(server.requests.some((r) => r.path.includes('flagged=include'))).toBe(true));
  });

  it('sorts by the pair comparisons\' score and shows it on the solutions that have one', async () => {
    const server = serve();
    window.history.replaceState(null, '', '/');
    render(<BrowsePage />);
    const sort = screen.getByRole('combobox', { name: 'Sort by' });
    expect(within(sort).getAllByRole('option').map((o) => o.textContent)).toEqual(['rating', 'fitness', 'recent', 'compared']);
    const first = await screen.findByRole('link', { name: /Solution 1\b/ });
    expect(within(first).getByText(/compared \+0\.42 ± 0\.31/)).toBeTruthy();
    expect(within(screen.getByRole('link', { name: /Solution 2\b/ })).queryByText(/compared/)).toBeNull();
    fireEvent.change(sort, { target: { value: 'comparison' } });
    await waitFor(() => expect(server.requests.some((r) => r.path.includes('sort=comparison'))).toBe(true));
    expect(window.location.search).toBe('?sort=comparison');
  });
});

describe('SolutionPage', () => {
  it('shows the player, the aggregate, the terms, the lineage and the actions', async () => {
    serve();
    window.history.replaceState(null, '', '/solutions/2');
    render(<SolutionPage id="2" />);
    expect(screen.getByRole('heading', { name: 'Solution 2' })).toBeTruthy();
    await screen.findByText('Average 0.20');
    expect(screen.getByText("The paper's walker")).toBeTruthy();
    expect(screen.getByText('5 votes')).toBeTruthy();
    expect(screen.getByText('poor')).toBeTruthy();
    expect(screen.getByText('20% good')).toBeTruthy();
    expect(screen.getByRole('note').textContent).toContain('Flagged as a physics glitch by 3 raters');
    const table = screen.getByRole('table', { name: 'Fitness terms' });
    expect(within(table).getByRole('rowheader', { name: 'distance' })).toBeTruthy();
    expect(screen.getByRole('link', { name: 'Parent' }).getAttribute('href')).toBe('/solutions/1');
    expect(screen.getByRole('link', { name: 'Solution 5' }).getAttribute('href')).toBe('/solutions/5');
    expect(screen.getByRole('link', { name: 'Download genome' }).getAttribute('href')).toBe('/api/solutions/2/genome');
    expect(screen.getByRole('link', { name: 'Download config' }).getAttribute('download')).toBe('solution-2-config.json');
    expect(screen.getByRole('button', { name: 'Download controller (tfjs model)' })).toBeTruthy();
    // The configuration's facts include how the network drives the joints and, for the gait observation, its clock.
    const fact = (name: string) => screen.getByText(name, { selector: 'dt' }).nextElementSibling?.textContent;
    expect(fact('Actuation')).toBe(`servo (gain ${config.control.servoGain} /s)`);
    expect(fact('Clock')).toBe(`${config.control.clockHz} Hz`);
    expect(fact('Config version')).toBe(String(config.version));
    await waitFor(() => expect((screen.getByRole('button', { name: 'Pause' }) as HTMLButtonElement).disabled).toBe(false));
    expect(screen.getByRole('slider', { name: 'Position' })).toBeTruthy();
    expect(screen.getByRole('combobox', { name: 'Speed' })).toBeTruthy();

    // Never compared in a pair: no comparison fact.
    expect(screen.queryByText('Pair comparisons', { selector: 'dt' })).toBeNull();
    // No critic yet, and none in its config: nothing said about critics.
    expect(screen.queryByText(/predicts/)).toBeNull();
    expect(screen.queryByText(/Evolved with/)).toBeNull();

    fireEvent.click(screen.getByRole('button', { name: 'Continue evolving from this' }));
    expect(window.location.pathname + window.location.search).toBe('/studio?from=2');
  });

  it('shows the gait cycle (period, stride, seam) and plays it in a loop, or says why there is none', async () => {
    serve();
    window.history.replaceState(null, '', '/solutions/8');
    const { unmount } = render(<SolutionPage id="8" />);
    const fact = await screen.findByText('Loop', { selector: 'dt' });
    expect(fact.nextElementSibling?.textContent).toMatch(/^Period 0\.80 s, stride 0\.96 m, seam 0\.000 rad \(\d periods?, frames \d+–\d+\)$/);
    const whole = screen.getByRole('button', { name: 'Whole clip' });
    const loop = screen.getByRole('button', { name: 'Gait cycle (loop)' });
    expect(whole.getAttribute('aria-pressed')).toBe('true');
    const slider = screen.getByRole('slider', { name: 'Position' }) as HTMLInputElement;
    await waitFor(() => expect(Number(slider.max)).toBeGreaterThan(150));
    fireEvent.click(loop);
    expect(loop.getAttribute('aria-pressed')).toBe('true');
    // The loop plays the cycle's frames, its last (the first pose again) left out.
    const [, from, to] = /frames (\d+)–(\d+)/.exec(fact.nextElementSibling!.textContent!)!;
    await waitFor(() => expect(Number(slider.max)).toBe(Number(to) - Number(from) - 1));
    fireEvent.click(whole);
    await waitFor(() => expect(Number(slider.max)).toBeGreaterThan(150));
    unmount();

    // Ten frames are too short for a cycle: the reason, and the loop cannot be chosen.
    window.history.replaceState(null, '', '/solutions/2');
    render(<SolutionPage id="2" />);
    const none = await screen.findByText('Loop', { selector: 'dt' });
    expect(none.nextElementSibling?.textContent).toMatch(/^No gait cycle: /);
    expect((screen.getByRole('button', { name: 'Gait cycle (loop)' }) as HTMLButtonElement).disabled).toBe(true);
  });

  it("says what the newest critic predicts beside the crowd's average, and which critic the config was evolved with", async () => {
    serve();
    window.history.replaceState(null, '', '/solutions/7');
    render(<SolutionPage id="7" />);
    await screen.findByText('Average 0.75');
    const line = screen.getByText('Average 0.75').parentElement!;
    expect(within(line).getByText('Critic #4 predicts 71% natural')).toBeTruthy();
    expect(screen.getByText('Evolved with critic-3 (naturalness weight 0.5)')).toBeTruthy();
    expect(screen.getByText('Naturalness critic', { selector: 'dt' }).nextElementSibling?.textContent).toBe('critic-3');
    // Its pair comparisons: a score that rounds to zero has no sign.
    expect(screen.getByText('Pair comparisons', { selector: 'dt' }).nextElementSibling?.textContent).toMatch(/^Score 0\.00 ± 1\.20 \(1 win, 1 loss, 0 ties\)/);
    const table = screen.getByRole('table', { name: 'Fitness terms' });
    const row = within(table).getByRole('rowheader', { name: 'naturalness' }).parentElement!;
    expect([...row.querySelectorAll('td')].map((td) => td.textContent)).toEqual(['0.640', '0.5', '0.320']);
  });
});

const profile = (displayName: string | null) => ({
  raterId: 'r1',
  displayName,
  createdAt: new Date(0).toISOString(),
  simulated: false,
  banned: false,
  votes: 12,
  goldVotes: 4,
  goldAccuracy: 0.75,
  reliability: 0.9,
  downWeighted: false,
  glitchFlags: 1,
  streak: { current: 2, best: 5 },
  agreement: { compared: 10, agreed: 8, rate: 0.8 },
  published: 3,
});

describe('RaterPage', () => {
  it("shows the rater's figures and saves a display name, showing the server's refusal at the field", async () => {
    localStorage.setItem('crowdanim.rater', JSON.stringify({ raterId: 'r1', token: 'token-1' }));
    const fake = fakeFetch(({ method, path, body }) => {
      if (path !== '/api/raters/me') return undefined;
      if (method === 'GET') return { status: 200, body: profile(null) };
      const name = (body as { displayName: string | null }).displayName;
      if (name === 'Bad<Name>') return { status: 400, body: { error: { code: 'invalid_request', message: 'displayName: a display name may hold letters, digits, spaces and . _ - only' } } };
      return { status: 200, body: profile(name) };
    });
    vi.stubGlobal('fetch', vi.fn(fake.fetch));
    render(<RaterPage />);
    await screen.findByText('2 days (best 5)');
    expect(screen.getByText('80% of 10 votes on solutions others rated too')).toBeTruthy();
    expect(screen.getByText('75% of 4 checks')).toBeTruthy();
    const input = screen.getByRole('textbox', { name: 'Display name' });
    fireEvent.change(input, { target: { value: 'Bad<Name>' } });
    fireEvent.click(screen.getByRole('button', { name: 'Save name' }));
    expect((await screen.findByRole('alert')).textContent).toContain('invalid_request: displayName');
    fireEvent.change(input, { target: { value: 'Ada' } });
    fireEvent.click(screen.getByRole('button', { name: 'Save name' }));
    expect((await screen.findByRole('status')).textContent).toBe('Saved: you appear as “Ada”.');
    expect(fake.requests.filter((r) => r.method === 'PATCH').map((r) => r.body)).toEqual([{ displayName: 'Bad<Name>' }, { displayName: 'Ada' }]);
  });
});

describe('LeaderboardsPage', () => {
  it('lists both boards, marks your row and renders names as text only', async () => {
    localStorage.setItem('crowdanim.rater', JSON.stringify({ raterId: 'r1', token: 'token-1' }));
    const fake = fakeFetch(({ path }) =>
      path === '/api/leaderboards'
        ? {
            status: 200,
            body: {
              contributors: [{ rank: 1, name: '<img src=x onerror=alert(1)>', anonymous: false, you: false, solutions: 3, rated: 2, good: 2, bestScore: 0.61 }],
              raters: [{ rank: 1, name: 'anonymous 1a2b3c', anonymous: true, you: true, usefulVotes: 9, votes: 11 }],
            },
          }
        : undefined,
    );
    vi.stubGlobal('fetch', vi.fn(fake.fetch));
    const { container } = render(<LeaderboardsPage />);
    const contributors = await screen.findByRole('table', { name: 'Top contributors' });
    expect(within(contributors).getByText('<img src=x onerror=alert(1)>')).toBeTruthy();
    expect(container.querySelector('img')).toBeNull();
    expect(within(contributors).getByText('2 of 2')).toBeTruthy();
    const raters = screen.getByRole('table', { name: 'Top raters' });
    expect(within(raters).getByText('anonymous 1a2b3c (you)')).toBeTruthy();
    expect(fake.requests[0]!.headers.Authorization).toBe('Bearer token-1');
  });
});
