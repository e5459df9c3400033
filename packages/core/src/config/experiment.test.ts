import { describe, expect, it } from 'vitest';
import { encodeGenome } from '../controller/genome.js';
import { getBuiltInSkeleton } from '../skeleton/registry.js';
import { ConfigError, experimentConfigJsonSchema, parseExperimentConfig, resolveExperiment } from './experiment.js';

function errorOf(input: unknown): ConfigError {
  try {
    parseExperimentConfig(input);
  } catch (error) {
    if (error instanceof ConfigError) return error;
    throw error;
  }
  throw new Error('expected the config to be rejected');
}

describe('ExperimentConfig', () => {
  it('fills every default of version 3: natural-walk priors, an adaptive clock, a symmetric 21:8:5 network', () => {
    const config = parseExperimentConfig({});
    expect(config).toMatchObject({
      version: 3,
      skeleton: 'walker-v1',
      observation: 'gait',
      network: { hidden: [8], symmetric: true },
      control: { actuation: 'servo', servoGain: 10, clockHz: 1.1, clock: 'adaptive' },
      fitness: { preset: 'natural-walk', weights: {} },
      optimizer: { id: 'sep-cma-es' },
      noise: 'seeded',
      seed: 1,
      population: 32,
      generations: 188,
      episodeSeconds: 10,
      initialPopulation: [],
    });
    // One output per joint and the clock's speed.
    expect(resolveExperiment(config).layout.sizes).toEqual([21, 8, 5]);
    expect(resolveExperiment(config).steps).toBe(600);
    expect(parseExperimentConfig(JSON.parse(JSON.stringify(config)))).toEqual(config);
  });

  it('reads a version 2 config with version 2\'s defaults, exactly as before version 3: steady-walk, a fixed 0.8 Hz clock, 21:8:4', () => {
    const config = parseExperimentConfig({ version: 2 });
    expect(config).toMatchObject({
      version: 2,
      observation: 'gait',
      network: { hidden: [8] },
      control: { actuation: 'servo', servoGain: 10, clockHz: 0.8 },
      fitness: { preset: 'steady-walk', weights: {} },
      optimizer: { id: 'sep-cma-es' },
      population: 32,
      generations: 150,
    });
    // Version 2 configs carry neither field: absent means a fixed clock and random starting networks.
    expect('clock' in config.control).toBe(false);
    expect('symmetric' in config.network).toBe(false);
    expect(resolveExperiment(config).layout.sizes).toEqual([21, 8, 4]);
    const given = parseExperimentConfig({ version: 2, fitness: { preset: 'walk' }, generations: 40, control: { clockHz: 1 } });
    expect(given).toMatchObject({ fitness: { preset: 'walk' }, generations: 40, control: { clockHz: 1 } });
  });

  it('reads a version 1 config with version 1\'s defaults: the paper\'s walker, network 21:30:30:30:4, torques, DE', () => {
    const config = parseExperimentConfig({ version: 1 });
    expect(config).toMatchObject({
      version: 1,
      skeleton: 'walker-v1',
      observation: 'paper',
      network: { hidden: [30, 30, 30] },
      control: { actuation: 'torque' },
      fitness: { preset: 'walk', weights: {} },
      optimizer: { id: 'de', params: { F: 0.5, CR: 0.9 } },
      population: 64,
      generations: 100,
    });
    expect(resolveExperiment(config).layout.sizes).toEqual([21, 30, 30, 30, 4]);
    // Only missing fields take version 1's defaults; given ones stay.
    const partial = parseExperimentConfig({ version: 1, network: { hidden: [8] }, optimizer: { params: { F: 0.7 } }, fitness: { weights: { energy: -1 } } });
    expect(partial.network.hidden).toEqual([8]);
    expect(partial.optimizer).toEqual({ id: 'de', params: { F: 0.7, CR: 0.9 } });
    expect(partial.fitness.preset).toBe('walk');
    expect(parseExperimentConfig(JSON.parse(JSON.stringify(config)))).toEqual(config);
    expect(errorOf({ version: 4 }).message).toContain('version');
  });

  it('parsing is idempotent, so a stored config means the same thing when read back', () => {
    const config = parseExperimentConfig({ skeleton: 'hopper', optimizer: { id: 'ga' }, fitness: { preset: 'jump' } });
    expect(parseExperimentConfig(JSON.parse(JSON.stringify(config)))).toEqual(config);
    expect(config.skeleton).toBe('hopper-v1');
  });

  it.each([
    [{ episodeSeconds: 61 }, 'episodeSeconds'],
    [{ population: 5000 }, 'population'],
    [{ population: 1 }, 'population'],
    [{ network: { hidden: [30, 30, 30, 30, 30, 30, 30] } }, 'network.hidden'],
    [{ network: { hidden: [257] } }, 'network.hidden[0]'],
    [{ skeleton: 'spider' }, 'skeleton'],
    [{ noise: 'quantum' }, 'noise'],
    [{ optimizer: { id: 'pso' } }, 'optimizer.id'],
    [{ optimizer: { id: 'de', params: { F: 5 } } }, 'optimizer.params.F'],
    [{ fitness: { weights: { flying: 1 } } }, 'fitness.weights'],
    [{ seed: -1 }, 'seed'],
    [{ optimizer: { id: 'openai-es' }, population: 33 }, 'population'],
    [{ optimizer: { id: 'ga', params: { elitism: 8 } }, population: 8 }, 'population'],
    [{ skeleton: { ...getBuiltInSkeleton('hopper-v1'), id: 'benthopper-v1', joints: getBuiltInSkeleton('hopper-v1').joints.map((j) => (j.name === 'knee' ? { ...j, lowerAngle: -2.2, upperAngle: -0.2 } : j)) } }, 'control.actuation'],
    [{ colour: 'red' }, '(root)'],
  ])('rejects %j naming %s', (input, path) => {
    const error = errorOf(input);
    expect(error.issues.map((i) => i.path)).toContain(path);
    expect(error.message).toContain(path);
  });

  it('keeps parsing version 1 configs that later checks would refuse (stored configs must stay readable)', () => {
    expect(parseExperimentConfig({ version: 1, optimizer: { id: 'ga', params: { elitism: 4 } }, population: 4 }).population).toBe(4);
  });

  it('checks initialPopulation genomes against the network', () => {
    const good = encodeGenome(new Float32Array(resolveExperiment(parseExperimentConfig({})).layout.genomeLength));
    expect(parseExperimentConfig({ initialPopulation: [good] }).initialPopulation).toEqual([good]);
    const short = encodeGenome(new Float32Array(10));
    expect(errorOf({ initialPopulation: [good, short] }).message).toMatch(
      /initialPopulation\[1\]: genome has 10 values but the network 21:8:5 needs 221/,
    );
    expect(errorOf({ version: 2, initialPopulation: [short] }).message).toMatch(
      /initialPopulation\[0\]: genome has 10 values but the network 21:8:4 needs 212/,
    );
    expect(errorOf({ version: 1, initialPopulation: [short] }).message).toMatch(
      /initialPopulation\[0\]: genome has 10 values but the network 21:30:30:30:4 needs 2644/,
    );
    expect(errorOf({ initialPopulation: ['***'] }).message).toMatch(/initialPopulation\[0\]: invalid base64/);
    expect(errorOf({ population: 4, initialPopulation: [good, good, good, good, good] }).message).toMatch(
      /initialPopulation has 5 genomes but population is 4/,
    );
  });

  it('accepts a custom skeleton and validates it in place', () => {
    const walker = parseExperimentConfig({}).skeleton;
    expect(typeof walker).toBe('string');
    const custom = { ...resolveExperiment(parseExperimentConfig({})).skeleton, id: 'mywalker-v1' };
    expect(parseExperimentConfig({ skeleton: custom }).skeleton).toMatchObject({ id: 'mywalker-v1' });
    const broken = { ...custom, pelvis: 'nothing' };
    expect(errorOf({ skeleton: broken }).message).toMatch(/skeleton\.pelvis: unknown body "nothing"/);
  });

  it('exports a JSON Schema with the bounds', () => {
    const schema = experimentConfigJsonSchema() as { properties: Record<string, { maximum?: number }> };
    expect(schema.properties.episodeSeconds?.maximum).toBe(60);
    expect(schema.properties.population?.maximum).toBe(4096);
  });
});
