import type { SkeletonSpec } from '../skeleton/spec.js';

/**
 * The gait clock: the phase whose sin and cos observation `gait` feeds the
 * network. `fixed` (config versions 1 and 2): phase = 2π · clockHz · t.
 * `adaptive`: the network's last output u in [-1, 1] sets the clock's speed,
 * phase += 2π · clockHz · (1 + CLOCK_SPAN · u) · dt each step, from 0. A fixed
 * clock caps the speed of a gait locked to it at stride × clockHz; with an
 * adaptive one the search can lengthen the stride or quicken the cadence,
 * and the network can shift its phase on a footfall (phase resetting, as in
 * the CPG controllers of Aoi & Tsuchiya 2005).
 */
export const CLOCK_MODES = ['fixed', 'adaptive'] as const;
export type ClockMode = (typeof CLOCK_MODES)[number];

/** How far the adaptive clock's speed may move from clockHz, as a share of it (0.5: from half to one and a half times). */
export const CLOCK_SPAN = 0.5;

/** The network's outputs: one per joint, plus the clock's speed with an adaptive clock. */
export function controllerOutputs(spec: Pick<SkeletonSpec, 'joints'>, control: { clock?: ClockMode | undefined }): number {
  return spec.joints.length + (control.clock === 'adaptive' ? 1 : 0);
}

/** The adaptive clock's phase (rad) one physics step of `dt` seconds later, at speed output u (clamped to [-1, 1]). */
export function advanceClock(phase: number, clockHz: number, u: number, dt: number): number {
  const speed = u > 1 ? 1 : u < -1 ? -1 : u;
  return phase + 2 * Math.PI * clockHz * (1 + CLOCK_SPAN * speed) * dt;
}
