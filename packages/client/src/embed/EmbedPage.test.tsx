import { render, screen, waitFor } from '@testing-library/react';
import { describe, expect, it, vi } from 'vitest';
import { builtInSkeletons } from '@crowdanim/core/schema';
import { fakeFetch, walkerClip } from '../../test/fixtures';
import { App } from '../App';

function serve() {
  const fake = fakeFetch(({ method, path }) => {
    if (method === 'GET' && path === '/api/solutions/4/clip') return { status: 200, bytes: walkerClip(20) };
    return undefined;
  });
  vi.stubGlobal('fetch', vi.fn(fake.fetch));
  return fake;
}

describe('the embedded player (/embed/:id)', () => {
  it('shows only the looping player and a link to the solution in a new tab: no header, no navigation', async () => {
    const server = serve();
    window.history.replaceState(null, '', '/embed/4');
    render(<App />);
    const canvas = await screen.findByRole('img', { name: 'Animation of solution 4' });
    await waitFor(() => expect(canvas.getAttribute('data-ground-pieces')).toBe('0'));
    expect(screen.queryByRole('navigation')).toBeNull();
    expect(screen.queryByRole('banner')).toBeNull();
    expect(screen.queryByRole('button')).toBeNull();
    const link = screen.getByRole('link', { name: 'crowdanim ↗' });
    expect(link.getAttribute('href')).toBe('/solutions/4');
    expect(link.getAttribute('target')).toBe('_blank');
    expect(link.getAttribute('rel')).toBe('noopener');
    expect(document.documentElement.classList.contains('embed-document')).toBe(true);
    expect(document.title).toBe(`${builtInSkeletons['walker-v1']!.description} · crowdanim solution 4`);
    // The clip alone: the built-in walker needs no solution detail.
    expect(server.requests.map((r) => r.path)).toEqual(['/api/solutions/4/clip']);
  });

  it('says so when there is no such solution', async () => {
    serve();
    window.history.replaceState(null, '', '/embed/99');
    render(<App />);
    expect(await screen.findByText('There is no solution 99.')).toBeTruthy();
    expect(screen.getByRole('link', { name: 'crowdanim ↗' }).getAttribute('href')).toBe('/solutions/99');
  });
});
