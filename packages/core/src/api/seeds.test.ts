import { describe, expect, it } from 'vitest';
import { parseExperimentConfig, resolveExperiment } from '../config/experiment.js';
import { genomeToBytes } from '../controller/genome.js';
import { getBuiltInSkeleton } from '../skeleton/registry.js';
import { collectCrowdSeeds, compatibleSeed, describeCrowdSeeds, seededPopulation, seedMismatch, type CrowdSeedSource } from './seeds.js';

const config = parseExperimentConfig({});
const walker = getBuiltInSkeleton('walker-v1');
const custom = { ...walker, id: 'mywalker-v1' };

describe('seedMismatch: the one compatibility rule', () => {
  it('takes a solution of the same skeleton, observation, network and actuation, whatever its run settings', () => {
    expect(seedMismatch(config, { population: 8, seed: 7, optimizer: { id: 'de' }, fitness: { preset: 'walk' }, control: { servoGain: 20, clockHz: 1 } })).toBeNull();
    expect(compatibleSeed(parseExperimentConfig({ version: 1 }), { version: 1, population: 8 })).toBe(true);
  });

  it('names the first difference: skeleton, observation, network, actuation; an unreadable config', () => {
    expect(seedMismatch(config, { skeleton: 'hopper' })).toBe('skeleton');
    expect(seedMismatch(config, { observation: 'extended' })).toBe('observation');
    expect(seedMismatch(config, { network: { hidden: [4] } })).toBe('network');
    // Same genome length, outputs that mean a force instead of a target angle.
    expect(resolveExperiment(parseExperimentConfig({ control: { actuation: 'torque' } })).layout.genomeLength).toBe(resolveExperiment(config).layout.genomeLength);
    expect(seedMismatch(config, { control: { actuation: 'torque' } })).toBe('actuation');
    // The paper's setting differs in observation first.
    expect(seedMismatch(config, { version: 1 })).toBe('observation');
    expect(seedMismatch(config, { population: 1 })).toBe('config');
    expect(seedMismatch(config, 'walker')).toBe('config');
  });

  it('compares a custom skeleton by content, not only by id, on either side', () => {
    const mine = parseExperimentConfig({ skeleton: custom });
    expect(seedMismatch(mine, { skeleton: custom })).toBeNull();
    // Key order does not matter.
    const reordered = Object.fromEntries(Object.entries(custom).reverse());
    expect(seedMismatch(mine, { skeleton: reordered })).toBeNull();
    const heavier = { ...custom, bodies: custom.bodies.map((b, i) => (i === 0 ? { ...b, density: b.density * 2 } : b)) };
    expect(seedMismatch(mine, { skeleton: heavier })).toBe('skeleton');
    // A custom spec that borrows a built-in id but is not the built-in.
    const impostor = { ...heavier, id: 'walker-v1' };
    expect(seedMismatch(config, { skeleton: impostor })).toBe('skeleton');
    expect(seedMismatch(config, { skeleton: walker })).toBeNull();
  });
});

/** A server of solutions in rating order, with its listing paged by `limit` (and the calls it got). */
function fakeSource(solutions: { id: number; config: unknown; genome?: Uint8Array }[], pageSize = 3): CrowdSeedSource & { calls: string[] } {
  const calls: string[] = [];
  const length = resolveExperiment(config).layout.genomeLength;
  return {
    calls,
    async list(skeleton, cursor) {
      calls.push(`list ${skeleton} ${cursor}`);
      const start = cursor === null ? 0 : Number(cursor);
      const items = solutions.slice(start, start + pageSize).map(({ id }) => ({ id }));
      return { items, nextCursor: start + pageSize < solutions.length ? String(start + pageSize) : null };
    },
    async config(id) {
      calls.push(`config ${id}`);
      return solutions.find((s) => s.id === id)!.config;
    },
    async genome(id) {
      calls.push(`genome ${id}`);
      return solutions.find((s) => s.id === id)!.genome ?? genomeToBytes(new Float32Array(length).fill(id / 100));
    },
  };
}

describe('collectCrowdSeeds', () => {
  const server = [
    { id: 1, config: {} },
    { id: 2, config: { network: { hidden: [4] } } },
    { id: 3, config: { control: { actuation: 'torque' } } },
    { id: 4, config: { seed: 9 } },
    { id: 5, config: { network: { hidden: [] } } },
    { id: 6, config: { observation: 'paper' } },
    { id: 7, config: {}, genome: new Uint8Array(8) },
    { id: 8, config: { population: 16 } },
  ];

  it('follows nextCursor until enough compatible genomes, keeps rating order and says what it left out', async () => {
    const source = fakeSource(server);
    const seeds = await collectCrowdSeeds(config, source, { max: 3 });
    expect(seeds.ids).toEqual([1, 4, 8]);
    expect(seeds.genomes).toHaveLength(3);
    expect(seeds.examined).toBe(8);
    expect(seeds.leftOut).toEqual({ network: 2, actuation: 1, observation: 1, genome: 1 });
    expect(describeCrowdSeeds(seeds)).toBe('3 compatible of 8 top-rated; left out 5: 2 other network, 1 other observation, 1 other actuation, 1 unusable genome');
    expect(source.calls.filter((c) => c.startsWith('list'))).toEqual(['list walker-v1 null', 'list walker-v1 3', 'list walker-v1 6']);
  });

  it('stops reading once it has enough, and at the end of the list', async () => {
    const early = fakeSource(server);
    const two = await collectCrowdSeeds(config, early, { max: 2 });
    expect(two.ids).toEqual([1, 4]);
    expect(early.calls).not.toContain('config 8');
    expect(early.calls.filter((c) => c.startsWith('list'))).toHaveLength(2);
    const all = await collectCrowdSeeds(config, fakeSource(server), { max: 10 });
    expect(all.ids).toEqual([1, 4, 8]);
    expect(all.capped).toBe(false);
    const none = await collectCrowdSeeds(config, fakeSource([]), { max: 3 });
    expect(describeCrowdSeeds(none)).toBe('0 compatible of 0 top-rated');
  });

  it('examines at most maxScanned solutions, and only those `only` admits', async () => {
    const capped = await collectCrowdSeeds(config, fakeSource(server), { max: 5, maxScanned: 4 });
    expect(capped).toMatchObject({ ids: [1, 4], examined: 4, capped: true });
    expect(describeCrowdSeeds(capped)).toMatch(/; stopped after examining 4$/);
    const own = await collectCrowdSeeds(config, fakeSource(server), { max: 5, only: (id) => id >= 4 });
    expect(own).toMatchObject({ ids: [4, 8], examined: 5 });
  });
});

describe('seededPopulation', () => {
  it('puts the crowd genomes first, then the config\'s own, each once, within the population', () => {
    const own = parseExperimentConfig({ population: 4, initialPopulation: [] });
    expect(seededPopulation(own, ['a', 'b'])).toEqual(['a', 'b']);
    const withOwn = { ...own, initialPopulation: ['x', 'a'] };
    expect(seededPopulation(withOwn, ['a', 'b', 'c'])).toEqual(['a', 'b', 'c', 'x']);
    expect(seededPopulation(withOwn, ['a', 'b', 'c', 'd', 'e'])).toEqual(['a', 'b', 'c', 'd']);
  });
});
