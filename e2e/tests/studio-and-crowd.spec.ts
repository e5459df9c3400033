import { expect, test, type Browser, type Page } from '@playwright/test';
import { longTasksSince, observeLongTasks, pageNow, screenshot } from '../support/app.js';

/**
 * The whole loop for a person: evolve in the studio, publish, let two raters
 * rate, read the aggregate on the solution page, and see "nothing left".
 * Serial: later steps use the solution the first one published.
 */
test.describe.configure({ mode: 'serial' });

let publishedId = '';

async function configureSmallRun(page: Page, generations: number): Promise<void> {
  await page.getByLabel('Skeleton', { exact: true }).selectOption('walker-v1');
  await page.getByLabel('Optimizer').selectOption('de');
  await page.getByLabel('Population').fill('8');
  await page.getByLabel('Generations').fill(String(generations));
  await page.getByLabel('Episode seconds').fill('3');
}

test('studio: a DE run of the walker charts, animates, stays responsive and publishes', async ({ page }) => {
  await observeLongTasks(page);
  await page.goto('/studio');
  await configureSmallRun(page, 4);
  const status = page.getByRole('status', { name: 'Run status' });
  const started = await pageNow(page);
  await page.getByRole('button', { name: 'Start' }).click();
  await expect(status).toContainText(/Generation [1-4] of 4/);
  const canvas = page.getByLabel('Best animation');
  const first = await canvas.screenshot();
  await expect(status).toContainText('finished', { timeout: 120_000 });
  await expect(status).toContainText('Generation 4 of 4');
  // The replay keeps moving: two pictures of the canvas a few frames apart differ.
  await expect.poll(async () => Buffer.compare(first, await canvas.screenshot()) !== 0).toBe(true);
  for (const chart of ['Fitness per generation', 'Population fitness', 'Evaluation rate']) {
    await expect(page.getByRole('figure', { name: chart })).toBeVisible();
  }
  const longTasks = (await longTasksSince(page, started)).filter((t) => t.duration > 100);
  expect(longTasks, `main-thread tasks over 100 ms: ${JSON.stringify(longTasks)}`).toEqual([]);
  await screenshot(page, 'studio');

  await page.getByRole('button', { name: 'Publish best' }).click();
  const outcome = page.getByRole('status', { name: 'Publish result' });
  await expect(outcome).toContainText(/Published as solution \S+/);
  publishedId = /Published as solution (\S+)/.exec((await outcome.textContent()) ?? '')![1]!;
});

async function rateEverything(browser: Browser, name: string): Promise<number> {
  const context = await browser.newContext();
  const page = await context.newPage();
  await page.goto('/rate');
  await expect(page.getByRole('heading', { name: 'Does this motion look natural and life-like?' })).toBeVisible();
  let votes = 0;
  const nothingLeft = page.getByText('Nothing left to rate');
  // Enabled: between two tasks the last clip stays on screen with its buttons disabled, and a key pressed then is ignored.
  const yes = page.getByRole('button', { name: 'Yes', exact: true }).and(page.locator(':enabled'));
  for (;;) {
    await expect(nothingLeft.or(yes)).toBeVisible();
    if (await nothingLeft.isVisible()) break;
    if (votes === 0) await screenshot(page, `rate-${name}`);
    // Alternate the mouse and the keyboard: both must work.
    if (votes % 2 === 0) await yes.click();
    else await page.keyboard.press('y');
    votes++;
    await expect(page.getByText(`Your votes: ${votes}`)).toBeVisible();
  }
  await context.close();
  return votes;
}

test('two raters rate it; the solution page shows the aggregate; a third rater has nothing left', async ({ browser, page }) => {
  expect(publishedId).not.toBe('');
  const first = await rateEverything(browser, 'first');
  const second = await rateEverything(browser, 'second');
  // Each rates everything left for them (an earlier test's unanswered lease may hold one slot).
  expect(first).toBeGreaterThan(0);
  expect(second).toBeGreaterThan(0);

  await page.goto(`/solutions/${publishedId}`);
  await expect(page.getByRole('heading', { name: `Solution ${publishedId}` })).toBeVisible();
  await expect(page.getByText('Average 1.00')).toBeVisible();
  await expect(page.getByText('2 votes')).toBeVisible();
  await expect(page.getByText('good', { exact: true })).toBeVisible();
  await screenshot(page, 'solution');

  expect(await rateEverything(browser, 'third')).toBe(0);
});

test('the gallery lists solutions with previews and badges', async ({ page }) => {
  await page.goto('/');
  await page.getByLabel('Sort by').selectOption('rating');
  const link = page.locator(`a[href="/solutions/${publishedId}"]`);
  await expect(link).toBeVisible();
  await expect(link).toContainText('2 votes');
  await expect(link).toContainText('good');
  await screenshot(page, 'gallery');
});
