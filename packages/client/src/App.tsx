import { lazy, Suspense, useEffect, useRef } from 'react';
import { BrowsePage } from './gallery/BrowsePage';
import { LeaderboardsPage } from './gallery/LeaderboardsPage';
import { RaterPage } from './gallery/RaterPage';
import { RatePage } from './gallery/RatePage';
import { SolutionPage } from './gallery/SolutionPage';
import { Link, matchPath, useLocation } from './router';

/** The studio (core/sim, the worker pool, the charts) is its own chunk, loaded only on /studio. */
const StudioPage = lazy(() => import('./studio/StudioPage'));
/** The embedded player (/embed/:id, shown in other sites' iframes) is a chunk of its own, drawn without the header. */
const EmbedPage = lazy(() => import('./embed/EmbedPage'));

const NAV = [
  { to: '/', label: 'Gallery', active: (p: string) => p === '/' || p.startsWith('/solutions/') },
  { to: '/rate', label: 'Rate', active: (p: string) => p === '/rate' },
  { to: '/studio', label: 'Studio', active: (p: string) => p === '/studio' },
  { to: '/leaderboards', label: 'Leaderboards', active: (p: string) => p === '/leaderboards' },
  { to: '/me', label: 'You', active: (p: string) => p === '/me' },
];

function Route({ pathname }: { pathname: string }) {
  if (pathname === '/' || pathname === '') return <BrowsePage />;
  if (pathname === '/rate') return <RatePage />;
  if (pathname === '/me') return <RaterPage />;
  if (pathname === '/leaderboards') return <LeaderboardsPage />;
  if (pathname === '/studio') {
    return (
      <Suspense fallback={<p className="loading" role="status">Loading the studio…</p>}>
        <StudioPage />
      </Suspense>
    );
  }
  const solution = matchPath('/solutions/:id', pathname);
  if (solution) return <SolutionPage id={solution.id!} />;
  return (
    <section className="page">
      <h1>Page not found</h1>
      <p>
        There is nothing at <code>{pathname}</code>. Go to the <Link to="/">gallery</Link>.
      </p>
    </section>
  );
}

export function App() {
  const { pathname } = useLocation();
  const mainRef = useRef<HTMLElement>(null);
  const first = useRef(true);

  // After an in-app navigation, move focus to the new page (keyboard and screen-reader users).
  useEffect(() => {
    if (first.current) {
      first.current = false;
      return;
    }
    mainRef.current?.focus({ preventScroll: true });
  }, [pathname]);

  const embed = matchPath('/embed/:id', pathname);
  if (embed) {
    return (
      <Suspense fallback={null}>
        <EmbedPage id={embed.id!} />
      </Suspense>
    );
  }

  return (
    <>
      <a className="skip-link" href="#main">
        Skip to content
      </a>
      <header className="topbar">
        <Link to="/" className="brand" aria-label="crowdanim home">
          crowdanim
        </Link>
        <nav aria-label="Main">
          <ul>
            {NAV.map((item) => (
              <li key={item.to}>
                <Link to={item.to} aria-current={item.active(pathname) ? 'page' : undefined}>
                  {item.label}
                </Link>
              </li>
            ))}
          </ul>
        </nav>
      </header>
      <main id="main" ref={mainRef} tabIndex={-1}>
        <Route pathname={pathname} />
      </main>
    </>
  );
}
