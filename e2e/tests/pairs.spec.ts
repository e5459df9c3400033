import { decodeClip } from '@crowdanim/core/clip';
import { expect, test, type APIRequestContext, type Browser, type Locator, type Page, type Request, type Response } from '@playwright/test';
import { screenshot } from '../support/app.js';
import { seriousViolations } from '../support/axe.js';
import { isRatingRequest, PHONE, swipe } from '../support/phone.js';
import { PAIRS_URL } from '../support/servers.js';

/**
 * Pair tasks (issue #28): "which of these two looks more natural?", against
 * the server whose every task is a pair (CROWDANIM_PAIR_SHARE=1,
 * playwright.config.ts). Side by side on a desktop, stacked on a phone; by
 * key, by button and by swipe; a swipe undone; and the comparison figures
 * the votes change, read back through the API and on the solution page.
 */
test.use({ baseURL: PAIRS_URL, serviceWorkers: 'block' });

const PAIR_QUESTION = 'Which of these two looks more natural?';
/** RatePage's UNDO_MS. */
const UNDO_MS = 4000;

interface Comparison {
  score: number;
  sd: number;
  wins: number;
  losses: number;
  ties: number;
}
interface Pair {
  left: number;
  right: number;
}

/** The pair on the stage once it can be answered (the stage names both solutions then). */
async function shownPair(page: Page, leftButton: string): Promise<Pair> {
  await expect(page.getByRole('button', { name: leftButton, exact: true })).toBeEnabled();
  const stage = page.locator('.rate-stage');
  const left = Number(await stage.getAttribute('data-left-solution-id'));
  const right = Number(await stage.getAttribute('data-right-solution-id'));
  expect(Number.isInteger(left) && Number.isInteger(right) && left !== right, 'the stage names two solutions').toBe(true);
  return { left, right };
}

/** A solution's comparison figures as the API has them (null before its first pair vote). */
async function comparisonOf(request: APIRequestContext, id: number): Promise<Comparison | null> {
  const response = await request.get(`/api/solutions/${id}`);
  expect(response.status()).toBe(200);
  return ((await response.json()) as { comparison: Comparison | null }).comparison;
}

const NONE: Comparison = { score: 0, sd: 0, wins: 0, losses: 0, ties: 0 };

/** Waits for the background fit to show `delta` more wins / losses / ties than `before`; gives the new figures. */
async function comparisonAfter(request: APIRequestContext, id: number, before: Comparison | null, delta: Partial<Comparison>): Promise<Comparison> {
  const base = before ?? NONE;
  const want = { wins: base.wins + (delta.wins ?? 0), losses: base.losses + (delta.losses ?? 0), ties: base.ties + (delta.ties ?? 0) };
  await expect.poll(async () => {
    const now = await comparisonOf(request, id);
    return now && { wins: now.wins, losses: now.losses, ties: now.ties };
  }).toEqual(want);
  return (await comparisonOf(request, id))!;
}

const ratingBody = (r: Request) => r.postDataJSON() as { choice?: string; value?: number };
const nextRating = (page: Page) => page.waitForRequest((r) => r.method() === 'POST' && isRatingRequest(r.url()));

/**
 * Both canvases' frames at each of `count` animation frames, read in the
 * page inside requestAnimationFrame callbacks: the players draw both in one
 * callback of the page's shared ticker, so each read sees one instant.
 */
const framesOver = (page: Page, names: [string, string], count: number) =>
  page.evaluate(
    ([labels, n]) =>
      new Promise<number[][]>((resolve) => {
        const samples: number[][] = [];
        const read = () => labels.map((label) => Number(document.querySelector<HTMLCanvasElement>(`canvas[aria-label="${label}"]`)?.dataset.frame));
        const step = () => {
          samples.push(read());
          if (samples.length < n) requestAnimationFrame(step);
          else resolve(samples);
        };
        requestAnimationFrame(step);
      }),
    [names, count] as const,
  );

/** The clips' frame counts (and their fps, which must agree for frames to compare). */
async function clipLengths(request: APIRequestContext, pair: Pair): Promise<[number, number]> {
  const clips = await Promise.all([pair.left, pair.right].map(async (id) => decodeClip(new Uint8Array(await (await request.get(`/api/solutions/${id}/clip`)).body()))));
  expect(clips[0]!.fps).toBe(clips[1]!.fps);
  return [clips[0]!.frames.length, clips[1]!.frames.length];
}

/** The two clips play on one clock: at every sample the same instant (a shorter clip holding its last frame), and moving. */
async function expectInSync(page: Page, request: APIRequestContext, pair: Pair, names: [string, string]): Promise<void> {
  const [nLeft, nRight] = await clipLengths(request, pair);
  // 40 animation frames: about two thirds of a second at 60 Hz, some 20 clip frames.
  const samples = await framesOver(page, names, 40);
  for (const [left, right] of samples) {
    expect(Math.min(left!, nRight - 1), `frames ${left} and ${right} of clips of ${nLeft} and ${nRight} frames`).toBe(Math.min(right!, nLeft - 1));
  }
  expect(new Set(samples.map(([left]) => left)).size, 'the clips play').toBeGreaterThan(5);
}

