import { describe, expect, it } from 'vitest';
import { decodeClip, encodeClip } from '../clip/codec.js';
import { ConfigError, parseExperimentConfig, resolveExperiment } from '../config/experiment.js';
import { randomGenome } from '../controller/genome.js';
import { EpisodeRunner, runEpisode } from '../episode/episode.js';
import { PHYSICS } from '../physics/constants.js';
import { CharacterWorld } from '../physics/world.js';
import { createRng } from '../rng/factory.js';
import { getBuiltInSkeleton } from '../skeleton/registry.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import { schedulePushes } from './pushes.js';
import { scenarioSchema, type Terrain } from './scenario.js';
import { buildGround, groundHeightAt } from './terrain.js';

const walker = getBuiltInSkeleton('walker-v1');
const terrainOf = (input: object): Terrain => scenarioSchema.parse({ terrain: input }).terrain;

function issuesOf(input: unknown): { path: string; message: string }[] {
  try {
    parseExperimentConfig(input);
  } catch (error) {
    if (error instanceof ConfigError) return error.issues;
    throw error;
  }
  throw new Error('the config parsed');
}

/** The walker moved by (dx, dy): its spawn pose above another place. */
function movedWalker(dx: number, dy: number): SkeletonSpec {
  return {
    ...walker,
    bodies: walker.bodies.map((b) => ({ ...b, position: { x: b.position.x + dx, y: b.position.y + dy } })),
    joints: walker.joints.map((j) => ({ ...j, anchor: { x: j.anchor.x + dx, y: j.anchor.y + dy } })),
  };
}

/** Drops the motionless walker from just above the ground at x; returns its lowest foot's height above the ground under it and its y. */
function dropAt(terrain: Terrain, x: number): { clearance: number; lowestFootY: number } {
  const ground = buildGround(terrain);
  const spec = movedWalker(x, Math.max(groundHeightAt(ground, x - 0.3), groundHeightAt(ground, x + 0.3), groundHeightAt(ground, x)) + 0.02);
  const world = new CharacterWorld(spec, ground);
  for (let s = 0; s < 90; s++) world.step();
  let clearance = Infinity;
  let lowestFootY = Infinity;
  for (const f of world.footIndices) {
    const centre = world.bodies[f]!.getWorldCenter();
    clearance = Math.min(clearance, centre.y - world.groundHeight(centre.x));
    lowestFootY = Math.min(lowestFootY, centre.y);
  }
  return { clearance, lowestFootY };
}

/** The same on flat ground: what a foot's clearance is when it stands. */
const flatClearance = dropAt(terrainOf({ kind: 'flat' }), 0).clearance;

