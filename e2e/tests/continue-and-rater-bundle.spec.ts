import { expect, test } from '@playwright/test';
import { screenshot } from '../support/app.js';

test('"Continue evolving from this" starts a run that contains the genome', async ({ page, request }) => {
  const list = await (await request.get('/api/solutions?skeleton=walker-v1&sort=fitness&limit=1')).json();
  const id = String(list.items[0].id);
  const genome = Buffer.from(await (await request.get(`/api/solutions/${id}/genome`)).body()).toString('base64');

  await page.goto(`/solutions/${id}`);
  await page.getByRole('button', { name: 'Continue evolving from this' }).click();
  await expect(page).toHaveURL(new RegExp(`/studio\\?from=${id}$`));
  await page.getByLabel('Generations').fill('1');
  await page.getByLabel('Population').fill('6');
  await page.getByRole('button', { name: 'Start' }).click();
  await expect(page.getByRole('status', { name: 'Run status' })).toContainText('finished', { timeout: 120_000 });
  const run = await page.evaluate(() => JSON.parse(localStorage.getItem('crowdanim.studio.run') ?? 'null'));
  const checkpoint = run?.checkpoint ?? run;
  expect(checkpoint.config.initialPopulation).toContain(genome);
});

test('the rating page loads no tfjs and no physics engine', async ({ page }) => {
  const scripts: { url: string; body: string }[] = [];
  page.on('response', async (response) => {
    if (response.request().resourceType() === 'script') scripts.push({ url: response.url(), body: await response.text() });
  });
  await page.goto('/rate');
  await expect(page.getByRole('heading', { name: 'Does this motion look natural and life-like?' })).toBeVisible();
  await page.waitForLoadState('networkidle');
  expect(scripts.length).toBeGreaterThan(0);
  for (const script of scripts) {
    expect(script.url).not.toMatch(/tfjs|tensorflow|planck/i);
    // String literals of the two libraries' code that survive minification, whatever the chunk is called.
    expect(script.body, script.url).not.toContain('tfjsflags');
    expect(script.body, script.url).not.toContain('deterministic trigonometry not installed');
  }
  await screenshot(page, 'rate-page');
});
