import { useEffect, useId, useRef, useState } from 'react';
import { Link } from '../router';

export const NAV = [
  { to: '/', label: 'Gallery', active: (p: string) => p === '/' || p.startsWith('/solutions/') },
  { to: '/rate', label: 'Rate', active: (p: string) => p === '/rate' },
  { to: '/studio', label: 'Studio', active: (p: string) => p === '/studio' },
  { to: '/leaderboards', label: 'Leaderboards', active: (p: string) => p === '/leaderboards' },
  { to: '/me', label: 'You', active: (p: string) => p === '/me' },
] as const;

/**
 * The main navigation. Wide screens show the links in a row; narrow ones
 * (styles.css, under 640 px) a Menu button that opens them as a list, so
 * every page stays reachable at any width. The links are the same elements
 * in both layouts (one nav landmark, one set of names).
 */
export function MainNav({ pathname }: { pathname: string }) {
  const [open, setOpen] = useState(false);
  const listId = useId();
  const buttonRef = useRef<HTMLButtonElement>(null);

  // A navigation closes the menu: the new page, not the menu, should have the screen.
  useEffect(() => setOpen(false), [pathname]);

  useEffect(() => {
    if (!open) return;
    const onKey = (event: KeyboardEvent) => {
      if (event.key !== 'Escape') return;
      setOpen(false);
      buttonRef.current?.focus();
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [open]);

  return (
    <nav aria-label="Main" className={open ? 'main-nav open' : 'main-nav'}>
      <button ref={buttonRef} type="button" className="menu-button" aria-expanded={open} aria-controls={listId} onClick={() => setOpen((o) => !o)}>
        Menu
      </button>
      <ul id={listId}>
        {NAV.map((item) => (
          <li key={item.to}>
            <Link to={item.to} aria-current={item.active(pathname) ? 'page' : undefined} onClick={() => setOpen(false)}>
              {item.label}
            </Link>
          </li>
        ))}
      </ul>
    </nav>
  );
}
