import { describeCrowdSeeds, genomeToBytes, parseExperimentConfig, resolveExperiment } from '@crowdanim/core/schema';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { compatible, crowdSeededPopulation, fetchCrowdSeeds } from './crowd';

describe('compatible', () => {
  const config = parseExperimentConfig({});

  it('takes a solution of the same skeleton, observation, network and actuation, whatever its run settings', () => {
    expect(compatible(config, { population: 8, seed: 7, control: { servoGain: 20, clockHz: 1 } })).toBe(true);
  });

  it('refuses a genome whose outputs mean something else (torque against servo), though its length is the same', () => {
    expect(compatible(config, { control: { actuation: 'torque' } })).toBe(false);
    // The paper's setting is another network, observation and actuation altogether.
    expect(compatible(config, { version: 1 })).toBe(false);
    expect(compatible(parseExperimentConfig({ version: 1 }), { version: 1, population: 8 })).toBe(true);
  });

  it('refuses another skeleton, observation or layout, and a config that is not one', () => {
    expect(compatible(config, { skeleton: 'hopper' })).toBe(false);
    expect(compatible(config, { observation: 'extended' })).toBe(false);
    expect(compatible(config, { network: { hidden: [4] } })).toBe(false);
    expect(compatible(config, { population: 1 })).toBe(false);
  });
});

describe('fetchCrowdSeeds', () => {
  afterEach(() => vi.unstubAllGlobals());

  const config = parseExperimentConfig({ population: 8, initialPopulation: [] });
  const length = resolveExperiment(config).layout.genomeLength;
  /** Rating order; two per page. */
  const server: { id: number; config: unknown }[] = [
    { id: 11, config: { network: { hidden: [4] } } },
    { id: 12, config: { seed: 3 } },
    { id: 13, config: { control: { actuation: 'torque' } } },
    { id: 14, config: { observation: 'extended' } },
    { id: 15, config: { population: 64 } },
    { id: 16, config: { network: { hidden: [16] } } },
    { id: 17, config: {} },
  ];

  /** The API's answers, from a stubbed fetch that records each path asked. */
  function stubServer(): string[] {
    const asked: string[] = [];
    vi.stubGlobal('fetch', async (input: string | URL) => {
      const url = new URL(String(input), 'http://localhost');
      asked.push(`${url.pathname}${url.search}`);
      const list = /^\/api\/solutions$/.exec(url.pathname);
      const detail = /^\/api\/solutions\/(\d+)$/.exec(url.pathname);
      const genome = /^\/api\/solutions\/(\d+)\/genome$/.exec(url.pathname);
      if (list) {
        const start = Number(url.searchParams.get('cursor') ?? 0);
        const items = server.slice(start, start + 2).map(({ id }) => ({ id, skeleton: 'walker-v1' }));
        return Response.json({ items, nextCursor: start + 2 < server.length ? String(start + 2) : null });
      }
      if (detail) return Response.json({ id: Number(detail[1]), config: server.find((s) => s.id === Number(detail[1]))!.config });
      if (genome) return new Response(new Blob([genomeToBytes(new Float32Array(length).fill(Number(genome[1]))) as Uint8Array<ArrayBuffer>]));
      return Response.json({ error: { code: 'not_found', message: 'no' } }, { status: 404 });
    });
    return asked;
  }

  it('follows nextCursor to the compatible genomes, best rated first, and says what it left out', async () => {
    const asked = stubServer();
    const seeds = await fetchCrowdSeeds(config, 3);
    expect(seeds.ids).toEqual([12, 15, 17]);
    expect(describeCrowdSeeds(seeds)).toBe('3 compatible of 7 top-rated; left out 4: 2 other network, 1 other observation, 1 other actuation');
    expect(asked.filter((path) => path.startsWith('/api/solutions?'))).toEqual([
      '/api/solutions?skeleton=walker-v1&sort=rating&limit=100',
      '/api/solutions?skeleton=walker-v1&sort=rating&limit=100&cursor=2',
      '/api/solutions?skeleton=walker-v1&sort=rating&limit=100&cursor=4',
      '/api/solutions?skeleton=walker-v1&sort=rating&limit=100&cursor=6',
    ]);
    // Only the compatible ones' genomes are read.
    expect(asked.filter((path) => path.endsWith('/genome'))).toEqual(['/api/solutions/12/genome', '/api/solutions/15/genome', '/api/solutions/17/genome']);
    const population = crowdSeededPopulation({ ...config, initialPopulation: [seeds.genomes[1]!, 'own'] }, seeds);
    expect(population).toEqual([...seeds.genomes, 'own']);
  });

  it('stops at the page that gives enough', async () => {
    const asked = stubServer();
    const seeds = await fetchCrowdSeeds(config, 1);
    expect(seeds.ids).toEqual([12]);
    expect(asked.filter((path) => path.startsWith('/api/solutions?'))).toHaveLength(1);
  });
});
