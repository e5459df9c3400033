import { expect, test, type APIRequestContext, type Locator, type Page } from '@playwright/test';
import { longTasksSince, observeLongTasks, pageNow, screenshot } from '../support/app.js';
import { PHONE, touchDrag } from '../support/phone.js';

/**
 * /play/:id: a demo walker's controller running live in the page's worker,
 * pushed from behind by a mouse drag and by a finger.
 */

/** The seeded demo walker with the best fitness. */
async function demoWalker(request: APIRequestContext): Promise<number> {
  const response = await request.get('/api/solutions?sort=fitness&limit=100');
  expect(response.status()).toBe(200);
  const { items } = (await response.json()) as { items: { id: number; skeleton: string }[] };
  const walker = items.find((s) => s.skeleton === 'walker-v1');
  if (!walker) throw new Error('the server seeded no demo walker');
  return walker.id;
}

/** The canvas and where (page CSS px) the pelvis is drawn, once the run has taken `steps` steps. */
async function pelvisOnPage(page: Page, canvas: Locator, steps: number): Promise<{ x: number; y: number }> {
  await expect.poll(async () => Number(await canvas.getAttribute('data-step')), { timeout: 15_000 }).toBeGreaterThanOrEqual(steps);
  const [x, y] = ((await canvas.getAttribute('data-pelvis')) ?? '').split(' ').map(Number);
  const box = await canvas.boundingBox();
  if (!box || x === undefined || y === undefined) throw new Error('no pelvis drawn');
  return { x: box.x + x, y: box.y + y };
}

test('a mouse drag from behind pushes the walker: the arrow, then "Recovered" or "Fell after", and no long task', async ({ page, request }) => {
  const id = await demoWalker(request);
  await observeLongTasks(page);
  await page.goto(`/solutions/${id}`);
  await page.getByRole('button', { name: 'Play live' }).click();
  await expect(page).toHaveURL(new RegExp(`/play/${id}$`));
  const since = await pageNow(page);
  const canvas = page.getByRole('img', { name: /Live character of solution/ });
  const status = page.getByRole('status', { name: 'What happened' });
  await expect(status).toHaveText(/Running/, { timeout: 15_000 });

  const pelvis = await pelvisOnPage(page, canvas, 45);
  // Grab the torso a little behind its centre and drag forward (+x is to the right).
  await page.mouse.move(pelvis.x - 4, pelvis.y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(pelvis.x - 4 + i * 10, pelvis.y);
  await expect(canvas).toHaveAttribute('data-arrows', '1');
  await page.mouse.up();
  await expect(page.getByLabel('Last push')).toHaveText(/Pushed \w+ with \d+ N·s forward/);
  await expect(canvas).toHaveAttribute('data-arrows', '1');
  await screenshot(page, 'play-pushed');
  await expect(status).toHaveText(/Recovered|Fell after \d+\.\d s/, { timeout: 20_000 });
  await expect(page.getByLabel('Pushes survived')).toHaveText(/Pushes survived: [01] of 1/);

  // Its worker steps at 60 Hz of simulated time.
  const rate = Number(await canvas.getAttribute('data-steps-per-second'));
  expect(rate).toBeGreaterThanOrEqual(45);
  test.info().annotations.push({ type: 'steps per second', description: String(rate) });

  // A box, another ground, slow motion: the run goes on (a new run on the new ground).
  await page.getByRole('button', { name: 'Drop a box on it' }).click();
  await page.getByRole('button', { name: 'Slow motion' }).click();
  await expect(page.getByRole('button', { name: 'Slow motion' })).toHaveAttribute('aria-pressed', 'true');
  await page.getByLabel('Ground').selectOption('stairs');
  await expect(status).toHaveText(/Running|Starting/);
  await expect.poll(async () => Number(await canvas.getAttribute('data-step'))).toBeGreaterThan(10);

  const long = (await longTasksSince(page, since)).filter((t) => t.duration > 100);
  expect(long).toEqual([]);
});

test.describe('on a phone', () => {
  test.use({ ...PHONE, serviceWorkers: 'block' });

  test('a touch drag pushes the walker', async ({ page, request }) => {
    const id = await demoWalker(request);
    await observeLongTasks(page);
    await page.goto(`/play/${id}`);
    const since = await pageNow(page);
    const canvas = page.getByRole('img', { name: /Live character of solution/ });
    const status = page.getByRole('status', { name: 'What happened' });
    await expect(status).toHaveText(/Running/, { timeout: 15_000 });
    const pelvis = await pelvisOnPage(page, canvas, 45);
    await touchDrag(page, { x: pelvis.x - 3, y: pelvis.y }, { x: pelvis.x + 60, y: pelvis.y });
    await expect(page.getByLabel('Last push')).toHaveText(/Pushed \w+ with \d+ N·s forward/);
    await expect(status).toHaveText(/Recovered|Fell after \d+\.\d s/, { timeout: 20_000 });
    await screenshot(page, 'play-phone');
    expect((await longTasksSince(page, since)).filter((t) => t.duration > 100)).toEqual([]);
  });
});
