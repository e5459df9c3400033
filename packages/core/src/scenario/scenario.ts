import { z } from 'zod';

/**
 * Scenarios: the situation an episode runs in, the ground under the
 * character and the pushes it gets. An ExperimentConfig may list several
 * (`scenarios`); each genome then runs one episode per scenario and its
 * fitness combines them (`fitness.acrossScenarios`: the mean, or the worst).
 * A config without `scenarios` runs on flat ground without pushes, exactly
 * as before scenarios existed.
 *
 * Units: metres, degrees for angles, seconds, newton-seconds for impulses.
 * Every terrain starts `start` metres ahead of the spawn point (x = 0) after
 * flat ground, and ends in flat ground at the height it reached.
 */
export const TERRAIN_KINDS = ['flat', 'slope', 'stairs', 'rough', 'gaps'] as const;
export type TerrainKind = (typeof TERRAIN_KINDS)[number];

export const SCENARIO_LIMITS = {
  maxScenarios: 8,
  maxPushes: 50,
  /** |impulse| per axis, N·s: the walker weighs about 30 kg, so 150 N·s is 5 m/s, a shove no gait survives. */
  maxImpulse: 150,
  maxStart: 50,
  maxLength: 200,
} as const;

/** Terrain starts at least this far ahead (m): the character spawns on flat ground, not inside a step. */
export const MIN_TERRAIN_START = 0.5;

const start = (fallback: number) =>
  z.number().min(MIN_TERRAIN_START).max(SCENARIO_LIMITS.maxStart).default(fallback).meta({ title: 'Starts at (m)', description: 'flat ground from the spawn point to here' });

const flatSchema = z.object({ kind: z.literal('flat') }).strict();

const slopeSchema = z
  .object({
    kind: z.literal('slope'),
    angle: z.number().min(-20).max(20).default(5).meta({ title: 'Angle (°)', description: 'positive climbs, negative descends' }),
    start: start(1),
    length: z.number().min(1).max(SCENARIO_LIMITS.maxLength).default(20).meta({ title: 'Length (m)', description: 'horizontal length of the incline; flat after it' }),
  })
  .strict();

const stairsSchema = z
  .object({
    kind: z.literal('stairs'),
    stepHeight: z.number().min(0.01).max(0.4).default(0.06).meta({ title: 'Step height (m)' }),
    stepDepth: z.number().min(0.1).max(3).default(0.5).meta({ title: 'Step depth (m)' }),
    count: z.int().min(1).max(200).default(10).meta({ title: 'Steps' }),
    direction: z.enum(['up', 'down']).default('up').meta({ title: 'Direction' }),
    start: start(1),
  })
  .strict();

const roughSchema = z
  .object({
    kind: z.literal('rough'),
    amplitude: z.number().min(0).max(0.3).default(0.04).meta({ title: 'Amplitude (m)', description: 'heights drawn uniformly in ±amplitude' }),
    wavelength: z.number().min(0.2).max(20).default(1).meta({ title: 'Wavelength (m)', description: 'a new height every half wavelength, straight between them' }),
    seed: z.int().min(0).max(0xffff_ffff).default(1).meta({ title: 'Seed', description: 'the heights come from this seed alone' }),
    start: start(1),
    length: z.number().min(1).max(SCENARIO_LIMITS.maxLength).default(30).meta({ title: 'Length (m)' }),
  })
  .strict();

const gapsSchema = z
  .object({
    kind: z.literal('gaps'),
    width: z.number().min(0.05).max(2).default(0.25).meta({ title: 'Gap width (m)' }),
    spacing: z.number().min(0.3).max(20).default(2).meta({ title: 'Ground between gaps (m)' }),
    count: z.int().min(1).max(100).default(5).meta({ title: 'Gaps' }),
    depth: z.number().min(0.1).max(5).default(1).meta({ title: 'Depth (m)' }),
    start: start(2),
  })
  .strict();

export const terrainSchema = z.discriminatedUnion('kind', [flatSchema, slopeSchema, stairsSchema, roughSchema, gapsSchema], {
  error: `terrain.kind must be one of ${TERRAIN_KINDS.join(', ')}`,
});
export type Terrain = z.output<typeof terrainSchema>;

