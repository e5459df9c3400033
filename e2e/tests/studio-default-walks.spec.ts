import { expect, test } from '@playwright/test';
import { screenshot } from '../support/app.js';

/**
 * What a newcomer gets: open the studio, press Start with nothing changed,
 * and the run ends (the default 188 generations, within a couple of minutes
 * here) with a walker that walks 10 m in 10 s without falling, said in plain
 * words, and whose gait report calls it a natural walk: only the feet on the
 * ground, the pelvis up, the legs taking turns, the torso steady. The run is
 * deterministic (config version 3 defaults, seed 1), so this is the same
 * walker every time, in Node and in Chromium.
 */
test('studio: Start with the defaults ends with a walker that walks 10 m naturally without falling', async ({ page }) => {
  test.setTimeout(300_000);
  await page.goto('/studio');
  await expect(page.getByText('Config version 3')).toBeVisible();
  await page.getByRole('button', { name: 'Start' }).click();
  const status = page.getByRole('status', { name: 'Run status' });
  await expect(status).toContainText(/Generation \d+ of 188/);
  const canvas = page.getByLabel('Best animation');
  await expect(status).toContainText('finished', { timeout: 280_000 });
  const summary = page.getByTestId('best-summary');
  await expect(summary).toContainText(/Walked \d+(\.\d)? m in 10 s without falling/);
  const metres = Number(/Walked (\d+(?:\.\d)?) m/.exec((await summary.textContent()) ?? '')![1]);
  expect(metres).toBeGreaterThanOrEqual(10);
  const gait = page.getByRole('region', { name: 'Gait of the best' });
  await expect(gait.getByTestId('gait-verdict')).toHaveText(/^A natural walk/);
  await expect(gait).toContainText('the legs taking turns');
  await expect(gait).toContainText('Only the feet touch the ground.');
  // The walker moves: two pictures of the replay a moment apart differ.
  const first = await canvas.screenshot();
  await expect.poll(async () => Buffer.compare(first, await canvas.screenshot()) !== 0).toBe(true);
  await screenshot(page, 'studio-default-walks');
});
