import { expect, test, type Locator, type Page } from '@playwright/test';
import { screenshot } from '../support/app.js';
import { shownSolution } from '../support/rating.js';

/**
 * Scenarios end to end: in the studio a stairs scenario (its defaults) with
 * its preview, a short run whose best is shown per scenario, publishing
 * (the server re-simulates with the scenario and accepts), then the stairs
 * drawn by the solution page, the gallery and the rating page.
 *
 * How a test sees what a canvas drew: every clip canvas carries
 * `data-terrain` (the clip's terrain, "flat" without a world),
 * `data-ground-pieces` (the pieces the clip carries), `data-ground-drawn`
 * (the pieces the current frame drew) and `data-world-view` ("originX
 * originY scale": world (x, y) is at CSS pixel (originX + x * scale,
 * originY - y * scale)). The attributes say what the renderer meant to
 * draw; the pixels are checked too: the inside of a step, above the flat
 * ground's level, must be ground-coloured, and the air above that step sky.
 */

// The default stairs (core's schema): ten steps 0.06 m high and 0.5 m deep from 1 m.
const STAIRS = { start: 1, depth: 0.5, height: 0.06, count: 10, pieces: 11 };
const GROUND = [217, 207, 189]; // #d9cfbd
const SKY = [238, 244, 250]; // #eef4fa

/**
 * Reads, in one go (so no frame is drawn in between), the canvas's world
 * view and the colours at the middle of a step at least a metre from the
 * pelvis (the camera centres the pelvis): inside the step just below its
 * top, and 0.15 m above it.
 */
async function stepPixels(canvas: Locator) {
  return canvas.evaluate((element, stairs) => {
    const c = element as HTMLCanvasElement;
    const [originX, originY, scale] = (c.dataset.worldView ?? '').split(' ').map(Number) as [number, number, number];
    const box = c.getBoundingClientRect();
    const ratio = c.width / box.width;
    const pelvisX = (box.width / 2 - originX) / scale;
    const ctx = c.getContext('2d')!;
    const at = (x: number, y: number) => {
      const px = Math.round((originX + x * scale) * ratio);
      const py = Math.round((originY - y * scale) * ratio);
      if (px < 0 || py < 0 || px >= c.width || py >= c.height) return null;
      return [...ctx.getImageData(px, py, 1, 1).data.slice(0, 3)];
    };
    for (let i = 1; i <= stairs.count; i++) {
      const middle = stairs.start + (i - 0.5) * stairs.depth;
      const top = i * stairs.height;
      if (Math.abs(middle - pelvisX) < 1) continue;
      const inside = at(middle, top - stairs.height / 2);
      const above = at(middle, top + 0.15);
      if (inside && above) return { step: i, pelvisX, inside, above };
    }
    return { step: 0, pelvisX, inside: null, above: null };
  }, STAIRS);
}

const near = (colour: number[] | null, target: number[]) => colour !== null && colour.every((v, i) => Math.abs(v - target[i]!) <= 3);

/** The canvas shows the stairs: by its attributes, and by its pixels. */
async function expectStairsDrawn(canvas: Locator): Promise<void> {
  await expect(canvas).toHaveAttribute('data-terrain', 'stairs');
  await expect(canvas).toHaveAttribute('data-ground-pieces', String(STAIRS.pieces));
  await expect.poll(async () => Number(await canvas.getAttribute('data-ground-drawn'))).toBeGreaterThanOrEqual(2);
  await expect
    .poll(async () => {
      const sample = await stepPixels(canvas);
      return near(sample.inside, GROUND) && near(sample.above, SKY) ? 'step drawn' : JSON.stringify(sample);
    })
    .toBe('step drawn');
}