describe('scenarios in the config', () => {
  it('are optional: a config without them has none, and every terrain kind has defaults for every parameter', () => {
    expect(parseExperimentConfig({}).scenarios).toBeUndefined();
    const config = parseExperimentConfig({ scenarios: [{ terrain: { kind: 'stairs' } }, { terrain: { kind: 'slope' } }, { terrain: { kind: 'rough' } }, { terrain: { kind: 'gaps' } }, {}] });
    expect(config.scenarios!.map((s) => s.terrain)).toEqual([
      { kind: 'stairs', stepHeight: 0.06, stepDepth: 0.5, count: 10, direction: 'up', start: 1 },
      { kind: 'slope', angle: 5, start: 1, length: 20 },
      { kind: 'rough', amplitude: 0.04, wavelength: 1, seed: 1, start: 1, length: 30 },
      { kind: 'gaps', width: 0.25, spacing: 2, count: 5, depth: 1, start: 2 },
      { kind: 'flat' },
    ]);
    expect(config.scenarios![4]).toEqual({ terrain: { kind: 'flat' }, pushes: [] });
    // Parsing a parsed config gives it back.
    expect(parseExperimentConfig(JSON.parse(JSON.stringify(config)))).toEqual(config);
  });

  it('refuse what is out of bounds or unknown, naming the field', () => {
    const cases: [object, string, RegExp][] = [
      [{ scenarios: [{ terrain: { kind: 'stairs', stepHeight: 2 } }] }, 'scenarios[0].terrain.stepHeight', /<=0.4/],
      [{ scenarios: [{ terrain: { kind: 'lava' } }] }, 'scenarios[0].terrain.kind', /terrain.kind must be one of flat, slope, stairs, rough, gaps/],
      [{ scenarios: [{ terrain: { kind: 'slope', angle: 45 } }] }, 'scenarios[0].terrain.angle', /<=20/],
      [{ scenarios: [{ terrain: { kind: 'gaps', start: 0 } }] }, 'scenarios[0].terrain.start', />=0.5/],
      [{ scenarios: [{ terrain: { kind: 'stairs', steps: 3 } }] }, 'scenarios[0].terrain', /steps/],
      [{ scenarios: [] }, 'scenarios', />=1/],
      [{ scenarios: [{ pushes: [{ time: 1, body: 'head', impulse: { x: 10 } }] }] }, 'scenarios[0].pushes[0].body', /no body "head" in skeleton walker-v1 \(its bodies: torso, /],
      [{ scenarios: [{ pushes: [{ time: 12, body: 'torso', impulse: { x: 10 } }] }] }, 'scenarios[0].pushes[0].time', /after the episode's end \(episodeSeconds 10\)/],
      [{ scenarios: [{ pushes: [{ time: 1, body: 'torso', impulse: { x: 1000 } }] }] }, 'scenarios[0].pushes[0].impulse.x', /<=150/],
      [{ scenarios: [{ randomPushes: { from: 5, to: 2 } }] }, 'scenarios[0].randomPushes.from', /must not be after/],
      [{ episodeSeconds: 5, scenarios: [{ randomPushes: {} }] }, 'scenarios[0].randomPushes.to', /after the episode's end/],
      [{ fitness: { acrossScenarios: 'best' } }, 'fitness.acrossScenarios', /mean|worst/],
    ];
    for (const [input, path, message] of cases) {
      const issue = issuesOf(input).find((i) => i.path === path);
      expect(issue, `${JSON.stringify(input)} should name ${path}`).toBeDefined();
      expect(issue!.message).toMatch(message);
    }
  });
});

describe('terrain', () => {
  it('stairs rise (or fall) a step height every step depth after the start, then stay at the top', () => {
    const up = buildGround(terrainOf({ kind: 'stairs', stepHeight: 0.1, stepDepth: 0.5, count: 4, start: 1 }));
    expect([0, 0.99, 1.01, 1.49, 1.51, 2.6, 50].map((x) => groundHeightAt(up, x))).toEqual([0, 0, 0.1, 0.1, 0.2, 0.4, 0.4]);
    const down = buildGround(terrainOf({ kind: 'stairs', stepHeight: 0.1, count: 2, direction: 'down' }));
    expect(groundHeightAt(down, 1.2)).toBe(-0.1);
    expect(groundHeightAt(down, 9)).toBe(-0.2);
  });

  it('a slope climbs at its angle for its length', () => {
    const slope = buildGround(terrainOf({ kind: 'slope', angle: 10, start: 2, length: 10 }));
    expect(groundHeightAt(slope, 1)).toBe(0);
    expect(groundHeightAt(slope, 7)).toBeCloseTo(5 * Math.tan((10 * Math.PI) / 180), 12);
    expect(groundHeightAt(slope, 30)).toBeCloseTo(10 * Math.tan((10 * Math.PI) / 180), 12);
  });

  it('rough ground comes from its seed alone, within its amplitude, and meets flat ground at both ends', () => {
    const rough = (seed: number) => buildGround(terrainOf({ kind: 'rough', amplitude: 0.1, seed, length: 10 }));
    expect(rough(3)).toEqual(rough(3));
    expect(rough(3).pieces).not.toEqual(rough(4).pieces);
    const heights = Array.from({ length: 200 }, (_, i) => groundHeightAt(rough(3), 1 + i * 0.05));
    expect(Math.max(...heights.map(Math.abs))).toBeLessThanOrEqual(0.1);
    expect(heights.some((h) => Math.abs(h) > 0.02)).toBe(true);
    expect(groundHeightAt(rough(3), 1)).toBe(0);
    expect(groundHeightAt(rough(3), 11.5)).toBe(0);
  });

  it('gaps are pits of their width and depth between stretches of ground', () => {
    const gaps = buildGround(terrainOf({ kind: 'gaps', width: 0.5, spacing: 2, count: 2, depth: 1.5, start: 3 }));
    expect([2.9, 3.2, 3.6, 5.4, 5.7, 6.1, 20].map((x) => groundHeightAt(gaps, x))).toEqual([0, -1.5, 0, 0, -1.5, 0, 0]);
  });

  it('is solid where the profile says: a dropped walker comes to rest on each kind, at the height under it', () => {
    const drops: [string, Terrain, number][] = [
      ['stairs up', terrainOf({ kind: 'stairs', stepHeight: 0.1, stepDepth: 1.2, count: 5 }), 3.6],
      ['stairs down', terrainOf({ kind: 'stairs', stepHeight: 0.1, stepDepth: 1.2, count: 5, direction: 'down' }), 3.6],
      ['slope', terrainOf({ kind: 'slope', angle: 4 }), 6],
      ['rough', terrainOf({ kind: 'rough', amplitude: 0.02, wavelength: 4, seed: 2 }), 6],
    ];
    for (const [name, terrain, x] of drops) {
      const { clearance } = dropAt(terrain, x);
      expect(Math.abs(clearance - flatClearance), name).toBeLessThan(0.03);
    }
    // Above a gap it falls into the pit, and stands on the pit's floor.
    const gaps = terrainOf({ kind: 'gaps', width: 1.5, depth: 1, start: 2 });
    const pit = dropAt(gaps, 2.75);
    expect(pit.lowestFootY).toBeLessThan(-0.7);
    expect(Math.abs(pit.clearance - flatClearance)).toBeLessThan(0.03);
  });
});

describe('pushes', () => {
  it('add their impulse to the character: its momentum changes by exactly the pushed N·s', () => {
    const world = new CharacterWorld(walker);
    const momentum = () => {
      let x = 0;
      let y = 0;
      for (const body of world.bodies) {
        const v = body.getLinearVelocity();
        x += body.getMass() * v.x;
        y += body.getMass() * v.y;
      }
      return { x, y };
    };
    const before = momentum();
    world.push(world.pelvisIndex, 12, -4);
    const after = momentum();
    expect(after.x - before.x).toBeCloseTo(12, 9);
    expect(after.y - before.y).toBeCloseTo(-4, 9);
  });

  it('happen at their time: the motion is the unpushed one until then, and differs after; the same config reproduces it bit for bit', () => {
    const base = { episodeSeconds: 3, fitness: { terminate: false } };
    const experiment = resolveExperiment(parseExperimentConfig(base));
    const genome = randomGenome(experiment.layout, createRng('seeded', 3));
    const plain = decodeClip(runEpisode(base, genome).clip);
    const pushedConfig = { ...base, scenarios: [{ pushes: [{ time: 1, body: 'torso', impulse: { x: 25 } }] }] };
    const pushed = runEpisode(pushedConfig, genome);
    const clip = decodeClip(pushed.clip);
    expect(clip.version).toBe(2);
    expect(clip.world).toMatchObject({ terrain: 'flat', pushes: [{ time: expect.closeTo(1, 6), body: walker.bodies.findIndex((b) => b.name === 'torso'), x: 25, y: 0 }] });
    // 30 fps: frame 30 is t = 1 s, the push's step; the frames before it are the same motion.
    expect(clip.frames.slice(0, 30)).toEqual(plain.frames.slice(0, 30));
    expect(clip.frames[45]).not.toEqual(plain.frames[45]);
    expect(runEpisode(pushedConfig, genome).clip).toEqual(pushed.clip);
  });

  it('a seeded random schedule is drawn from its seed, within its bounds', () => {
    const scenario = scenarioSchema.parse({ randomPushes: { count: 6, seed: 9, from: 2, to: 4, maxImpulse: { x: 20, y: 5 } } });
    const pushes = schedulePushes(scenario, walker);
    expect(pushes).toEqual(schedulePushes(scenario, walker));
    expect(pushes).toHaveLength(6);
    for (const push of pushes) {
      expect(push.time).toBeGreaterThanOrEqual(2);
      expect(push.time).toBeLessThanOrEqual(4);
      expect(Math.abs(push.x)).toBeLessThanOrEqual(20);
      expect(Math.abs(push.y)).toBeLessThanOrEqual(5);
      expect(push.bodyName).toBe(walker.pelvis);
      expect(push.step).toBe(Math.round(push.time / PHYSICS.timeStep));
    }
    expect(pushes.map((p) => p.step)).toEqual([...pushes.map((p) => p.step)].sort((a, b) => a - b));
    expect(schedulePushes(scenarioSchema.parse({ randomPushes: { count: 6, seed: 10 } }), walker)).not.toEqual(pushes);
  });
});

describe('episodes over several scenarios', () => {
  const genomeFor = (config: object) => randomGenome(resolveExperiment(parseExperimentConfig(config)).layout, createRng('seeded', 4));

  it('one flat scenario without pushes is the world without scenarios, clip bytes and all', () => {
    const genome = genomeFor({ episodeSeconds: 2 });
    const plain = runEpisode({ episodeSeconds: 2 }, genome);
    const listed = runEpisode({ episodeSeconds: 2, scenarios: [{}] }, genome);
    expect(listed.fitness).toBe(plain.fitness);
    expect(listed.clip).toEqual(plain.clip);
    expect(listed.scenarios).toEqual([{ fitness: plain.fitness, terms: plain.terms, steps: plain.steps, terminated: plain.terminated }]);
    expect(plain.scenarios).toBeUndefined();
  });

  it('combine by the mean (default) or the worst, and keep each scenario\'s result; the clip is the first scenario\'s, with its world', () => {
    const scenarios = [{ terrain: { kind: 'stairs', start: 0.6 } }, {}, { pushes: [{ time: 0.5, body: 'torso', impulse: { x: -40 } }] }];
    const config = { episodeSeconds: 2, fitness: { terminate: false }, scenarios };
    const genome = genomeFor(config);
    const mean = runEpisode(config, genome);
    const worst = runEpisode({ ...config, fitness: { ...config.fitness, acrossScenarios: 'worst' } }, genome);
    const each = mean.scenarios!;
    expect(each).toHaveLength(3);
    expect(each.map((s) => s.fitness)).toEqual(scenarios.map((scenario) => runEpisode({ ...config, scenarios: [scenario] }, genome).fitness));
    expect(mean.fitness).toBeCloseTo(each.reduce((n, s) => n + s.fitness, 0) / 3, 12);
    expect(mean.terms.distance).toBeCloseTo(each.reduce((n, s) => n + s.terms.distance, 0) / 3, 12);
    expect(worst.fitness).toBe(Math.min(...each.map((s) => s.fitness)));
    expect(worst.terms).toEqual(each.find((s) => s.fitness === worst.fitness)!.terms);
    expect(mean.steps).toBe(each.reduce((n, s) => n + s.steps, 0));
    const clip = decodeClip(mean.clip);
    expect(clip.world?.terrain).toBe('stairs');
    expect(clip.world?.ground[1]).toMatchObject({ x0: expect.closeTo(0.6, 6), y0: expect.closeTo(0.06, 6) });
    // The batched path gives the same.
    const runner = new EpisodeRunner(resolveExperiment(parseExperimentConfig(config)));
    expect(runner.run(genome)).toEqual(mean);
  });

  it('the termination rule reads the height above the ground: a walker standing on a high step is standing', () => {
    const config = { episodeSeconds: 1, scenarios: [{ terrain: { kind: 'stairs', direction: 'down', stepHeight: 0.4, stepDepth: 3, count: 2, start: 0.5 } }] };
    const zero = new Float32Array(resolveExperiment(parseExperimentConfig(config)).layout.genomeLength);
    // With zero weights the servo walker holds its spawn pose on the top platform.
    expect(runEpisode(config, zero).terminated).toBe(false);
  });
});

describe('clip format version 2', () => {
  it('carries the world; version 1 clips still decode; a corrupt world is refused', () => {
    const world = { terrain: 'stairs', ground: [{ x0: -50, y0: 0, x1: 1, y1: 0, bottom: -1 }, { x0: 1, y0: 0.125, x1: 2000, y1: 0.125, bottom: -0.875 }], pushes: [{ time: 1.5, body: 1, x: 20, y: -5 }] };
    const frames = new Float32Array([0, 1, 0, 0.5, 1, 0.25]);
    const v2 = decodeClip(encodeClip('walker-v1', ['a', 'b'], 30, frames, 1, world));
    expect(v2).toMatchObject({ version: 2, world, bodyNames: ['a', 'b'], frames: [[[0, 1, 0], [0.5, 1, 0.25]]] });
    const v1 = decodeClip(encodeClip('walker-v1', ['a', 'b'], 30, frames, 1));
    expect(v1.version).toBe(1);
    expect(v1.world).toBeUndefined();
    expect(v1.frames).toEqual(v2.frames);
    expect(() => encodeClip('walker-v1', ['a', 'b'], 30, frames, 1, { ...world, pushes: [{ time: 1, body: 5, x: 0, y: 0 }] })).toThrow(/body index/);
    const bytes = encodeClip('walker-v1', ['a', 'b'], 30, frames, 1, world);
    expect(() => decodeClip(bytes.subarray(0, 40))).toThrow(/truncated/);
  });
});
