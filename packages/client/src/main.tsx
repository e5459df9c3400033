import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { App } from './App';
import { prefetchFirstTask } from './gallery/first-task';
import { syncVotesWhenOnline } from './offline/votes';
import './styles.css';

// /rate's task and clip are requested before the first render, alongside React's start.
if (window.location.pathname === '/rate') prefetchFirstTask();
syncVotesWhenOnline();

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <App />
  </StrictMode>,
);
