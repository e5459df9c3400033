import { Workbox } from 'workbox-window';

/**
 * Registers the service worker (vite-plugin-pwa's Workbox sw.js): the
 * gallery's shell then loads offline and the app installs to a home screen.
 * Loaded after the page's load event (main.tsx), off the first clip's path.
 * A new version takes over at once (autoUpdate); the page reloads into it
 * only on its next navigation, so a vote in progress is never interrupted.
 */
export function registerServiceWorker(): void {
  if (!('serviceWorker' in navigator)) return;
  const workbox = new Workbox('/sw.js', { scope: '/' });
  workbox.register().catch((error: unknown) => {
    // No service worker (private mode, an http origin other than localhost): the app works online as before.
    console.warn('service worker not registered:', error);
  });
}
