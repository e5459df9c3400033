import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import compression from 'compression';
import express, { type RequestHandler, type Router } from 'express';

export const NOT_BUILT_PAGE = `<!doctype html>
<html lang="en">
<head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1"><title>crowdanim: client not built yet</title>
<style>body{font:16px/1.5 system-ui,sans-serif;max-width:40em;margin:3em auto;padding:0 1em;color:#222}code{background:#eee;padding:.1em .3em;border-radius:3px}</style></head>
<body>
<h1>The client is not built yet</h1>
<p>The crowdanim server is running, and its API answers under <a href="/api/health"><code>/api</code></a>
(see <a href="/api/openapi.json"><code>/api/openapi.json</code></a>), but there is no built client to serve.</p>
<p>Build it with <code>pnpm build</code> (it lands in <code>packages/client/dist</code>), then reload this page.</p>
</body>
</html>
`;

/**
 * Serves the built client (Vite's dist folder): hashed assets cached for a
 * year, index.html never cached, and index.html for any other GET that is
 * not under /api (the SPA's own routes), with the head `headFor` gives a
 * path (the link-preview tags of a solution's page). Without a build, a
 * clear page says so. The folder is looked at per request, so a build made while the
 * server runs is picked up. Everything it sends is compressed for clients
 * that accept it (gzip or brotli): on a slow phone network the rating
 * page's script is a third of its size on the wire. The API is not: its
 * answers are small, and the clip and genome are binary floats.
 */
export function clientRouter(dir: string, options: { headFor?: (path: string, origin: string) => Promise<string | undefined> } = {}): Router {
  const router = express.Router();
  const index = join(dir, 'index.html');
  router.use(compression());
  router.use(
    express.static(dir, {
      index: false,
      fallthrough: true,
      setHeaders: (res, path) => {
        res.setHeader('Cache-Control', /[\\/]assets[\\/]/.test(path) ? 'public, max-age=31536000, immutable' : 'no-cache');
      },
    }),
  );
  const fallback: RequestHandler = async (req, res, next) => {
    if ((req.method !== 'GET' && req.method !== 'HEAD') || req.path.startsWith('/api/') || req.path === '/api') {
      next();
      return;
    }
    if (/\.[A-Za-z0-9]+$/.test(req.path)) {
      // A missing file, not a client route.
      res.status(404).type('text').send('not found');
      return;
    }
    res.setHeader('Cache-Control', 'no-cache');
    if (!existsSync(index)) {
      res.status(200).type('html').send(NOT_BUILT_PAGE);
      return;
    }
    // Link previews: crawlers read the page's head without running the client.
    const head = await options.headFor?.(req.path, `${req.protocol}://${req.get('host') ?? 'localhost'}`);
    if (head === undefined) res.sendFile(index);
    else res.type('html').send(readFileSync(index, 'utf8').replace('</head>', `  ${head}\n  </head>`));
  };
  router.use(fallback);
  return router;
}
