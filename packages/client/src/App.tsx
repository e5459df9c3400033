import { lazy, Suspense, useEffect, useRef, type ReactNode } from 'react';
import { RatePage } from './gallery/RatePage';
import { MainNav } from './nav/MainNav';
import { Link, matchPath, useLocation } from './router';

/**
 * The rating page is in the entry chunk (most visitors come to rate, on a
 * phone, and its first clip must not wait for a second chunk); every other
 * page is a chunk of its own, so /rate loads none of their code (the
 * gallery's and solution page's core schema and zod among it).
 */
const BrowsePage = lazy(() => import('./gallery/BrowsePage').then((m) => ({ default: m.BrowsePage })));
const SolutionPage = lazy(() => import('./gallery/SolutionPage').then((m) => ({ default: m.SolutionPage })));
const RaterPage = lazy(() => import('./gallery/RaterPage').then((m) => ({ default: m.RaterPage })));
const LeaderboardsPage = lazy(() => import('./gallery/LeaderboardsPage').then((m) => ({ default: m.LeaderboardsPage })));

/** The studio (core/sim, the worker pool, the charts) is its own chunk, loaded only on /studio. */
const StudioPage = lazy(() => import('./studio/StudioPage'));
/** The embedded player (/embed/:id, shown in other sites' iframes) is a chunk of its own, drawn without the header. */
const EmbedPage = lazy(() => import('./embed/EmbedPage'));
/** The live controller (/play/:id: its worker carries the physics and the controller) is a chunk of its own. */
const PlayPage = lazy(() => import('./play/PlayPage'));

function Lazy({ children, what = 'the page' }: { children: ReactNode; what?: string }) {
  return (
    <Suspense
      fallback={
        <p className="loading" role="status">
          Loading {what}…
        </p>
      }
    >
      {children}
    </Suspense>
  );
}

function Route({ pathname }: { pathname: string }) {
  if (pathname === '/' || pathname === '')
    return (
      <Lazy>
        <BrowsePage />
      </Lazy>
    );
  if (pathname === '/rate') return <RatePage />;
  if (pathname === '/me')
    return (
      <Lazy>
        <RaterPage />
      </Lazy>
    );
  if (pathname === '/leaderboards')
    return (
      <Lazy>
        <LeaderboardsPage />
      </Lazy>
    );
  if (pathname === '/studio')
    return (
      <Lazy what="the studio">
        <StudioPage />
      </Lazy>
    );
  const play = matchPath('/play/:id', pathname);
  if (play)
    return (
      <Lazy what="the live character">
        <PlayPage id={play.id!} />
      </Lazy>
    );
  const solution = matchPath('/solutions/:id', pathname);
  if (solution)
    return (
      <Lazy>
        <SolutionPage id={solution.id!} />
      </Lazy>
    );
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
        <MainNav pathname={pathname} />
      </header>
      <main id="main" ref={mainRef} tabIndex={-1}>
        <Route pathname={pathname} />
      </main>
    </>
  );
}
