// Entry point @crowdanim/core/runtime: one evolved character in a web
// game's own planck world, stepped each frame by its controller. No tfjs;
// planck, zod (the config's validation) and core's controller kernel.
import type { Body, World } from 'planck';
import { parseExperimentConfig, resolveExperiment, type ResolvedExperiment } from './config/experiment.js';
import { base64ToBytes, bytesToGenome, type Genome } from './controller/genome.js';
import { CharacterDriver } from './episode/live.js';
import { PHYSICS } from './physics/constants.js';
import { CharacterWorld } from './physics/world.js';

export { LiveEpisode, CharacterDriver, replaySession, LIVE_LIMITS, BOX_DENSITY } from './episode/live.js';
export type { LiveEvent, LiveOptions, LiveSession, LiveStatus } from './episode/live.js';
export { CharacterWorld } from './physics/world.js';
/**
 * The planck.js the characters are built with (patched for deterministic
 * trigonometry): a game makes its World, ground and props from this one, so
 * that they share one engine with the character.
 */
export * as planck from 'planck';
export type { CharacterPlacement } from './physics/world.js';

/**
 * The settings the controllers were evolved with. A host world that steps
 * otherwise still runs, but the character no longer moves as in its clip
 * (and usually falls): step it at 1/60 s with these iterations.
 */
export const RUNTIME_DEFAULTS = {
  /** s per world step (60 Hz). */
  timeStep: PHYSICS.timeStep,
  velocityIterations: PHYSICS.velocityIterations,
  positionIterations: PHYSICS.positionIterations,
  /** m/s², y up. */
  gravity: PHYSICS.gravity,
} as const;

/** A genome as the server hands it out (GET /api/solutions/:id/genome: little-endian float32 bytes), as base64, or decoded. */
export type GenomeSource = Uint8Array | ArrayBuffer | Float32Array | string;

export interface CharacterOptions {
  /** The solution's ExperimentConfig, as GET /api/solutions/:id answers it in `config` (validated here; a bad one throws ConfigError naming the field). */
  config: unknown;
  /** The solution's genome; its length must match the config's network. */
  genome: GenomeSource;
  /**
   * The planck World to put the character in; the character adds its bodies
   * and joints, never ground. Default: a world of its own (gravity
   * RUNTIME_DEFAULTS.gravity) with flat ground at y = 0, the one it was
   * evolved on.
   */
  world?: World;
  /**
   * Where the skeleton's origin goes in `world` (m): its feet spawn standing
   * on y = position.y. Default { x: 0, y: 0 }. Without `world` the character
   * spawns at the origin of its own.
   */
  position?: { x: number; y: number };
  /**
   * The height (m) of the host world's ground under x: the controller sees
   * its heights above it. Default: position.y everywhere (flat ground).
   * Ignored without `world`.
   */
  groundHeight?: (x: number) => number;
}

/** One body's pose: planck's world position of the body's origin (m) and its world angle (rad, counter-clockwise). */
export interface BodyPose {
  name: string;
  x: number;
  y: number;
  angle: number;
}

/** An evolved character in a planck world, driven by its controller. */
export interface Character {
  /** The world it lives in (the host's, or its own). */
  readonly world: World;
  /** Its planck bodies, in the skeleton's order, and their names. */
  readonly bodies: readonly Body[];
  readonly bodyNames: readonly string[];
  /** The body the controller balances (the skeleton's pelvis). */
  readonly pelvis: Body;
  /** World steps the controller has acted on since create (or reset of the clock). */
  readonly steps: number;
  /**
   * Sets the joints' torques or motors for the next world step; call it
   * once before each world.step(RUNTIME_DEFAULTS.timeStep, …) of a host world.
   */
  control(): void;
  /** control() and one step of the world (1/60 s, the default iterations): for a world only this character steps. */
  step(): void;
  /** An impulse (N·s, world axes, +x forward) at a body's centre of mass; the body by name or index. */
  push(body: string | number, impulse: { x: number; y: number }): void;
  /** Every body's pose now, in the skeleton's order. */
  pose(): BodyPose[];
  /** Whether the pelvis is at least the skeleton's pelvisMinHeight above the ground under it (it has not fallen). */
  standing(): boolean;
}

function toGenome(source: GenomeSource): Genome {
  if (typeof source === 'string') return bytesToGenome(base64ToBytes(source));
  if (source instanceof Float32Array) return Float32Array.from(source);
  return bytesToGenome(source instanceof Uint8Array ? source : new Uint8Array(source));
}

/**
 * Puts one evolved character into a planck world. Example:
 *
 *   const character = createCharacter({ config, genome, world, position: { x: 3, y: 0 } });
 *   // each frame (at 60 Hz):
 *   character.control();
 *   world.step(RUNTIME_DEFAULTS.timeStep, RUNTIME_DEFAULTS.velocityIterations, RUNTIME_DEFAULTS.positionIterations);
 *   for (const { name, x, y, angle } of character.pose()) draw(name, x, y, angle);
 */
export function createCharacter(options: CharacterOptions): Character {
  const experiment: ResolvedExperiment = resolveExperiment(parseExperimentConfig(options.config));
  const driver = new CharacterDriver(experiment, toGenome(options.genome));
  const position = options.position ?? { x: 0, y: 0 };
  const charWorld = options.world
    ? new CharacterWorld(experiment.skeleton, undefined, { world: options.world, offset: position, groundHeight: options.groundHeight })
    : new CharacterWorld(experiment.skeleton);
  const names = experiment.skeleton.bodies.map((b) => b.name);
  let steps = 0;
  const character: Character = {
    world: charWorld.world,
    bodies: charWorld.bodies,
    bodyNames: names,
    pelvis: charWorld.bodies[charWorld.pelvisIndex]!,
    get steps() {
      return steps;
    },
    control() {
      driver.act(charWorld, steps++);
    },
    step() {
      character.control();
      charWorld.step();
    },
    push(body, impulse) {
      const index = typeof body === 'number' ? body : names.indexOf(body);
      if (index < 0 || index >= names.length || !Number.isInteger(index)) throw new RangeError(`the character has no body ${JSON.stringify(body)} (it has ${names.join(', ')})`);
      charWorld.push(index, impulse.x, impulse.y);
    },
    pose() {
      return charWorld.bodies.map((body, i) => {
        const p = body.getPosition();
        return { name: names[i]!, x: p.x, y: p.y, angle: body.getAngle() };
      });
    },
    standing() {
      const c = charWorld.bodies[charWorld.pelvisIndex]!.getWorldCenter();
      return c.y - charWorld.groundHeight(c.x) >= experiment.skeleton.pelvisMinHeight;
    },
  };
  return character;
}
