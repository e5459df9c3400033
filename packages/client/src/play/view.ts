import type { BodyView } from '../clip/scene';
import type { PlayStatus } from './protocol';

/** N·s of impulse per metre of drag (world metres at the drawn scale). */
export const IMPULSE_PER_M = 50;
/** The largest push a drag gives (N·s): a hard shove, below the scenarios' bound. */
export const MAX_DRAG_IMPULSE = 120;
/** Drags shorter than this (m) are taps, not pushes. */
export const MIN_DRAG_M = 0.03;
/** A pointer this close to a body (m) still grabs it (a fingertip is wide). */
export const GRAB_MARGIN_M = 0.12;

/**
 * The body under a world point (m), the front one first (the reverse of
 * the paint order), else the nearest within GRAB_MARGIN_M; -1 for none.
 * `poses` holds x, y and the angle from spawn per body, as the worker sends them.
 */
export function bodyAt(bodies: readonly BodyView[], paintOrder: readonly number[], poses: Float32Array, x: number, y: number): number {
  let nearest = -1;
  let nearestGap = GRAB_MARGIN_M;
  for (let k = paintOrder.length - 1; k >= 0; k--) {
    const b = paintOrder[k]!;
    const body = bodies[b];
    if (!body) continue;
    const angle = body.spawnAngle + poses[b * 3 + 2]!;
    const dx = x - poses[b * 3]!;
    const dy = y - poses[b * 3 + 1]!;
    // Into the body's own frame.
    const c = Math.cos(angle);
    const s = Math.sin(angle);
    const lx = c * dx + s * dy;
    const ly = -s * dx + c * dy;
    const gap = Math.max(Math.abs(lx) - body.width / 2, Math.abs(ly) - body.height / 2);
    if (gap <= 0) return b;
    if (gap < nearestGap) {
      nearestGap = gap;
      nearest = b;
    }
  }
  return nearest;
}

/** The impulse (N·s) of a drag of (dx, dy) world metres: along it, IMPULSE_PER_M per metre, at most MAX_DRAG_IMPULSE; undefined for a tap. */
export function dragImpulse(dx: number, dy: number): { x: number; y: number } | undefined {
  const length = Math.hypot(dx, dy);
  if (!(length >= MIN_DRAG_M)) return undefined;
  const size = Math.min(MAX_DRAG_IMPULSE, length * IMPULSE_PER_M);
  return { x: (dx / length) * size, y: (dy / length) * size };
}

/** What happened, in words: the page's status line. */
export function statusText(status: PlayStatus): string {
  if (status.fellAt !== undefined) return `Fell after ${status.fellAt.toFixed(1)} s`;
  if (status.lastPush === 'pending') return 'Pushed: staying up?';
  if (status.lastPush === 'recovered') return 'Recovered';
  return status.step === 0 ? 'Starting' : 'Running: drag a body to push it';
}

/** "Pushes survived: 2 of 3". */
export function tallyText(status: PlayStatus): string {
  return `Pushes survived: ${status.survived} of ${status.pushes}`;
}
