import { prefetchFirstTask } from '../gallery/first-task';

/**
 * A second, tiny entry of the build (vite.config.ts: earlyEntry), loaded by
 * its own async module script: on /rate it asks for the first task and its
 * clip while the main chunk (React) is still downloading, which on a slow
 * phone network is most of the wait. It shares first-task.ts's module with
 * the main entry, so the page takes the answer it started.
 */
if (window.location.pathname === '/rate') prefetchFirstTask();
