import { PHYSICS } from '../physics/constants.js';
import { createRng } from '../rng/factory.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import type { Push, Scenario } from './scenario.js';

/** A push as an episode applies it: at a physics step, to a body by index. */
export interface ScheduledPush {
  /** The step before which it is applied: round(time / dt). */
  step: number;
  time: number;
  body: number;
  bodyName: string;
  x: number;
  y: number;
}

/**
 * Every push of a scenario, its explicit ones and its seeded random ones
 * (drawn from randomPushes.seed alone, so the schedule is part of the
 * config), sorted by step (ties keep the listed order). Throws when a push
 * names a body the skeleton lacks; the config's validation reports that first.
 */
export function schedulePushes(scenario: Scenario, spec: SkeletonSpec): ScheduledPush[] {
  const all: Push[] = [...scenario.pushes];
  const random = scenario.randomPushes;
  if (random) {
    const rng = createRng('seeded', random.seed);
    const body = random.body ?? spec.pelvis;
    for (let i = 0; i < random.count; i++) {
      const time = random.from + (random.to - random.from) * rng.next();
      const x = random.maxImpulse.x * (2 * rng.next() - 1);
      const y = random.maxImpulse.y * (2 * rng.next() - 1);
      all.push({ time, body, impulse: { x, y } });
    }
  }
  const scheduled = all.map((push) => {
    const body = spec.bodies.findIndex((b) => b.name === push.body);
    if (body < 0) throw new Error(`a push names body "${push.body}", which skeleton ${spec.id} does not have`);
    return { step: Math.round(push.time / PHYSICS.timeStep), time: push.time, body, bodyName: push.body, x: push.impulse.x, y: push.impulse.y };
  });
  return scheduled.map((push, order) => ({ push, order })).sort((a, b) => a.push.step - b.push.step || a.order - b.order).map(({ push }) => push);
}
