import { parseExperimentConfig } from '@crowdanim/core/schema';
import { fireEvent, render, screen, waitFor, within } from '@testing-library/react';
import { describe, expect, it, vi } from 'vitest';
import { fakeFetch, walkerClip } from '../../test/fixtures';
import { BrowsePage } from './BrowsePage';
import { SolutionPage } from './SolutionPage';

const config = parseExperimentConfig({ population: 8, generations: 3 });
const terms = { distance: 1.5, uprightness: 0.9, footHeight: 0.1, energy: 2, jumpHeight: 0, timeStanding: 3, naturalness: 0 };
const summary = (id: number, average: number | null, votes: number) => ({
  id,
  skeleton: 'walker-v1',
  fitness: id / 10,
  average,
  votes,
  good: average === null ? null : average >= 0.5,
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
    if (/^\/api\/solutions\/\d+\/clip$/.test(url.pathname)) return { status: 200, bytes: walkerClip(10) };
    if (url.pathname === '/api/solutions/2') {
      return { status: 200, body: { ...summary(2, 0.2, 5), config, terms, source: 'browser', generation: 2, parentId: 1, children: [5, 6] } };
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
  });
});

describe('SolutionPage', () => {
  it('shows the player, the aggregate, the terms, the lineage and the actions', async () => {
    serve();
    window.history.replaceState(null, '', '/solutions/2');
    render(<SolutionPage id="2" />);
    expect(screen.getByRole('heading', { name: 'Solution 2' })).toBeTruthy();
    await screen.findByText('Average 0.20');
    expect(screen.getByText('5 votes')).toBeTruthy();
    expect(screen.getByText('poor')).toBeTruthy();
    const table = screen.getByRole('table', { name: 'Fitness terms' });
    expect(within(table).getByRole('rowheader', { name: 'distance' })).toBeTruthy();
    expect(screen.getByRole('link', { name: 'Parent' }).getAttribute('href')).toBe('/solutions/1');
    expect(screen.getByRole('link', { name: 'Solution 5' }).getAttribute('href')).toBe('/solutions/5');
    expect(screen.getByRole('link', { name: 'Download genome' }).getAttribute('href')).toBe('/api/solutions/2/genome');
    expect(screen.getByRole('link', { name: 'Download config' }).getAttribute('download')).toBe('solution-2-config.json');
    expect(screen.getByRole('button', { name: 'Download controller (tfjs model)' })).toBeTruthy();
    await waitFor(() => expect((screen.getByRole('button', { name: 'Pause' }) as HTMLButtonElement).disabled).toBe(false));
    expect(screen.getByRole('slider', { name: 'Position' })).toBeTruthy();
    expect(screen.getByRole('combobox', { name: 'Speed' })).toBeTruthy();

    fireEvent.click(screen.getByRole('button', { name: 'Continue evolving from this' }));
    expect(window.location.pathname + window.location.search).toBe('/studio?from=2');
  });
});
