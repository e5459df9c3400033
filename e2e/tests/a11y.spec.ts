import { expect, test, type Page } from '@playwright/test';
import { seriousViolations } from '../support/axe.js';
import { PHONE } from '../support/phone.js';

/**
 * axe-core on every page of the app, on a desktop and on a phone: no
 * serious or critical violation. Each page is checked once its content is
 * there (a loading page would pass trivially).
 */
interface Target {
  name: string;
  path: (solutionId: number) => string;
  ready: (page: Page) => Promise<void>;
}

const TARGETS: Target[] = [
  { name: 'gallery', path: () => '/', ready: (page) => expect(page.getByRole('list', { name: 'Solutions' }).getByRole('link').first()).toBeVisible() },
  { name: 'rating', path: () => '/rate', ready: (page) => expect(page.getByRole('button', { name: 'Yes', exact: true })).toBeEnabled() },
  { name: 'solution', path: (id) => `/solutions/${id}`, ready: (page) => expect(page.getByRole('table', { name: 'Fitness terms' })).toBeVisible() },
  { name: 'rater', path: () => '/me', ready: (page) => expect(page.getByRole('textbox', { name: 'Display name' })).toBeVisible() },
  { name: 'leaderboards', path: () => '/leaderboards', ready: (page) => expect(page.getByRole('table', { name: 'Top raters' })).toBeVisible() },
  { name: 'studio', path: () => '/studio', ready: (page) => expect(page.getByRole('button', { name: 'Start' })).toBeEnabled() },
  {
    name: 'skeleton editor',
    path: () => '/studio',
    ready: async (page) => {
      await page.getByLabel('Skeleton', { exact: true }).selectOption('custom');
      await page.getByRole('button', { name: 'Open the skeleton editor' }).click();
      const editor = page.getByRole('dialog', { name: 'Skeleton editor' });
      await editor.getByLabel('Start from').selectOption('quadruped-v1');
      await editor.getByRole('button', { name: 'Open', exact: true }).click();
      await editor.getByRole('button', { name: 'front_thigh_left', exact: true }).click();
      await expect(editor.getByRole('group', { name: 'Body front_thigh_left' })).toBeVisible();
    },
  },
];

for (const [profile, options] of [
  ['desktop', { viewport: { width: 1280, height: 800 } }],
  ['phone', PHONE],
] as const) {
  test.describe(profile, () => {
    test.use({ ...options, serviceWorkers: 'block' });

    for (const target of TARGETS) {
      test(`the ${target.name} page has no serious or critical axe violations`, async ({ page, request }) => {
        const list = (await (await request.get('/api/solutions?limit=1')).json()) as { items: { id: number }[] };
        const id = list.items[0]!.id;
        await page.goto(target.path(id));
        await target.ready(page);
        expect(await seriousViolations(page)).toEqual([]);
      });
    }

    test('the rating page with the menu open (where there is one) has no serious or critical axe violations', async ({ page }) => {
      await page.goto('/rate');
      await expect(page.getByRole('button', { name: 'Yes', exact: true })).toBeEnabled();
      const menu = page.getByRole('button', { name: 'Menu' });
      if (await menu.isVisible()) await menu.click();
      expect(await seriousViolations(page)).toEqual([]);
    });
  });
}

test.describe('reduced motion', () => {
  test.use({ reducedMotion: 'reduce', serviceWorkers: 'block' });

  test('the rating player starts paused, says what the motion does, and plays on request', async ({ page }) => {
    await page.goto('/rate');
    await expect(page.getByRole('button', { name: 'Yes', exact: true })).toBeEnabled();
    const canvas = page.getByRole('img', { name: 'Animation to rate' });
    await expect(canvas).toHaveAccessibleDescription(/^In \d+\.\d s it /);
    const play = page.getByRole('button', { name: 'Play', exact: true });
    await expect(play).toBeVisible();
    // Paused: two animation frames later it still shows the first frame.
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    await expect(canvas).toHaveAttribute('data-frame', '0');
    await play.click();
    await expect(page.getByRole('button', { name: 'Pause', exact: true })).toBeVisible();
    await expect(canvas).not.toHaveAttribute('data-frame', '0');
    // The keyboard still votes (focus on the page, not in a field).
    await page.keyboard.press('n');
    await expect(page.getByText('Your votes: 1')).toBeVisible();
  });
});
