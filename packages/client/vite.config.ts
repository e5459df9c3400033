import react from '@vitejs/plugin-react';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

/**
 * `@crowdanim/core-src/<file>`: one of core's source files that imports no
 * zod, tfjs or planck (the built-in skeletons' data, bodySide), for the
 * rating route. Core's `schema` entry validates the built-ins with zod when
 * it loads; its package exports offer no narrower entry yet.
 */
export const coreSource = { find: /^@crowdanim\/core-src\//, replacement: fileURLToPath(new URL('../core/src/', import.meta.url)) };

/**
 * The workspace packages (@crowdanim/core, @crowdanim/worker) are linked with
 * workspace:* and export TypeScript sources: Vite treats linked packages as
 * source code, so it transforms and bundles them like the client's own files
 * (and follows the worker's `new Worker(new URL(...), { type: 'module' })`).
 *
 * Chunks: the entry holds the gallery, rating and solution pages (core's
 * schema and clip entry points only); the studio is a React.lazy chunk with
 * core/sim, the worker pool and uPlot; the tfjs export is a dynamic import on
 * click. `pnpm bench` checks what each route loads.
 */
/**
 * The early entry (src/boot/early.ts) as an async module script at the top
 * of index.html's head, so it runs as soon as it arrives, before the main
 * chunk has downloaded. Vite puts every script it finds in index.html into
 * one entry; this one is a separate input, and its tag is added here.
 */
function earlyEntry(): Plugin {
  return {
    name: 'crowdanim-early-entry',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler(_html, ctx) {
        const chunk = Object.values(ctx.bundle ?? {}).find((c) => c.type === 'chunk' && c.isEntry && c.name === 'early');
        if (!chunk) throw new Error('the build has no early entry chunk');
        return [{ tag: 'script', attrs: { type: 'module', async: true, crossorigin: true, src: `/${chunk.fileName}` }, injectTo: 'head-prepend' }];
      },
    },
  };
}

/**
 * The installable gallery: a web app manifest and a Workbox service worker
 * (sw.js, registered by src/offline/register-sw.ts). It precaches the shell
 * and every page's chunks but the studio's (its workers, the simulation and
 * tfjs are megabytes a phone that only rates should not download on install);
 * those are cached when first used. Navigations fall back to the cached
 * index.html offline (but the embeddable player's); /api is never answered from a cache (votes go through
 * the page's queue, src/offline).
 */
const STUDIO_ONLY = ['**/StudioPage-*.js', '**/StudioPage-*.css', '**/run-worker-*.js', '**/evaluator-worker-*.js', '**/export-worker-*.js', '**/play-worker-*.js', '**/src-*.js', '**/sim-*.js', '**/job-*.js'];

const pwa = VitePWA({
  injectRegister: false,
  registerType: 'autoUpdate',
  includeAssets: ['icon.svg'],
  manifest: {
    name: 'crowdanim: rate evolved motions',
    short_name: 'crowdanim',
    description: 'Rate which evolved character motions look natural, and evolve your own.',
    start_url: '/rate',
    scope: '/',
    display: 'standalone',
    background_color: '#f4f7fb',
    theme_color: '#1f3a5f',
    icons: [
      { src: '/icon-192.png', sizes: '192x192', type: 'image/png', purpose: 'any' },
      { src: '/icon-512.png', sizes: '512x512', type: 'image/png', purpose: 'any' },
      { src: '/icon-512.png', sizes: '512x512', type: 'image/png', purpose: 'maskable' },
      { src: '/icon.svg', sizes: 'any', type: 'image/svg+xml' },
    ],
  },
  workbox: {
    globPatterns: ['**/*.{js,css,html,png,svg,webmanifest}'],
    globIgnores: STUDIO_ONLY,
    navigateFallback: '/index.html',
    // /embed/* is framed by other sites: only the server's own answer carries the headers that allow it (a cached index.html forbids framing).
    navigateFallbackDenylist: [/^\/api\//, /^\/embed\//],
    // Hashed assets never change: whatever the studio loads is kept once fetched.
    runtimeCaching: [{ urlPattern: ({ url }) => url.pathname.startsWith('/assets/'), handler: 'CacheFirst', options: { cacheName: 'crowdanim-assets', expiration: { maxEntries: 60 } } }],
    cleanupOutdatedCaches: true,
    clientsClaim: true,
  },
});

const api = { '/api': { target: 'http://127.0.0.1:3000', changeOrigin: false } };

export default defineConfig({
  plugins: [react(), earlyEntry(), pwa],
  resolve: { alias: [coreSource] },
  worker: { format: 'es' },
  server: { proxy: api },
  preview: { proxy: api },
  build: {
    target: 'es2022',
    manifest: true,
    sourcemap: false,
    // tfjs (on-click chunk) is large on purpose; the rating pages are checked by `bench`.
    chunkSizeWarningLimit: 2500,
    rollupOptions: { input: { index: fileURLToPath(new URL('index.html', import.meta.url)), early: fileURLToPath(new URL('src/boot/early.ts', import.meta.url)) } },
  },
});
