/** Fixed simulation settings; part of what a skeleton id's motion means. */
export const PHYSICS = {
  /** s, 60 Hz. */
  timeStep: 1 / 60,
  velocityIterations: 8,
  positionIterations: 3,
  /**
   * No time-of-impact sub-stepping: limbs move far less than their own
   * thickness per step and the ground is 1 m thick, so tunnelling cannot
   * happen, and continuous collision cost most of the step time.
   */
  continuousPhysics: false,
  /** m/s². */
  gravity: -9.81,
  /** The ground's top is y = 0 from x = groundStart to groundEnd (m). */
  groundStart: -50,
  groundEnd: 2000,
  groundThickness: 1,
  groundFriction: 1,
} as const;
