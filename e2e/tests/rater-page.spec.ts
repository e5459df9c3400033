import { expect, test } from '@playwright/test';
import { screenshot } from '../support/app.js';

/**
 * Participation: a rater flags a glitch, sees it on their own page, sets a
 * display name (a refused one is reported at the field), and the
 * leaderboards page shows both boards.
 */
test("a rater's page counts a glitch vote and keeps a display name; the leaderboards show both boards", async ({ page }) => {
  await page.goto('/rate');
  const glitch = page.getByRole('button', { name: 'Glitch: No, and flag a physics exploit' });
  await expect(glitch).toBeEnabled();
  await glitch.click();
  await expect(page.getByText('Your votes: 1')).toBeVisible();

  await page.getByRole('navigation', { name: 'Main' }).getByRole('link', { name: 'You' }).click();
  await expect(page.getByRole('heading', { name: 'Your ratings' })).toBeVisible();
  const figures = page.getByRole('definition');
  await expect(figures.nth(0)).toHaveText('1');
  await expect(page.getByText('Glitch flags')).toBeVisible();
  await expect(figures.nth(5)).toHaveText('1');

  const name = page.getByRole('textbox', { name: 'Display name' });
  await name.fill('<b>bold</b>');
  await page.getByRole('button', { name: 'Save name' }).click();
  await expect(page.getByRole('alert')).toContainText('invalid_request');
  await name.fill('E2E Rater');
  await page.getByRole('button', { name: 'Save name' }).click();
  await expect(page.getByRole('status')).toHaveText('Saved: you appear as “E2E Rater”.');
  await page.reload();
  await expect(page.getByRole('textbox', { name: 'Display name' })).toHaveValue('E2E Rater');
  await screenshot(page, 'rater-page');

  await page.getByRole('navigation', { name: 'Main' }).getByRole('link', { name: 'Leaderboards' }).click();
  await expect(page.getByRole('table', { name: 'Top contributors' })).toBeVisible();
  await expect(page.getByRole('table', { name: 'Top raters' })).toBeVisible();
  await screenshot(page, 'leaderboards');
});
