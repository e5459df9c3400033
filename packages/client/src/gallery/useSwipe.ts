import { useCallback, useRef, useState, type PointerEvent } from 'react';
import { swipeProgress, swipeVerdict, type PointerSample, type SwipeAxis, type SwipeVerdict } from './swipe';

/**
 * Pointer handlers for a swipe on an element (touch, pen or a mouse drag):
 * `progress` follows the drag (−1 No … 1 Yes) and `onSwipe` gets the
 * verdict when it ends. Vertical drags are left to the page (the element
 * needs `touch-action: pan-y`), which then cancels the pointer. On the y
 * axis (a pair stacked on a phone) the element needs `touch-action: none`.
 */
export function useSwipe(onSwipe: (verdict: SwipeVerdict) => void, enabled: boolean, axis: SwipeAxis = 'x') {
  const start = useRef<PointerSample & { id: number; width: number }>(null);
  const [progress, setProgress] = useState(0);
  // Read by the touchmove listener, which lives as long as the element.
  const axisRef = useRef(axis);
  axisRef.current = axis;

  const sample = (event: PointerEvent): PointerSample => ({ x: event.clientX, y: event.clientY, t: event.timeStamp });

  const onPointerDown = useCallback(
    (event: PointerEvent<HTMLElement>) => {
      if (!enabled || !event.isPrimary || event.button !== 0) return;
      // A press on a control inside the stage (the reduced-motion Play button) is the control's: capturing it would take its click.
      if (event.target instanceof Element && event.target.closest('button, a, input, select, textarea')) return;
      const box = event.currentTarget.getBoundingClientRect();
      start.current = { ...sample(event), id: event.pointerId, width: axis === 'x' ? box.width : box.height };
      event.currentTarget.setPointerCapture?.(event.pointerId);
    },
    [enabled, axis],
  );

  const onPointerMove = useCallback(
    (event: PointerEvent<HTMLElement>) => {
      const s = start.current;
      if (!s || s.id !== event.pointerId) return;
      setProgress(swipeProgress(s, sample(event), s.width, axis));
    },
    [axis],
  );

  const end = useCallback(
    (event: PointerEvent<HTMLElement>, cancelled: boolean) => {
      const s = start.current;
      if (!s || s.id !== event.pointerId) return;
      start.current = null;
      setProgress(0);
      if (cancelled || !enabled) return;
      const verdict = swipeVerdict(s, sample(event), s.width, axis);
      if (verdict) onSwipe(verdict);
    },
    [enabled, onSwipe, axis],
  );

  // A drag along the axis is the swipe's, not the page's: cancelling its touch moves keeps Chromium from starting a scroll and a
  // fling, and a tap that lands while a fling runs only stops the fling, so an Undo tapped right after a swipe was lost (on
  // the y axis too: `touch-action: none` stops the scroll, but without the cancel the gesture's fling still took the tap).
  const ref = useCallback((element: HTMLElement | null) => {
    if (!element) return;
    const onTouchMove = (event: TouchEvent) => {
      const s = start.current;
      // One finger only: a pinch stays the browser's.
      const touch = event.touches.length === 1 ? event.touches[0] : undefined;
      if (!s || !touch || !event.cancelable) return;
      const dx = Math.abs(touch.clientX - s.x);
      const dy = Math.abs(touch.clientY - s.y);
      if (axisRef.current === 'x' ? dx > dy : dy > dx) event.preventDefault();
    };
    element.addEventListener('touchmove', onTouchMove, { passive: false });
    return () => element.removeEventListener('touchmove', onTouchMove);
  }, []);

  return {
    progress,
    handlers: {
      ref,
      onPointerDown,
      onPointerMove,
      onPointerUp: (event: PointerEvent<HTMLElement>) => end(event, false),
      onPointerCancel: (event: PointerEvent<HTMLElement>) => end(event, true),
    },
  };
}
