import { builtInSkeletons } from '@crowdanim/core/schema';
import { useEffect, useId, useMemo, useState } from 'react';
import { ApiError, listSolutions } from '../api/client';
import { SOLUTION_SORTS, type SolutionSort, type SolutionSummary } from '../api/types';
import { Link, navigate, useLocation } from '../router';
import { Badge, formatAverage, formatComparison, formatFitness, formatVotes, formatWeighted, GlitchBadge } from './format';
import { Preview } from './Preview';

const PAGE_SIZE = 24;

/** `comparison`: the Bradley–Terry score from pair votes ("which of these two looks more natural?"). */
const SORT_LABELS: Record<SolutionSort, string> = { rating: 'rating', fitness: 'fitness', recent: 'recent', comparison: 'compared' };

/** The gallery: every published solution with a looping preview, sortable and filterable by skeleton. */
export function BrowsePage() {
  const { search } = useLocation();
  const sortParam = search.get('sort');
  const sort: SolutionSort = SOLUTION_SORTS.includes(sortParam as SolutionSort) ? (sortParam as SolutionSort) : 'rating';
  const skeleton = search.get('skeleton') ?? '';
  // Solutions flagged as glitches by several raters are left out unless asked for.
  const flagged = search.get('flagged') === 'include';
  const [items, setItems] = useState<SolutionSummary[]>([]);
  const [cursor, setCursor] = useState<string | null>(null);
  const [loading, setLoading] = useState(true);
  const [error, setError] = useState<string | null>(null);
  const [seenSkeletons, setSeenSkeletons] = useState<string[]>([]);
  const sortId = useId();
  const skeletonId = useId();
  const flaggedId = useId();

  useEffect(() => {
    const controller = new AbortController();
    setLoading(true);
    setError(null);
    setItems([]);
    setCursor(null);
    listSolutions({ sort, skeleton: skeleton || undefined, limit: PAGE_SIZE, flagged }, controller.signal).then(
      (page) => {
        setItems(page.items);
        setCursor(page.nextCursor);
        setLoading(false);
        setSeenSkeletons((seen) => [...new Set([...seen, ...page.items.map((i) => i.skeleton)])]);
      },
      (e: unknown) => {
        if ((e as Error).name === 'AbortError') return;
        setError(e instanceof ApiError ? e.summary : (e as Error).message);
        setLoading(false);
      },
    );
    return () => controller.abort();
  }, [sort, skeleton, flagged]);

  const loadMore = async () => {
    if (!cursor) return;
    setLoading(true);
    try {
      const page = await listSolutions({ sort, skeleton: skeleton || undefined, limit: PAGE_SIZE, cursor, flagged });
      setItems((old) => [...old, ...page.items.filter((i) => !old.some((o) => o.id === i.id))]);
      setCursor(page.nextCursor);
    } catch (e) {
      setError(e instanceof ApiError ? e.summary : (e as Error).message);
    } finally {
      setLoading(false);
    }
  };

  const skeletonOptions = useMemo(() => {
    const ids = new Set([...Object.keys(builtInSkeletons), ...seenSkeletons]);
    if (skeleton) ids.add(skeleton);
    return [...ids].sort();
  }, [seenSkeletons, skeleton]);

  const setParam = (name: 'sort' | 'skeleton' | 'flagged', value: string) => {
    const next = new URLSearchParams(search);
    if (value && !(name === 'sort' && value === 'rating')) next.set(name, value);
    else next.delete(name);
    const text = next.toString();
    navigate(text ? `/?${text}` : '/', { replace: true });
  };

  return (
    <section className="page browse-page" aria-labelledby="browse-title">
      <h1 id="browse-title">Gallery</h1>
      <p className="lead">
        Animations evolved in browsers and batch runs, rated by people. <Link to="/rate">Rate some</Link> or evolve your own in the{' '}
        <Link to="/studio">studio</Link>.
      </p>
      <div className="filters">
        <label htmlFor={sortId}>Sort by</label>
        <select id={sortId} value={sort} onChange={(e) => setParam('sort', e.currentTarget.value)}>
          {SOLUTION_SORTS.map((s) => (
            <option key={s} value={s}>
              {SORT_LABELS[s]}
            </option>
          ))}
        </select>
        <label htmlFor={skeletonId}>Skeleton</label>
        <select id={skeletonId} value={skeleton} onChange={(e) => setParam('skeleton', e.currentTarget.value)}>
          <option value="">All</option>
          {skeletonOptions.map((id) => (
            <option key={id} value={id}>
              {id}
            </option>
          ))}
        </select>
        <input id={flaggedId} type="checkbox" checked={flagged} onChange={(e) => setParam('flagged', e.currentTarget.checked ? 'include' : '')} />
        <label htmlFor={flaggedId}>Show glitches</label>
      </div>
      {error ? (
        <p className="error" role="alert">
          Could not load the gallery: {error}
        </p>
      ) : null}
      <ul className="cards" aria-label="Solutions" aria-busy={loading}>
        {items.map((item) => (
          <li key={item.id}>
            <Link to={`/solutions/${item.id}`} className="card">
              <Preview id={item.id} />
              <span className="card-title" title={item.character}>
                {item.character}
              </span>
              <span className="card-meta">
                Solution {item.id} · {item.skeleton}
              </span>
              <span className="card-stats">
                <span className="average">{item.average === null ? 'no votes' : `Average ${formatAverage(item.average)}`}</span>
                <span className="votes">{formatVotes(item.votes)}</span>
                <Badge good={item.good} />
                <GlitchBadge flags={item.glitchFlags} flagged={item.flagged} />
              </span>
              <span className="card-meta">
                fitness {formatFitness(item.fitness)}
                {item.weighted !== null ? ` · weighted ${formatWeighted(item.weighted)}` : ''}
                {item.comparison ? ` · compared ${formatComparison(item.comparison)}` : ''}
              </span>
            </Link>
          </li>
        ))}
      </ul>
      {!loading && !error && items.length === 0 ? <p className="empty-title">No solutions yet{skeleton ? ` for ${skeleton}` : ''}.</p> : null}
      {loading ? <p role="status">Loading…</p> : null}
      {cursor ? (
        <button type="button" className="load-more" onClick={() => void loadMore()} disabled={loading}>
          Load more
        </button>
      ) : null}
    </section>
  );
}