async function boxes(locators: Locator[]) {
  return Promise.all(locators.map((l) => l.boundingBox()));
}

const isAhead = (r: Response) => r.request().method() === 'POST' && new URL(r.url()).pathname === '/api/tasks' && new URL(r.url()).searchParams.get('ahead') === '1';

test('on a desktop the pair plays side by side in sync, is answered by key and by button, and the comparisons change', async ({ page, request }) => {
  const aheadAnswer = page.waitForResponse(isAhead);
  await page.goto('/rate');
  await expect(page.getByRole('heading', { name: PAIR_QUESTION })).toBeVisible();
  const pair = await shownPair(page, 'Left');
  const left = page.getByRole('img', { name: 'Left animation' });
  const right = page.getByRole('img', { name: 'Right animation' });
  await expect(left).toHaveAccessibleDescription(/^In \d+\.\d s it /);
  await expect(right).toHaveAccessibleDescription(/^In \d+\.\d s it /);
  await expect(page.getByRole('img', { name: 'Animation to rate' })).toHaveCount(0);
  const [l, r] = await boxes([left, right]);
  // Side by side: the same row, the left one first, each a good size.
  expect(l!.x + l!.width).toBeLessThanOrEqual(r!.x);
  expect(Math.abs(l!.y - r!.y)).toBeLessThan(1);
  expect(l!.width).toBeGreaterThan(400);
  await expectInSync(page, request, pair, ['Left animation', 'Right animation']);
  await expect(page.getByRole('button', { name: 'Left', exact: true })).toHaveAttribute('aria-keyshortcuts', 'ArrowLeft L');
  await screenshot(page, 'pair-desktop');
  expect(await seriousViolations(page)).toEqual([]);

  // The task after this one was fetched ahead: a pair too, with pairs=1 in the request.
  const ahead = (await (await aheadAnswer).json()) as Pair & { kind?: string };
  expect(ahead.kind).toBe('pair');
  expect((await aheadAnswer).url()).toContain('pairs=1');

  // By key: ← picks the left clip.
  const before = { left: await comparisonOf(request, pair.left), right: await comparisonOf(request, pair.right) };
  const byKey = nextRating(page);
  const keyAnswer = page.waitForResponse((resp) => resp.request().method() === 'POST' && isRatingRequest(resp.url()));
  await page.keyboard.press('ArrowLeft');
  expect(ratingBody(await byKey)).toEqual({ choice: 'left' });
  const tallies = (await (await keyAnswer).json()) as { kind: string; left: { solutionId: number; wins: number }; right: { solutionId: number; losses: number } };
  expect(tallies.kind).toBe('pair');
  expect([tallies.left.solutionId, tallies.right.solutionId]).toEqual([pair.left, pair.right]);
  expect(tallies.left.wins).toBe((before.left?.wins ?? 0) + 1);
  expect(tallies.right.losses).toBe((before.right?.losses ?? 0) + 1);
  await expect(page.getByText('Your votes: 1')).toBeVisible();

  // The next pair is the one fetched ahead, on the same boxes (no layout shift), buttons included.
  const buttonsBefore = await boxes([page.getByRole('button', { name: 'Left', exact: true }), page.getByRole('button', { name: 'Right', exact: true })]);
  const second = await shownPair(page, 'Left');
  expect(second).toEqual({ left: ahead.left, right: ahead.right });
  expect(await boxes([left, right])).toEqual([l, r]);
  expect(await boxes([page.getByRole('button', { name: 'Left', exact: true }), page.getByRole('button', { name: 'Right', exact: true })])).toEqual(buttonsBefore);

  // The background fit moves the winner up and the loser down.
  const winner = await comparisonAfter(request, pair.left, before.left, { wins: 1 });
  const loser = await comparisonAfter(request, pair.right, before.right, { losses: 1 });
  expect(winner.score).toBeGreaterThan(before.left?.score ?? 0);
  expect(loser.score).toBeLessThan(before.right?.score ?? 0);

  // By button: "Can't tell" is a tie, then Right.
  const secondBefore = await comparisonOf(request, second.left);
  const tie = nextRating(page);
  await page.getByRole('button', { name: "Can't tell" }).click();
  expect(ratingBody(await tie)).toEqual({ choice: 'tie' });
  await expect(page.getByText('Your votes: 2')).toBeVisible();
  await comparisonAfter(request, second.left, secondBefore, { ties: 1 });
  await shownPair(page, 'Left');
  const byButton = nextRating(page);
  await page.getByRole('button', { name: 'Right', exact: true }).click();
  expect(ratingBody(await byButton)).toEqual({ choice: 'right' });
  await expect(page.getByText('Your votes: 3')).toBeVisible();

  // Leaving the page hands the task fetched ahead of the fourth pair back.
  await shownPair(page, 'Left');
  const { taskId } = (await (await page.waitForResponse(isAhead)).json()) as { taskId: number };
  const released = page.waitForResponse((resp) => resp.request().method() === 'POST' && new URL(resp.url()).pathname === `/api/tasks/${taskId}/release`);
  await page.getByRole('navigation', { name: 'Main' }).getByRole('link', { name: 'Gallery' }).click();
  expect((await released).status()).toBe(204);

  // The solution page shows the winner's score and tally; the gallery sorts by it.
  await page.goto(`/solutions/${pair.left}`);
  const fact = page.locator('dt', { hasText: 'Pair comparisons' }).locator('xpath=following-sibling::dd[1]');
  // Later pairs may have compared it again: its figures are the API's at least as of its first win.
  await expect(fact).toContainText(/^Score [+-]?\d+\.\d\d ± \d+\.\d\d \(\d+ wins?, \d+ loss(es)?, \d+ ties?\)/);
  const wins = Number(/\((\d+) win/.exec((await fact.textContent()) ?? '')?.[1]);
  expect(wins).toBeGreaterThanOrEqual(winner.wins);
  await page.goto('/');
  await page.getByRole('combobox', { name: 'Sort by' }).selectOption({ label: 'compared' });
  await expect(page).toHaveURL(/\?sort=comparison$/);
  await expect(page.getByRole('list', { name: 'Solutions' }).getByRole('link').first()).toContainText('compared');
});

async function phonePage(browser: Browser): Promise<Page> {
  const context = await browser.newContext({ ...PHONE, baseURL: PAIRS_URL, serviceWorkers: 'block' });
  return context.newPage();
}

test('on a phone the pair is stacked: Top and Bottom, a swipe toward the more natural one, undoable', async ({ browser, request }) => {
  const page = await phonePage(browser);
  await page.clock.install();
  const sent: unknown[] = [];
  page.on('request', (r) => {
    if (r.method() === 'POST' && isRatingRequest(r.url())) sent.push(r.postDataJSON());
  });
  await page.goto('/rate');
  await expect(page.getByRole('heading', { name: PAIR_QUESTION })).toBeVisible();
  const pair = await shownPair(page, 'Top');
  const top = page.getByRole('img', { name: 'Top animation' });
  const bottom = page.getByRole('img', { name: 'Bottom animation' });
  const [t, b] = await boxes([top, bottom]);
  // Stacked, each the phone's width.
  expect(t!.y + t!.height).toBeLessThanOrEqual(b!.y);
  expect(Math.abs(t!.x - b!.x)).toBeLessThan(1);
  expect(t!.width).toBeGreaterThan(340);
  // Both clips and the three answers fit the screen: nothing to scroll to before answering.
  for (const name of ['Top', "Can't tell", 'Bottom']) {
    const box = (await page.getByRole('button', { name, exact: true }).boundingBox())!;
    expect(box.y + box.height, `${name} is on screen`).toBeLessThanOrEqual(PHONE.viewport.height);
  }
  await expect(page.getByText('Swipe toward the more natural one (up or down)')).toBeVisible();
  await screenshot(page, 'pair-phone');
  expect(await seriousViolations(page)).toEqual([]);

  // A swipe down (toward the bottom clip), undone: nothing is sent.
  await page.clock.pauseAt(Date.now() + 1000);
  const stage = page.locator('.rate-stage');
  await swipe(page, stage, 'down');
  await expect(page.getByRole('status').filter({ hasText: 'You answered Bottom.' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Top', exact: true })).toBeDisabled();
  await page.getByRole('button', { name: 'Undo' }).tap();
  await expect(page.getByRole('status').filter({ hasText: 'Vote undone' })).toBeVisible();
  await page.clock.runFor(UNDO_MS + 1000);
  expect(sent).toEqual([]);
  await page.clock.resume();

  // A swipe up picks the top clip (the API's left), sent when the undo time is over.
  const before = await comparisonOf(request, pair.left);
  const swiped = nextRating(page);
  await swipe(page, stage, 'up');
  await expect(page.getByRole('status').filter({ hasText: 'You answered Top.' })).toBeVisible();
  expect(ratingBody(await swiped)).toEqual({ choice: 'left' });
  await expect(page.getByText('Your votes: 1')).toBeVisible();
  await comparisonAfter(request, pair.left, before, { wins: 1 });

  // By button on the phone: Bottom is the API's right.
  const next = await shownPair(page, 'Top');
  const nextBefore = await comparisonOf(request, next.right);
  const tapped = nextRating(page);
  await page.getByRole('button', { name: 'Bottom', exact: true }).tap();
  expect(ratingBody(await tapped)).toEqual({ choice: 'right' });
  await expect(page.getByText('Your votes: 2')).toBeVisible();
  await comparisonAfter(request, next.right, nextBefore, { wins: 1 });
  expect(sent).toEqual([{ choice: 'left' }, { choice: 'right' }]);
  await page.context().close();
});
