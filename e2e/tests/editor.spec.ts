import { expect, test, type Locator, type Page } from '@playwright/test';
import { screenshot } from '../support/app.js';
import { PHONE, swipe } from '../support/phone.js';

/**
 * The skeleton editor, as a person uses it: a quadruped drawn from an empty
 * canvas with the mouse only (bodies, joints, a mirrored pair of legs,
 * limits by dragging), undone and redone, a check's error at its body, a
 * drop test, a short search, published and found in the gallery.
 */
test.describe.configure({ mode: 'serial' });

type World = { x: number; y: number };

/** Page coordinates of a world point (m) on the editor's canvas (its camera is in data attributes). */
async function at(canvas: Locator, p: World): Promise<{ x: number; y: number }> {
  const box = (await canvas.boundingBox())!;
  const scale = Number(await canvas.getAttribute('data-scale'));
  const [ox, oy] = (await canvas.getAttribute('data-origin'))!.split(',').map(Number) as [number, number];
  return { x: box.x + ox + p.x * scale, y: box.y + oy - p.y * scale };
}

async function drag(page: Page, canvas: Locator, from: World, to: World): Promise<void> {
  const a = await at(canvas, from);
  const b = await at(canvas, to);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  for (let i = 1; i <= 6; i++) await page.mouse.move(a.x + ((b.x - a.x) * i) / 6, a.y + ((b.y - a.y) * i) / 6);
  await page.mouse.up();
}

async function click(page: Page, canvas: Locator, p: World): Promise<void> {
  const a = await at(canvas, p);
  await page.mouse.click(a.x, a.y);
}

async function openEditor(page: Page): Promise<{ editor: Locator; canvas: Locator }> {
  await page.goto('/studio');
  await page.getByLabel('Skeleton', { exact: true }).selectOption('custom');
  await page.getByRole('button', { name: 'Open the skeleton editor' }).click();
  const editor = page.getByRole('dialog', { name: 'Skeleton editor' });
  const canvas = editor.getByRole('img', { name: /^Skeleton drawing/ });
  await expect(canvas).toBeVisible();
  return { editor, canvas };
}

const bodiesListed = (editor: Locator) => editor.getByRole('region', { name: 'Bodies and joints' }).getByRole('listitem');

let publishedId = '';

test('a quadruped drawn from an empty canvas with the mouse, checked, dropped, evolved and published', async ({ page }) => {
  const { editor, canvas } = await openEditor(page);
  await editor.getByLabel('Start from').selectOption({ label: 'Empty canvas' });
  await editor.getByRole('button', { name: 'Open', exact: true }).click();
  await expect(canvas).toHaveAttribute('aria-label', /Empty: no bodies yet/);
  const tool = (name: string) => editor.getByRole('radio', { name, exact: true }).click();

  // The trunk, then two legs of thigh and shin.
  await tool('Box');
  await drag(page, canvas, { x: -0.4, y: 0.75 }, { x: 0.4, y: 0.55 });
  await tool('Capsule');
  for (const x of [0.3, -0.3]) {
    await drag(page, canvas, { x: x - 0.05, y: 0.6 }, { x: x + 0.05, y: 0.3 });
    await drag(page, canvas, { x: x - 0.05, y: 0.3 }, { x: x + 0.05, y: 0 });
  }
  await expect(canvas).toHaveAttribute('aria-label', /5 bodies/);

  // Joints: trunk to thigh at the hip, thigh to shin at the knee.
  await tool('Joint');
  for (const x of [0.3, -0.3]) {
    await drag(page, canvas, { x, y: 0.7 }, { x, y: 0.58 });
    await drag(page, canvas, { x, y: 0.4 }, { x, y: 0.3 });
  }
  await expect(canvas).toHaveAttribute('aria-label', /4 joints/);
  // A joint dropped where the two bodies do not meet is refused, with the reason.
  await drag(page, canvas, { x: 0.3, y: 0.15 }, { x: -0.3, y: 0.15 });
  await expect(editor.getByRole('status', { name: 'Editor message' })).toContainText(/already hangs|must lie on both/);

  // The other side of each leg, mirrored and linked.
  await tool('Select');
  for (const x of [0.3, -0.3]) {
    await click(page, canvas, { x, y: 0.45 });
    await editor.getByRole('button', { name: 'Add the other side' }).click();
  }
  await expect(canvas).toHaveAttribute('aria-label', /9 bodies/);
  await expect(canvas).toHaveAttribute('aria-label', /8 joints/);
  await expect(bodiesListed(editor).filter({ hasText: 'capsule_1_right' })).toHaveCount(1);

  // The front hip's upper limit, by dragging its handle from 1 rad to 30°.
  await click(page, canvas, { x: 0.3, y: 0.58 });
  const upper = editor.getByLabel('Upper limit (rad)');
  await expect(upper).toHaveValue('1');
  const anchor = { x: 0.3, y: 0.58 };
  const jointField = editor.getByLabel('Anchor y (m)');
  anchor.y = Number(await jointField.inputValue());
  const centre = await at(canvas, anchor);
  const handle = { x: centre.x + Math.sin(1) * 46, y: centre.y + Math.cos(1) * 46 };
  const target = { x: centre.x + Math.sin(Math.PI / 6) * 46, y: centre.y + Math.cos(Math.PI / 6) * 46 };
  await page.mouse.move(handle.x, handle.y);
  await page.mouse.down();
  for (let i = 1; i <= 5; i++) await page.mouse.move(handle.x + ((target.x - handle.x) * i) / 5, handle.y + ((target.y - handle.y) * i) / 5);
  await page.mouse.up();
  await expect(upper).toHaveValue('0.5236');

  // Feet, fall height and the ground, from the suggestions.
  await editor.getByRole('button', { name: /^Use the lowest bodies/ }).click();
  await editor.getByRole('button', { name: /^Suggest a fall height/ }).click();
  await editor.getByRole('button', { name: 'Stand on the ground' }).click();
  const checks = editor.getByRole('status', { name: 'Skeleton checks' });
  await expect(checks).toContainText('valid, 9 bodies and 8 joints');

  // A stray box fails a check, shown at the box; undo removes it, redo brings it back.
  await tool('Box');
  await drag(page, canvas, { x: 0.8, y: 1.4 }, { x: 1.0, y: 1.2 });
  await expect(checks).toContainText('1 problem to fix');
  await expect(editor.getByRole('list', { name: 'Problems with box_2' })).toContainText('not connected to the pelvis');
  await expect(editor.getByRole('button', { name: 'Try it' })).toBeDisabled();
  await editor.getByRole('button', { name: 'Undo' }).click();
  await expect(checks).toContainText('valid, 9 bodies');
  await page.keyboard.press('Control+Shift+Z');
  await expect(checks).toContainText('1 problem');
  await page.keyboard.press('Control+Z');
  await expect(checks).toContainText('valid, 9 bodies');
  await screenshot(page, 'editor-quadruped');

  // The drop test: motors hold the pose, then it goes limp.
  await editor.getByRole('button', { name: 'Try it' }).click();
  await expect(editor.getByRole('status', { name: 'Drop test result' })).toContainText(/^(Stands|Falls)/);

  // Its name in the gallery, then back to the studio.
  await editor.getByLabel('Description (its name in the gallery)').fill('Quadruped drawn in the editor');
  const id = editor.getByRole('textbox', { name: 'Id', exact: true });
  await id.fill('drawn_quadruped-v1');
  await id.blur();
  await expect(checks).toContainText('drawn_quadruped-v1: valid');
  await editor.getByRole('button', { name: 'Done' }).click();
  await expect(editor).toHaveCount(0);

  // The work survives a reload.
  await page.reload();
  await page.getByRole('button', { name: 'Open the skeleton editor' }).click();
  await expect(page.getByRole('status', { name: 'Skeleton checks' })).toContainText('drawn_quadruped-v1: valid, 9 bodies and 8 joints');
  await page.getByRole('button', { name: 'Done' }).click();

  // A short search, then publish.
  await page.getByLabel('Population').fill('8');
  await page.getByLabel('Generations').fill('2');
  await page.getByLabel('Episode seconds').fill('3');
  await page.getByLabel('Starts').fill('1').catch(() => undefined);
  await page.getByRole('button', { name: 'Start' }).click();
  await expect(page.getByRole('status', { name: 'Run status' })).toContainText('finished', { timeout: 120_000 });
  await page.getByRole('button', { name: 'Publish best' }).click();
  const outcome = page.getByRole('status', { name: 'Publish result' });
  await expect(outcome).toContainText(/Published as solution \S+/);
  publishedId = /Published as solution (\S+)/.exec((await outcome.textContent()) ?? '')![1]!;
});

