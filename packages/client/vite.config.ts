import react from '@vitejs/plugin-react';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';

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

const api = { '/api': { target: 'http://127.0.0.1:3000', changeOrigin: false } };

export default defineConfig({
  plugins: [react(), earlyEntry()],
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
