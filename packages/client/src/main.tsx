import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { App } from './App';
import { prefetchFirstTask } from './gallery/first-task';
import { syncVotesWhenOnline } from './offline/votes';
import './styles.css';

// /rate's task and clip are requested before the first render, alongside React's start.
if (window.location.pathname === '/rate') prefetchFirstTask();
syncVotesWhenOnline();
// The service worker (offline shell, install) once the page has loaded: never in the way of the first clip.
if (import.meta.env.PROD) {
  window.addEventListener('load', () => void import('./offline/register-sw').then((m) => m.registerServiceWorker()), { once: true });
}

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <App />
  </StrictMode>,
);
