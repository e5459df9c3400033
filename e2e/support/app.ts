import { spawn } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Page } from '@playwright/test';

export const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const SHOTS = fileURLToPath(new URL('../artifacts/screenshots/', import.meta.url));

/** Saves a full-page screenshot under e2e/artifacts/screenshots (ignored by git). */
export async function screenshot(page: Page, name: string): Promise<void> {
  mkdirSync(SHOTS, { recursive: true });
  await page.screenshot({ path: `${SHOTS}${name}.png`, fullPage: true });
}

/** Collects main-thread long tasks (over 50 ms, as the browser reports them) from page load on. */
export async function observeLongTasks(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const store: { start: number; duration: number }[] = [];
    (globalThis as unknown as { __longTasks: typeof store }).__longTasks = store;
    new PerformanceObserver((list) => {
      for (const entry of list.getEntries()) store.push({ start: entry.startTime, duration: entry.duration });
    }).observe({ type: 'longtask', buffered: true });
  });
}

export async function longTasksSince(page: Page, since: number): Promise<{ start: number; duration: number }[]> {
  return page.evaluate(
    (t) => (globalThis as unknown as { __longTasks: { start: number; duration: number }[] }).__longTasks.filter((e) => e.start >= t),
    since,
  );
}

export const pageNow = (page: Page) => page.evaluate(() => performance.now());

/** Runs `pnpm batch` with the given arguments from the repository root. */
export function runBatch(args: string[]): Promise<{ code: number | null; stderr: string }> {
  return new Promise((resolve) => {
    const child = spawn('pnpm', ['batch', ...args], { cwd: ROOT, env: { ...process.env, INIT_CWD: ROOT } });
    let stderr = '';
    child.stderr.on('data', (chunk: Buffer) => (stderr += chunk.toString()));
    child.stdout.resume();
    child.on('close', (code) => resolve({ code, stderr }));
  });
}
