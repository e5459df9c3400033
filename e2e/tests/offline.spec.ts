import { expect, test, type Page } from '@playwright/test';
import { screenshot } from '../support/app.js';
import { isRatingRequest, PHONE, raterToken } from '../support/phone.js';

/**
 * The installable gallery: its web app manifest, and the service worker
 * (Workbox, precached shell) that loads the app with no network; a vote
 * cast offline survives a reload and is sent once when the network returns.
 * Service workers are allowed here (Playwright's default), on a phone.
 */
test.use({ ...PHONE, serviceWorkers: 'allow' });

const QUESTION = 'Does this motion look natural and life-like?';

/** Waits until the service worker controls the page (it claims its clients once activated). */
async function controlled(page: Page): Promise<void> {
  await page.evaluate(() => navigator.serviceWorker.ready.then(() => undefined));
  await page.waitForFunction(() => navigator.serviceWorker.controller !== null);
}

test('the gallery has a web app manifest with installable icons', async ({ page }) => {
  await page.goto('/');
  const href = await page.locator('link[rel="manifest"]').getAttribute('href');
  expect(href).toBeTruthy();
  const response = await page.request.get(new URL(href!, page.url()).href);
  expect(response.status()).toBe(200);
  const manifest = (await response.json()) as { name: string; short_name: string; start_url: string; display: string; icons: { src: string; sizes: string; type: string }[] };
  expect(manifest.short_name).toBe('crowdanim');
  expect(manifest.display).toBe('standalone');
  expect(manifest.start_url).toBe('/rate');
  for (const size of ['192x192', '512x512']) {
    const icon = manifest.icons.find((i) => i.sizes === size && i.type === 'image/png');
    expect(icon, size).toBeDefined();
    const image = await page.request.get(new URL(icon!.src, page.url()).href);
    expect(image.status()).toBe(200);
    expect(image.headers()['content-type']).toBe('image/png');
  }
});

test('with no network, the shell loads from the service worker and says it is offline', async ({ page, context }) => {
  await page.goto('/');
  await controlled(page);
  await context.setOffline(true);
  await page.goto('/rate');
  await expect(page.getByRole('heading', { name: QUESTION })).toBeVisible();
  await expect(page.getByRole('status').filter({ hasText: 'No connection: the next animation loads when the network is back.' })).toBeVisible();
  await page.goto('/leaderboards');
  await expect(page.getByRole('heading', { level: 1, name: 'Leaderboards' })).toBeVisible();
  await screenshot(page, 'offline-shell');

  await context.setOffline(false);
  await page.goto('/rate');
  await expect(page.getByRole('button', { name: 'Yes', exact: true })).toBeEnabled();
});

test('a vote cast offline survives a reload and is sent once when the network returns', async ({ page, context, request }) => {
  const ratings: number[] = [];
  page.on('response', (r) => {
    if (r.request().method() === 'POST' && isRatingRequest(r.url())) ratings.push(r.status());
  });
  await page.goto('/rate');
  await controlled(page);
  await expect(page.getByRole('button', { name: 'Yes', exact: true })).toBeEnabled();
  await context.setOffline(true);
  await page.getByRole('button', { name: 'No', exact: true }).tap();
  await expect(page.getByText('(1 waiting for the network)')).toBeVisible();

  // The tab is reloaded while offline: the service worker serves the page, the queue is still there.
  await page.reload();
  await expect(page.getByRole('heading', { name: QUESTION })).toBeVisible();
  await expect(page.getByText('(1 waiting for the network)')).toBeVisible();
  await expect(page.getByRole('status').filter({ hasText: 'your vote is saved on this device' })).toBeVisible();

  await context.setOffline(false);
  await expect(page.getByText('Your votes: 1')).toBeVisible();
  await expect(page.getByRole('button', { name: 'Yes', exact: true })).toBeEnabled();
  const me = await request.get('/api/raters/me', { headers: { Authorization: `Bearer ${await raterToken(page)}` } });
  expect(((await me.json()) as { votes: number }).votes).toBe(1);
  // Exactly one vote on the server; the page may have sent it twice when an answer was lost as the network
  // dropped (the resend then gets 409 task_used, which the queue counts as already counted), never more than once stored.
  expect(ratings.length).toBeGreaterThan(0);
  expect(ratings.filter((status) => status === 201).length).toBeLessThanOrEqual(1);
  expect(ratings.every((status) => status === 201 || status === 409)).toBe(true);
});
