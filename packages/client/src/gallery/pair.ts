import { useSyncExternalStore } from 'react';
import type { PairChoice } from '../api/types';

/** The pair task's question (its heading). */
export const PAIR_QUESTION = 'Which of these two looks more natural?';

/**
 * When the pair's clips are stacked, one above the other: an upright phone
 * (or any viewport at most as wide as tall). The same media query as the
 * rule in styles.css that stacks them, so the labels, keys and swipe axis
 * always follow what is on screen.
 */
export const STACKED_QUERY = '(max-aspect-ratio: 1 / 1)';

function stackedList(): MediaQueryList | undefined {
  return typeof window.matchMedia === 'function' ? window.matchMedia(STACKED_QUERY) : undefined;
}

const subscribe = (onChange: () => void): (() => void) => {
  const list = stackedList();
  list?.addEventListener('change', onChange);
  return () => list?.removeEventListener('change', onChange);
};

/** Whether the pair is stacked now (follows a phone's rotation). */
export const useStacked = (): boolean => useSyncExternalStore(subscribe, () => stackedList()?.matches ?? false);

/**
 * The sides as the rater sees them. The API's `left` is the clip shown
 * first: on the left side by side, on top when stacked, so the buttons,
 * the canvases' names and the keys say "Top" and "Bottom" there, while the
 * vote sent is still `left` or `right` (the task's solution ids keep their
 * meaning whatever the screen).
 */
export interface PairLayout {
  stacked: boolean;
  left: string;
  right: string;
  /** aria-keyshortcuts of the left, right and can't-tell buttons. */
  keys: Record<PairChoice, string>;
}

/** C ("can't tell") in both layouts; the sides' keys follow the layout: ← L and → R side by side, ↑ T and ↓ B stacked. */
export const pairLayout = (stacked: boolean): PairLayout =>
  stacked
    ? { stacked, left: 'Top', right: 'Bottom', keys: { left: 'ArrowUp T', right: 'ArrowDown B', tie: 'C' } }
    : { stacked, left: 'Left', right: 'Right', keys: { left: 'ArrowLeft L', right: 'ArrowRight R', tie: 'C' } };

/** The choice a key (KeyboardEvent.key) makes on a pair task in this layout, or null (not one of its keys). */
export function pairKeyChoice(key: string, layout: PairLayout): PairChoice | null {
  const k = key.length === 1 ? key.toUpperCase() : key;
  for (const choice of ['left', 'right', 'tie'] as const) if (layout.keys[choice].split(' ').includes(k)) return choice;
  return null;
}

/** A choice as the rater saw it ("Top", "Left", "Can't tell"). */
export const choiceWord = (choice: PairChoice, layout: PairLayout): string => (choice === 'tie' ? "Can't tell" : layout[choice]);
