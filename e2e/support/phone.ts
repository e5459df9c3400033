import type { Locator, Page, Response } from '@playwright/test';

/** The phone profile of the phone-first tests: a 390 × 844 touch screen. */
export const PHONE = { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true } as const;

/**
 * A finger drag across `target`, as real touch events (Chrome DevTools
 * Protocol Input.dispatchTouchEvent): the page sees touchstart/move/end and
 * the pointer events Chromium derives from them (pointerType "touch").
 * Right and left cross 60 % of its width; up and down 60 % of its height.
 */
export async function swipe(page: Page, target: Locator, direction: 'right' | 'left' | 'up' | 'down'): Promise<void> {
  const box = await target.boundingBox();
  if (!box) throw new Error('the swipe target is not on screen');
  const vertical = direction === 'up' || direction === 'down';
  const from = vertical
    ? { x: box.x + box.width / 2, y: box.y + box.height * (direction === 'up' ? 0.8 : 0.2) }
    : { x: box.x + box.width * (direction === 'right' ? 0.2 : 0.8), y: box.y + box.height / 2 };
  const delta = vertical ? { x: 0, y: (direction === 'up' ? -1 : 1) * box.height * 0.6 } : { x: (direction === 'right' ? 1 : -1) * box.width * 0.6, y: 0 };
  const cdp = await page.context().newCDPSession(page);
  try {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [from] });
    for (let i = 1; i <= 10; i++) {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + (delta.x * i) / 10, y: from.y + (delta.y * i) / 10 }] });
    }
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

/** A finger drag from one page point to another (CSS px), as real touch events in `steps` moves. */
export async function touchDrag(page: Page, from: { x: number; y: number }, to: { x: number; y: number }, steps = 10): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  try {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [from] });
    for (let i = 1; i <= steps; i++) {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + ((to.x - from.x) * i) / steps, y: from.y + ((to.y - from.y) * i) / steps }] });
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  } finally {
    await cdp.detach();
  }
}