test('the published character is drawn and named on its page and in the gallery', async ({ page }) => {
  expect(publishedId).not.toBe('');
  await page.goto(`/solutions/${publishedId}`);
  await expect(page.getByText('Quadruped drawn in the editor').first()).toBeVisible();
  await expect(page.getByText('drawn_quadruped-v1').first()).toBeVisible();

  // "Use this character": the studio opens with it as the custom skeleton.
  await page.getByRole('button', { name: 'Use this character' }).click();
  await expect(page.getByRole('status', { name: 'Studio message' })).toContainText(`Using the character of solution ${publishedId} (Quadruped drawn in the editor)`);
  await page.getByRole('button', { name: 'Open the skeleton editor' }).click();
  await expect(page.getByRole('status', { name: 'Skeleton checks' })).toContainText('drawn_quadruped-v1: valid, 9 bodies and 8 joints');
  await page.goto('/');
  const card = page.locator(`a[href="/solutions/${publishedId}"]`);
  await expect(card).toContainText('Quadruped drawn in the editor');
  await expect(card.locator('canvas')).toBeVisible();

  // On the rating page: the server is asked for a task, and this one is given (the rest is the real server's).
  await page.route((url) => url.pathname === '/api/tasks', async (route) => {
    if (route.request().method() !== 'POST') return route.fallback();
    await route.fulfill({ status: 201, contentType: 'application/json', body: JSON.stringify({ taskId: 999_999, solutionId: Number(publishedId), expiresAt: new Date(Date.now() + 600_000).toISOString() }) });
  });
  await page.goto('/rate');
  await expect(page.locator(`[data-solution-id="${publishedId}"]`)).toBeVisible();
  await expect(page.getByLabel('Character')).toHaveText('Quadruped drawn in the editor');
  await screenshot(page, 'editor-quadruped-rate');
});

test.describe('on a phone', () => {
  test.use({ ...PHONE, serviceWorkers: 'block' });

  test('the editor opens, pans and tries a template', async ({ page }) => {
    const { editor, canvas } = await openEditor(page);
    const before = await canvas.getAttribute('data-origin');
    await swipe(page, canvas, 'left');
    await expect.poll(() => canvas.getAttribute('data-origin')).not.toBe(before);
    await editor.getByLabel('Start from').selectOption('quadruped-v1');
    await editor.getByRole('button', { name: 'Open', exact: true }).click();
    await expect(editor.getByRole('status', { name: 'Skeleton checks' })).toContainText('quadruped-v1: valid');
    await editor.getByRole('button', { name: 'Try it' }).click();
    await expect(editor.getByRole('status', { name: 'Drop test result' })).toContainText(/^Stands with its motors holding the pose/);
    await screenshot(page, 'editor-phone');
  });
});