/**
 * An { x, y } shape filled key by key, never as an object literal whose x
 * and y hold schemas: V8 shares one hidden class among all { x, y }
 * literals, planck's vectors included, and such a literal makes every
 * physics step several times slower (skeleton/spec.ts has the story).
 */
function xyShape<T extends z.ZodType>(make: () => T): Record<'x' | 'y', T> {
  const shape: Record<'x' | 'y', T> = Object.create(null);
  shape.x = make();
  shape.y = make();
  return shape;
}

const impulseSchema = z.object(xyShape(() => z.number().min(-SCENARIO_LIMITS.maxImpulse).max(SCENARIO_LIMITS.maxImpulse).default(0))).strict();

export const pushSchema = z
  .object({
    /** When (s from the episode's start); applied at the first physics step at or after it. */
    time: z.number().min(0).max(60),
    /** The body it strikes (a name of the skeleton's bodies), at its centre of mass. */
    body: z.string().min(1).max(64),
    /** N·s; +x is forward. */
    impulse: impulseSchema,
  })
  .strict();
export type Push = z.output<typeof pushSchema>;

export const randomPushesSchema = z
  .object({
    count: z.int().min(1).max(SCENARIO_LIMITS.maxPushes).default(3),
    seed: z.int().min(0).max(0xffff_ffff).default(1),
    /** Times drawn uniformly in [from, to] s. */
    from: z.number().min(0).max(60).default(1),
    to: z.number().min(0).max(60).default(8),
    /** Each impulse axis drawn uniformly in ±max (N·s). */
    /** Default ±30 N·s forward and back (about 1 m/s on the walker), none vertically. */
    maxImpulse: z
      .object(xyShape(() => z.number().min(0).max(SCENARIO_LIMITS.maxImpulse)))
      .strict()
      .default({ x: 30, y: 0 }),
    /** The body struck; default the skeleton's pelvis. */
    body: z.string().min(1).max(64).optional(),
  })
  .strict()
  .refine((r) => r.from <= r.to, { message: 'randomPushes.from must not be after randomPushes.to', path: ['from'] });

export const scenarioSchema = z
  .object({
    /** A label for the studio and the gallery, e.g. "stairs up". */
    name: z.string().trim().min(1).max(40).optional(),
    terrain: terrainSchema.prefault({ kind: 'flat' }),
    pushes: z.array(pushSchema).max(SCENARIO_LIMITS.maxPushes).default([]),
    /** A seeded schedule of pushes within bounds, added to `pushes`. */
    randomPushes: randomPushesSchema.optional(),
  })
  .strict();
export type Scenario = z.output<typeof scenarioSchema>;
export type ScenarioInput = z.input<typeof scenarioSchema>;

export const scenariosSchema = z.array(scenarioSchema).min(1).max(SCENARIO_LIMITS.maxScenarios);

/** How a genome's episodes combine into its fitness: their mean, or the worst of them. */
export const SCENARIO_COMBINES = ['mean', 'worst'] as const;
export type ScenarioCombine = (typeof SCENARIO_COMBINES)[number];

/** The scenario of a config without `scenarios`. */
export const FLAT_SCENARIO: Scenario = { terrain: { kind: 'flat' }, pushes: [] };

/** Whether a scenario is the plain world every config had before scenarios: flat, nothing pushes. */
export function isPlainScenario(scenario: Scenario): boolean {
  return scenario.terrain.kind === 'flat' && scenario.pushes.length === 0 && scenario.randomPushes === undefined;
}

/** A short label: the name, else the terrain and the pushes ("stairs up, 2 pushes"). */
export function scenarioLabel(scenario: Scenario): string {
  if (scenario.name !== undefined) return scenario.name;
  const { terrain } = scenario;
  const ground = terrain.kind === 'stairs' ? `stairs ${terrain.direction}` : terrain.kind === 'slope' ? `slope ${terrain.angle}°` : terrain.kind;
  const pushes = scenario.pushes.length + (scenario.randomPushes?.count ?? 0);
  return pushes === 0 ? ground : `${ground}, ${pushes} push${pushes === 1 ? '' : 'es'}`;
}
