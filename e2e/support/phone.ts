import type { Locator, Page, Response } from '@playwright/test';

/** The phone profile of the phone-first tests: a 390 × 844 touch screen. */
export const PHONE = { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true } as const;

/**
 * A finger drag across `target`, as real touch events (Chrome DevTools
 * Protocol Input.dispatchTouchEvent): the page sees touchstart/move/end and
 * the pointer events Chromium derives from them (pointerType "touch").
 */
export async function swipe(page: Page, target: Locator, direction: 'right' | 'left'): Promise<void> {
  const box = await target.boundingBox();
  if (!box) throw new Error('the swipe target is not on screen');
  const y = box.y + box.height / 2;
  const from = box.x + box.width * (direction === 'right' ? 0.2 : 0.8);
  const dx = (direction === 'right' ? 1 : -1) * box.width * 0.6;
  const cdp = await page.context().newCDPSession(page);
  try {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from, y }] });
    for (let i = 1; i <= 10; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from + (dx * i) / 10, y }] });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  } finally {
    await cdp.detach();
  }
}

export const isTaskAnswer = (response: Response) => response.request().method() === 'POST' && new URL(response.url()).pathname === '/api/tasks';
export const isRatingRequest = (url: string) => /\/api\/tasks\/\d+\/rating$/.test(new URL(url).pathname);

/** This browser's rater token (the client keeps it in localStorage). */
export async function raterToken(page: Page): Promise<string> {
  const token = await page.evaluate(() => (JSON.parse(localStorage.getItem('crowdanim.rater') ?? 'null') as { token?: string } | null)?.token);
  if (!token) throw new Error('no rater in localStorage');
  return token;
}
