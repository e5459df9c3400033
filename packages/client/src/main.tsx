import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { App } from './App';
import { prefetchFirstTask } from './gallery/first-task';
import { syncVotesWhenOnline } from './offline/votes';
import './styles.css';

// /rate's task and clip are requested before the first render, alongside React's start.
if (window.location.pathname === '/rate') prefetchFirstTask();
syncVotesWhenOnline();
// The service worker (offline shell, install) once the page has loaded and gone idle: its precache
// (half a megabyte) must not share a slow network with the first clip.
// Not from the embeddable player (a page on another site framing it has not asked to install anything), nor
// from the studio, whose main thread must stay free while a run starts (its pages register on their next load).
const installable = !window.location.pathname.startsWith('/embed/') && window.location.pathname !== '/studio';
if (import.meta.env.PROD && installable) {
  const register = () => void import('./offline/register-sw').then((m) => m.registerServiceWorker());
  const whenIdle = () => (typeof requestIdleCallback === 'function' ? requestIdleCallback(register, { timeout: 5000 }) : setTimeout(register, 1000));
  window.addEventListener('load', whenIdle, { once: true });
}

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <App />
  </StrictMode>,
);
