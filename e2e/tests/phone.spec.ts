import { expect, test, type APIRequestContext, type Page, type Response } from '@playwright/test';
import { screenshot } from '../support/app.js';
import { isRatingRequest, isTaskAnswer, PHONE, raterToken, swipe } from '../support/phone.js';

/**
 * The rating flow on a phone: a 390 × 844 touch screen, real touch events.
 * The service worker stays out of these tests (offline.spec.ts has it): the
 * offline vote below is the page's own queue.
 */
test.use({ ...PHONE, serviceWorkers: 'block' });

const QUESTION = 'Does this motion look natural and life-like?';
/** The rating page's undo time for a swiped vote (RatePage's UNDO_MS). */
const UNDO_MS = 4000;

async function openRatePage(page: Page): Promise<void> {
  await page.goto('/rate');
  await expect(page.getByRole('heading', { name: QUESTION })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Yes', exact: true })).toBeEnabled();
}

/** The votes the server counts for this browser's rater (GET /api/raters/me). */
async function serverVotes(page: Page, request: APIRequestContext): Promise<number> {
  const response = await request.get('/api/raters/me', { headers: { Authorization: `Bearer ${await raterToken(page)}` } });
  expect(response.status()).toBe(200);
  return ((await response.json()) as { votes: number }).votes;
}

test('swiping right votes Yes and swiping left votes No, each after its undo time', async ({ page, request }) => {
  const ratings: { value: number }[] = [];
  page.on('request', (r) => {
    if (r.method() === 'POST' && isRatingRequest(r.url())) ratings.push(r.postDataJSON() as { value: number });
  });
  await openRatePage(page);
  await expect(page.getByText('Swipe the animation right for Yes, left for No')).toBeVisible();
  const stage = page.getByRole('img', { name: 'Animation to rate' });

  const sent = page.waitForRequest((r) => r.method() === 'POST' && isRatingRequest(r.url()));
  await swipe(page, stage, 'right');
  await expect(page.getByRole('status').filter({ hasText: 'You answered Yes' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Undo' })).toBeVisible();
  await screenshot(page, 'phone-swiped-yes');
  expect((await sent).postDataJSON()).toEqual({ value: 1 });
  await expect(page.getByText('Your votes: 1')).toBeVisible();

  await expect(page.getByRole('button', { name: 'No', exact: true })).toBeEnabled();
  const sentNo = page.waitForRequest((r) => r.method() === 'POST' && isRatingRequest(r.url()));
  await swipe(page, stage, 'left');
  await expect(page.getByRole('status').filter({ hasText: 'You answered No' })).toBeVisible();
  expect((await sentNo).postDataJSON()).toEqual({ value: 0 });
  await expect(page.getByText('Your votes: 2')).toBeVisible();
  expect(ratings).toEqual([{ value: 1 }, { value: 0 }]);
  expect(await serverVotes(page, request)).toBe(2);
});

test('a swiped vote can be undone: nothing is sent, and the animation can be answered again', async ({ page, request }) => {
  await page.clock.install();
  const ratings: { value: number }[] = [];
  page.on('request', (r) => {
    if (r.method() === 'POST' && isRatingRequest(r.url())) ratings.push(r.postDataJSON() as { value: number });
  });
  await openRatePage(page);
  // The page's timers stand still from here (a loaded machine must not run out the undo time before the tap).
  await page.clock.pauseAt(Date.now() + 1000);
  const stage = page.getByRole('img', { name: 'Animation to rate' });
  await swipe(page, stage, 'right');
  await expect(page.getByRole('button', { name: 'Yes', exact: true })).toBeDisabled();
  await expect(page.getByRole('button', { name: 'Undo' })).toBeVisible();
  // Tapped at once: a fling left by the swipe would swallow this tap (the stage cancels its horizontal touch moves for that).
  await page.getByRole('button', { name: 'Undo' }).tap();
  await expect(page.getByRole('status').filter({ hasText: 'Vote undone' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveCount(0);
  // Past the undo time: had the undone vote's timer survived, it would fire now.
  await page.clock.runFor(UNDO_MS + 1000);
  expect(ratings).toEqual([]);
  await page.clock.resume();

  const next = page.waitForResponse(isTaskAnswer);
  await page.getByRole('button', { name: 'No', exact: true }).tap();
  await next;
  await expect(page.getByText('Your votes: 1')).toBeVisible();
  expect(ratings).toEqual([{ value: 0 }]);
  expect(await serverVotes(page, request)).toBe(1);
});

test('an upward drag on the animation scrolls the page and votes nothing', async ({ page }) => {
  // A short screen, so that the rating page scrolls.
  await page.setViewportSize({ width: 390, height: 480 });
  await openRatePage(page);
  expect(await page.evaluate(() => document.documentElement.scrollHeight - window.innerHeight)).toBeGreaterThan(50);
  await swipe(page, page.getByRole('img', { name: 'Animation to rate' }), 'up');
  await expect.poll(() => page.evaluate(() => window.scrollY)).toBeGreaterThan(20);
  await expect(page.getByRole('button', { name: 'Yes', exact: true })).toBeEnabled();
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveCount(0);
  await expect(page.getByText('Your votes: 0')).toBeVisible();
});

test('the navigation fits the phone: a menu reaches every page', async ({ page }) => {
  await page.goto('/');
  const nav = page.getByRole('navigation', { name: 'Main' });
  const menu = nav.getByRole('button', { name: 'Menu' });
  await expect(menu).toBeVisible();
  await expect(menu).toHaveAttribute('aria-expanded', 'false');
  await expect(nav.getByRole('link', { name: 'You' })).toBeHidden();
  const pages: [string, string, RegExp][] = [
    ['Rate', QUESTION, /\/rate$/],
    ['Studio', 'Studio', /\/studio$/],
    ['Leaderboards', 'Leaderboards', /\/leaderboards$/],
    ['You', 'Your ratings', /\/me$/],
    ['Gallery', 'Gallery', /\/$/],
  ];
  for (const [link, heading, url] of pages) {
    await menu.tap();
    await expect(menu).toHaveAttribute('aria-expanded', 'true');
    if (link === 'You') await screenshot(page, 'phone-menu');
    await nav.getByRole('link', { name: link, exact: true }).tap();
    await expect(page).toHaveURL(url);
    await expect(page.getByRole('heading', { level: 1, name: heading })).toBeVisible();
    // The menu closes on navigation, and nothing runs off the right edge.
    await expect(menu).toHaveAttribute('aria-expanded', 'false');
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
  }
});

test('the animation fills the phone width without a layout shift when the next one arrives', async ({ page }) => {
  await openRatePage(page);
  const canvas = page.getByRole('img', { name: 'Animation to rate' });
  const before = await canvas.boundingBox();
  expect(before!.width).toBeGreaterThan(340);
  // Taller than the desktop's 2:1 on an upright phone.
  expect(before!.height).toBeGreaterThan(before!.width / 2);
  const buttons = await page.getByRole('button', { name: 'Yes', exact: true }).boundingBox();
  const next = page.waitForResponse(isTaskAnswer);
  await page.getByRole('button', { name: 'Yes', exact: true }).tap();
  await next;
  await expect(page.getByText('Your votes: 1')).toBeVisible();
  await expect(page.getByRole('button', { name: 'Yes', exact: true })).toBeEnabled();
  expect(await canvas.boundingBox()).toEqual(before);
  expect(await page.getByRole('button', { name: 'Yes', exact: true }).boundingBox()).toEqual(buttons);
  // The motion's text summary is there for screen readers (the canvas's description).
  await expect(canvas).toHaveAccessibleDescription(/^In \d+\.\d s it (moves \d+\.\d m (forward|backward)|stays in place) and (stays upright|falls after \d+\.\d s)\.$/);
});

test('the next animation is fetched while the current one plays, and appears the moment a vote is sent', async ({ page }) => {
  const answered: string[] = [];
  page.on('response', (r) => answered.push(new URL(r.url()).pathname));
  // The page asks with pairs=1 too (it can show pairs; this server gives single tasks only).
  const isAhead = (r: Response) => r.request().method() === 'POST' && new URL(r.url()).pathname === '/api/tasks' && new URL(r.url()).searchParams.get('ahead') === '1';
  const aheadAnswer = page.waitForResponse(isAhead);
  await openRatePage(page);
  const ahead = (await (await aheadAnswer).json()) as { solutionId: number };
  await expect.poll(() => answered).toContain(`/api/solutions/${ahead.solutionId}/clip`);
  // From here the usual way to the next animation (a plain POST /api/tasks, then its clip) is cut off.
  const blocked: string[] = [];
  await page.route(
    (url) => (url.pathname === '/api/tasks' && !url.searchParams.has('ahead')) || url.pathname === `/api/solutions/${ahead.solutionId}/clip`,
    (route) => {
      blocked.push(route.request().url());
      return route.abort('internetdisconnected');
    },
  );
  const afterThat = page.waitForResponse(isAhead);
  await page.getByRole('button', { name: 'Yes', exact: true }).tap();
  await expect(page.getByText('Your votes: 1')).toBeVisible();
  await expect(page.getByRole('button', { name: 'Yes', exact: true })).toBeEnabled();
  await expect(page.getByRole('status')).toHaveText('');
  expect(blocked).toEqual([]);

  // The one after it is fetched in turn; leaving the page hands it back unseen, so its solution need not wait for the lease to expire.
  const { taskId } = (await (await afterThat).json()) as { taskId: number };
  const released = page.waitForResponse((r) => r.request().method() === 'POST' && new URL(r.url()).pathname === `/api/tasks/${taskId}/release`);
  await page.getByRole('navigation', { name: 'Main' }).getByRole('button', { name: 'Menu' }).tap();
  await page.getByRole('link', { name: 'Gallery', exact: true }).tap();
  expect((await released).status()).toBe(204);
});

test('a vote cast offline is kept and sent once when the network returns', async ({ page, context, request }) => {
  let ratingResponses = 0;
  page.on('response', (r) => {
    if (r.request().method() === 'POST' && isRatingRequest(r.url())) ratingResponses++;
  });
  await openRatePage(page);
  await context.setOffline(true);
  await page.getByRole('button', { name: 'Yes', exact: true }).tap();
  await expect(page.getByRole('status').filter({ hasText: 'No connection: your vote is saved on this device' })).toBeVisible();
  await expect(page.getByText('(1 waiting for the network)')).toBeVisible();
  await expect(page.getByText('Your votes: 0')).toBeVisible();
  await screenshot(page, 'phone-offline-vote');

  await context.setOffline(false);
  await expect(page.getByText('Your votes: 1')).toBeVisible();
  await expect(page.getByText('waiting for the network')).toHaveCount(0);
  await expect(page.getByRole('button', { name: 'Yes', exact: true })).toBeEnabled();
  expect(await serverVotes(page, request)).toBe(1);
  expect(ratingResponses).toBe(1);
  expect(await page.evaluate(() => localStorage.getItem('crowdanim.voteQueue'))).toBeNull();
});

test('the leaderboards fit the phone with rows in both boards', async ({ page }) => {
  const body = {
    contributors: [{ rank: 1, name: 'anonymous 356404', anonymous: true, you: false, solutions: 1, rated: 1, good: 1, bestScore: 0.2065 }],
    raters: [1, 2].map((rank) => ({ rank, name: `anonymous ${rank}9dfba`, anonymous: true, you: false, usefulVotes: 1, votes: 1 })),
  };
  await page.route((url) => url.pathname === '/api/leaderboards', (route) => route.fulfill({ status: 200, contentType: 'application/json', body: JSON.stringify(body) }));
  await page.goto('/leaderboards');
  await expect(page.getByRole('table', { name: 'Top contributors' }).getByText('anonymous 356404')).toBeVisible();
  expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
});
