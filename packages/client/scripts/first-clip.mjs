#!/usr/bin/env node
// rate_first_clip_ms: how long a first visit to /rate takes, from navigation
// to the first drawn frame of the first clip, on a slow phone: Chromium's
// network emulation at 1.6 Mbit/s down, 750 kbit/s up, 150 ms round trip,
// and a 4x CPU slowdown. The real server (packages/server) serves the built
// client (dist/) on a fresh temporary SQLite database with the demo
// solutions, as the e2e tests start it. Each run is a new browser context
// (empty cache and storage: a new rater, as a first visitor), with the
// service worker blocked (a first visit has none yet). The player marks its
// first frame (performance mark `crowdanim:first-clip-frame`, ClipPlayer);
// its startTime is milliseconds since navigation start. Median of 5.
//
// rate_next_clip_ms: in the same visits, the rater watches the first clip
// for WATCH_MS and taps Yes; the time from the tap to the next animation on
// screen (the stage's data-solution-id naming another solution), with the
// next task and clip fetched ahead while the first one played. Then it taps
// Yes as soon as that second one is answerable, before anything is fetched
// ahead: rate_next_clip_unprefetched_ms is the same time the usual way
// (the vote, a new task, its clip). Medians of 5.
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..', '..');
// playwright-core is core's dev dependency (its browser golden tests); the client borrows it rather than adding a copy.
const { chromium } = createRequire(join(root, 'packages', 'core', 'package.json'))('playwright-core');
const launch = JSON.parse(readFileSync(join(root, 'scripts', 'chromium.json'), 'utf8'));

const RUNS = 5;
const PORT = Number(process.env.BENCH_PORT ?? 3931);
const BASE = `http://127.0.0.1:${PORT}`;
const MARK = 'crowdanim:first-clip-frame';
const NETWORK = { offline: false, latency: 150, downloadThroughput: (1.6e6 / 8) | 0, uploadThroughput: (750e3 / 8) | 0 };
const CPU_SLOWDOWN = 4;
/** How long the rater watches the first clip before answering: longer than the page's 1.5 s before it fetches ahead, plus the fetch. */
const WATCH_MS = 4000;

/** Taps Yes once it can be answered; resolves with the ms from the tap to the next solution on the stage. */
async function tapYesAndTimeNext(page) {
  const yes = page.locator('button.vote-yes:enabled');
  await yes.waitFor({ timeout: 60_000 });
  await page.evaluate(() => {
    const stage = document.querySelector('.rate-stage');
    const before = stage.getAttribute('data-solution-id');
    window.__nextClip = new Promise((resolve) => {
      let tappedAt;
      document.addEventListener('click', () => (tappedAt ??= performance.now()), { capture: true, once: true });
      const observer = new MutationObserver(() => {
        const shown = stage.getAttribute('data-solution-id');
        if (shown && shown !== before && tappedAt !== undefined) {
          observer.disconnect();
          resolve(performance.now() - tappedAt);
        }
      });
      observer.observe(stage, { attributes: true, attributeFilter: ['data-solution-id'] });
    });
  });
  await yes.tap();
  return Math.round(await page.evaluate(() => window.__nextClip));
}

const median = (values) => [...values].sort((a, b) => a - b)[(values.length - 1) / 2];

async function waitForHealth(deadline) {
  for (;;) {
    try {
      const response = await fetch(`${BASE}/api/health`);
      if (response.ok) return;
    } catch {
      // Not listening yet.
    }
    if (Date.now() > deadline) throw new Error(`the server did not answer ${BASE}/api/health`);
    await new Promise((resolve) => setTimeout(resolve, 250));
  }
}

const dbDir = mkdtempSync(join(tmpdir(), 'crowdanim-bench-'));
const server = spawn('node', ['--import', 'tsx', 'src/main.ts'], {
  cwd: join(root, 'packages', 'server'),
  env: {
    ...process.env,
    PORT: String(PORT),
    HOST: '127.0.0.1',
    CROWDANIM_LOG_LEVEL: 'warn',
    CROWDANIM_DB: join(dbDir, 'bench.db'),
    CROWDANIM_CLIENT_DIR: join(here, '..', 'dist'),
    // Five first visits from one address create five raters.
    CROWDANIM_RATE_RATER_CREATION: '0',
    CROWDANIM_GOLD_RATE: '0',
    // Single tasks only (the server's default makes half of them pairs): the figures time one clip and a Yes, as before pairs.
    CROWDANIM_PAIR_SHARE: '0',
  },
  stdio: ['ignore', 'ignore', 'inherit'],
});
const serverExit = new Promise((resolve) => server.once('exit', resolve));

let browser;
try {
  await waitForHealth(Date.now() + 120_000);
  browser = await chromium.launch({ executablePath: process.env.CHROMIUM_PATH ?? launch.executablePath, args: launch.args });
  const samples = [];
  const next = [];
  const unprefetched = [];
  for (let run = 0; run < RUNS; run++) {
    const context = await browser.newContext({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, serviceWorkers: 'block' });
    const page = await context.newPage();
    const cdp = await context.newCDPSession(page);
    await cdp.send('Network.enable');
    await cdp.send('Network.setCacheDisabled', { cacheDisabled: true });
    await cdp.send('Network.emulateNetworkConditions', NETWORK);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: CPU_SLOWDOWN });
    await page.goto(`${BASE}/rate`, { waitUntil: 'commit' });
    await page.waitForFunction((mark) => performance.getEntriesByName(mark).length > 0, MARK, { timeout: 60_000, polling: 50 });
    const ms = await page.evaluate((mark) => performance.getEntriesByName(mark)[0].startTime, MARK);
    samples.push(Math.round(ms));
    // The rater watches (a wait here is the point: the page fetches ahead while the clip plays), then answers.
    await page.waitForTimeout(WATCH_MS);
    next.push(await tapYesAndTimeNext(page));
    unprefetched.push(await tapYesAndTimeNext(page));
    await context.close();
  }
  console.log(`/rate first clip frame, ${RUNS} first visits (1.6 Mbit/s, 150 ms RTT, CPU x${CPU_SLOWDOWN}): ${samples.join(', ')} ms`);
  console.log(`next clip after a vote, fetched ahead while the first played ${WATCH_MS} ms: ${next.join(', ')} ms`);
  console.log(`next clip after a vote cast at once (nothing fetched ahead): ${unprefetched.join(', ')} ms`);
  console.log(`rate_first_clip_ms: ${median(samples)}`);
  console.log(`rate_next_clip_ms: ${median(next)}`);
  console.log(`rate_next_clip_unprefetched_ms: ${median(unprefetched)}`);
} finally {
  await browser?.close();
  server.kill('SIGTERM');
  await serverExit;
  rmSync(dbDir, { recursive: true, force: true });
}
