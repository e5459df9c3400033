/**
 * The rating page's swipe gesture, as pure functions of pointer samples so
 * the rules are tested without a touch screen: right is Yes, left is No.
 *
 * A swipe counts when the finger travelled far enough sideways (a third of
 * the stage, at most 120 px) or flicked (40 px at 0.6 px/ms or faster), and
 * mostly sideways: a drag steeper than about 34° is a scroll, and the page
 * scrolls instead (the stage has `touch-action: pan-y`).
 *
 * A pair task stacked on an upright phone swipes along y instead (toward
 * the top or the bottom clip; its stage has `touch-action: none`): the same
 * rules with the axes swapped, 'yes' then meaning down, 'no' up.
 */
export interface PointerSample {
  x: number;
  y: number;
  /** ms (event.timeStamp). */
  t: number;
}

/** 'yes': toward +x (right), or +y (down) on the y axis; 'no': the other way. */
export type SwipeVerdict = 'yes' | 'no';

export type SwipeAxis = 'x' | 'y';

export const FLICK_MIN_PX = 40;
export const FLICK_PX_PER_MS = 0.6;
export const MAX_DISTANCE_PX = 120;
/** |dx| must be this many times |dy|. */
export const HORIZONTAL_RATIO = 1.5;

/** How far (px) a drag must go to count without a flick, for a stage `width` px wide (tall, on the y axis). */
export const swipeDistance = (width: number): number => Math.min(MAX_DISTANCE_PX, Math.max(FLICK_MIN_PX, width / 3));

/** The drag along the axis and across it. */
const travel = (start: PointerSample, end: PointerSample, axis: SwipeAxis): [number, number] =>
  axis === 'x' ? [end.x - start.x, end.y - start.y] : [end.y - start.y, end.x - start.x];

const isSideways = (dx: number, dy: number): boolean => Math.abs(dx) > HORIZONTAL_RATIO * Math.abs(dy);

/** The drag's progress towards a vote, −1 (No) … 1 (Yes), 0 while it is not along the axis: the hint's feedback. */
export function swipeProgress(start: PointerSample, now: PointerSample, width: number, axis: SwipeAxis = 'x'): number {
  const [dx, dy] = travel(start, now, axis);
  if (!isSideways(dx, dy)) return 0;
  return Math.max(-1, Math.min(1, dx / swipeDistance(width)));
}

/** The vote a finished drag casts, or null (too short, too slow, or a scroll). */
export function swipeVerdict(start: PointerSample, end: PointerSample, width: number, axis: SwipeAxis = 'x'): SwipeVerdict | null {
  const [dx, dy] = travel(start, end, axis);
  if (!isSideways(dx, dy)) return null;
  const distance = Math.abs(dx);
  const speed = distance / Math.max(1, end.t - start.t);
  const far = distance >= swipeDistance(width);
  const flick = distance >= FLICK_MIN_PX && speed >= FLICK_PX_PER_MS;
  if (!far && !flick) return null;
  return dx > 0 ? 'yes' : 'no';
}