test('a stairs scenario: previewed, evolved, shown per scenario, published, and drawn on the solution, gallery and rating pages', async ({ page, browser }) => {
  test.setTimeout(240_000);
  await page.goto('/studio');
  await expect(page.getByText('Config version 3')).toBeVisible();
  await page.getByLabel('Population').fill('8');
  await page.getByLabel('Generations').fill('3');
  await page.getByLabel('Episode seconds').fill('3');

  // A stairs scenario at its defaults, previewed before any run.
  const scenarios = page.getByRole('group', { name: 'Scenarios' });
  await scenarios.getByRole('button', { name: 'Add scenario' }).click();
  const scenario = page.getByRole('group', { name: 'Scenario 1' });
  await scenario.getByLabel('Terrain', { exact: true }).selectOption('stairs');
  await expect(scenario.getByLabel('Step height (m)')).toHaveValue('0.06');
  const preview = page.getByRole('img', { name: 'Terrain preview of scenario 1' });
  await expect(preview).toHaveAttribute('data-terrain', 'stairs');
  await expect(preview).toHaveAttribute('data-ground-pieces', String(STAIRS.pieces));
  await expect(page.getByLabel('Across scenarios')).toHaveValue('mean');
  await screenshot(page, 'scenarios-studio-form');

  await page.getByRole('button', { name: 'Start' }).click();
  const status = page.getByRole('status', { name: 'Run status' });
  await expect(status).toContainText('Generation 3 of 3 — finished', { timeout: 120_000 });
  const perScenario = page.getByRole('list', { name: 'Per-scenario fitness' });
  await expect(perScenario.getByRole('listitem')).toHaveCount(1);
  await expect(perScenario).toHaveText(/^stairs up: fitness -?\d+\.\d{3}, -?\d+\.\d m(, fell after \d+(\.\d+)? s)?$/);
  // The studio's replay of the best draws the stairs too.
  await expectStairsDrawn(page.getByRole('img', { name: 'Best animation' }));
  await screenshot(page, 'scenarios-studio-run');

  // The server re-simulates the upload with its scenario (core's episode) and accepts it.
  await page.getByRole('button', { name: 'Publish best' }).click();
  const outcome = page.getByRole('status', { name: 'Publish result' });
  await expect(outcome).toContainText(/Published as solution \d+/);
  const id = Number(/Published as solution (\d+)/.exec((await outcome.textContent()) ?? '')![1]);

  await page.getByRole('link', { name: `solution ${id}`, exact: true }).click();
  await expect(page.getByRole('heading', { name: `Solution ${id}` })).toBeVisible();
  await expectStairsDrawn(page.getByRole('img', { name: `Animation of solution ${id}` }));
  await screenshot(page, 'scenarios-solution');

  await page.goto('/');
  await page.getByLabel('Sort by').selectOption('recent');
  const card = page.locator(`a[href="/solutions/${id}"]`);
  await expect(card.locator('canvas')).toHaveAttribute('data-terrain', 'stairs');

  // The rating page, as another rater (the uploader is never given its own solution): the server
  // assigns tasks by its own policy, so this rater answers No to others until ours comes up.
  const context = await browser.newContext();
  const rater = await context.newPage();
  await rateUntil(rater, id);
  await context.close();
});

/** Rates on /rate until solution `id` is the task, checks the stairs are drawn, and answers Yes. */
async function rateUntil(page: Page, id: number): Promise<void> {
  await page.goto('/rate');
  const canvas = page.getByRole('img', { name: 'Animation to rate' });
  for (let votes = 0; votes < 40; votes++) {
    const solutionId = await shownSolution(page);
    expect(solutionId, `the server ran out of tasks before solution ${id} came up`).not.toBeNull();
    if (solutionId === id) {
      await expectStairsDrawn(canvas);
      await screenshot(page, 'scenarios-rate');
      await page.getByRole('button', { name: 'Yes', exact: true }).click();
      await expect(page.getByText(`Your votes: ${votes + 1}`)).toBeVisible();
      return;
    }
    await page.getByRole('button', { name: 'No', exact: true }).click();
    await expect(page.getByText(`Your votes: ${votes + 1}`)).toBeVisible();
  }
  throw new Error(`solution ${id} did not come up in 40 tasks`);
}
