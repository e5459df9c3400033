/**
 * Undo and redo over immutable states: the past and future are the states
 * themselves (edits never change a state, they make a new one), so an undo
 * or redo is one array move whatever the skeleton's size.
 */
export interface History<T> {
  past: T[];
  present: T;
  future: T[];
  /** The gesture the present state came from: further steps of the same gesture replace it instead of adding a step. */
  gesture?: string | undefined;
}

/** Undo keeps at least this many steps (the oldest are dropped past it). */
export const HISTORY_LIMIT = 500;

export function startHistory<T>(present: T): History<T> {
  return { past: [], present, future: [] };
}

/**
 * Records `next` as the new present. With a `gesture` key equal to the
 * present's (a drag still moving), the present is replaced instead, so a
 * whole drag is one undo step. An unchanged state records nothing.
 */
export function record<T>(history: History<T>, next: T, gesture?: string): History<T> {
  if (next === history.present) return history;
  if (gesture !== undefined && gesture === history.gesture) return { ...history, present: next, future: [] };
  const past = history.past.length >= HISTORY_LIMIT ? history.past.slice(history.past.length - HISTORY_LIMIT + 1) : history.past.slice();
  past.push(history.present);
  return { past, present: next, future: [], gesture };
}

/** Ends a gesture: the next edit is a step of its own even with the same key. */
export function endGesture<T>(history: History<T>): History<T> {
  return history.gesture === undefined ? history : { ...history, gesture: undefined };
}

export const canUndo = <T>(h: History<T>): boolean => h.past.length > 0;
export const canRedo = <T>(h: History<T>): boolean => h.future.length > 0;

export function undo<T>(h: History<T>): History<T> {
  if (h.past.length === 0) return h;
  const past = h.past.slice(0, -1);
  return { past, present: h.past[h.past.length - 1]!, future: [h.present, ...h.future] };
}

export function redo<T>(h: History<T>): History<T> {
  if (h.future.length === 0) return h;
  const [present, ...future] = h.future;
  return { past: [...h.past, h.present], present: present!, future };
}
