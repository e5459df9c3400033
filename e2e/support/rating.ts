import { expect, type Page } from '@playwright/test';

/**
 * The solution the rating page shows once it can be answered (the stage's
 * data-solution-id), or null when it says nothing is left. The page fetches
 * the next task ahead while the current one plays, so the task answers on
 * the network do not tell which one is on screen.
 */
export async function shownSolution(page: Page): Promise<number | null> {
  const nothingLeft = page.getByText('Nothing left to rate');
  const votable = page.getByRole('button', { name: 'Yes', exact: true }).and(page.locator(':enabled'));
  await expect(nothingLeft.or(votable)).toBeVisible();
  if (await nothingLeft.isVisible()) return null;
  const id = Number(await page.locator('.rate-stage').getAttribute('data-solution-id'));
  expect(Number.isInteger(id) && id > 0, 'the rating stage names its solution').toBe(true);
  return id;
}
