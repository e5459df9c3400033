import {
  bytesToGenome,
  encodeGenome,
  parseExperimentConfig,
  resolveExperiment,
  skeletonIdOf,
  type BestSolution,
  type ExperimentConfig,
} from '@crowdanim/core/sim';
import { z } from 'zod';

/** The server could not be reached or answered something unusable. */
export class ServerError extends Error {
  override readonly name = 'ServerError';
}

const listSchema = z.object({
  items: z.array(z.object({ id: z.union([z.string(), z.number()]), skeleton: z.string() }).loose()),
  nextCursor: z.union([z.string(), z.number(), z.null()]).optional(),
});
const detailSchema = z.object({ id: z.union([z.string(), z.number()]), config: z.unknown() }).loose();
const raterSchema = z.object({ raterId: z.union([z.string(), z.number()]), token: z.string() }).loose();
const errorSchema = z.object({ error: z.object({ code: z.string(), message: z.string() }) });

/** fetch wraps the socket error: ECONNREFUSED and friends sit in `cause` (or in an AggregateError inside it). */
function networkErrorCode(error: unknown): string {
  const cause = (error as { cause?: { code?: string; errors?: { code?: string }[]; message?: string } }).cause;
  return cause?.code ?? cause?.errors?.[0]?.code ?? cause?.message ?? (error as Error).message;
}

async function request(base: string, path: string, init?: RequestInit): Promise<Response> {
  try {
    return await fetch(`${base}${path}`, { ...init, signal: AbortSignal.timeout(60_000) });
  } catch (error) {
    const cause = networkErrorCode(error);
    throw new ServerError(`could not reach the server at ${base} (${cause}); is it running?`);
  }
}

async function json<T>(response: Response, schema: z.ZodType<T>, what: string): Promise<T> {
  const body: unknown = await response.json().catch(() => undefined);
  const parsed = schema.safeParse(body);
  if (!response.ok || !parsed.success) {
    const error = errorSchema.safeParse(body);
    const detail = error.success ? `${error.data.error.code}: ${error.data.error.message}` : `HTTP ${response.status}`;
    throw new ServerError(`${what} failed (${detail})`);
  }
  return parsed.data;
}

const sameNetwork = (a: ExperimentConfig, b: ExperimentConfig) =>
  resolveExperiment(a).layout.sizes.join(':') === resolveExperiment(b).layout.sizes.join(':');

/**
 * The server's top-rated solutions of the same skeleton and network as
 * `config`, best first, as base64 genomes (at most `top`).
 */
export async function fetchTopGenomes(base: string, config: ExperimentConfig, top: number): Promise<string[]> {
  const skeleton = skeletonIdOf(config);
  const genomes: string[] = [];
  let cursor: string | number | null | undefined;
  do {
    const query = new URLSearchParams({ skeleton, sort: 'rating', limit: '100' });
    if (cursor !== undefined && cursor !== null) query.set('cursor', String(cursor));
    const page = await json(await request(base, `/api/solutions?${query}`), listSchema, 'listing solutions');
    for (const item of page.items) {
      if (genomes.length >= top) break;
      const detail = await json(await request(base, `/api/solutions/${item.id}`), detailSchema, `reading solution ${item.id}`);
      let candidate: ExperimentConfig;
      try {
        candidate = parseExperimentConfig(detail.config);
      } catch {
        continue;
      }
      if (skeletonIdOf(candidate) !== skeleton || candidate.observation !== config.observation || !sameNetwork(candidate, config)) continue;
      const response = await request(base, `/api/solutions/${item.id}/genome`);
      if (!response.ok) throw new ServerError(`reading the genome of solution ${item.id} failed (HTTP ${response.status})`);
      genomes.push(encodeGenome(bytesToGenome(new Uint8Array(await response.arrayBuffer()))));
    }
    cursor = page.nextCursor;
  } while (genomes.length < top && cursor !== undefined && cursor !== null);
  return genomes;
}

export interface PublishOutcome {
  fitness: number;
  accepted: boolean;
  id?: string | number;
  error?: string;
}

/** Posts solutions, each with the config that scores it, through the API with one rater token it creates; reports each one's fate. */
export async function publishSolutions(
  base: string,
  items: readonly { config: ExperimentConfig; solution: BestSolution }[],
  /** On a simulated-crowd server (experiments) the publisher is a simulated rater too. */
  options: { simulated?: boolean } = {},
): Promise<PublishOutcome[]> {
  const raterRequest: RequestInit = options.simulated
    ? { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify({ simulated: true }) }
    : { method: 'POST' };
  const rater = await json(await request(base, '/api/raters', raterRequest), raterSchema, 'creating a rater');
  const outcomes: PublishOutcome[] = [];
  for (const { config, solution } of items) {
    // The genome alone is the solution: seed genomes are not part of what it means.
    const published = { ...config, initialPopulation: [] };
    const response = await request(base, '/api/solutions', {
      method: 'POST',
      headers: { 'content-type': 'application/json', authorization: `Bearer ${rater.token}` },
      body: JSON.stringify({ config: published, genome: solution.genome, fitness: solution.fitness, generation: solution.generation, source: 'batch' }),
    });
    const body: unknown = await response.json().catch(() => undefined);
    if (response.status === 201) {
      outcomes.push({ fitness: solution.fitness, accepted: true, id: (body as { id?: string | number } | undefined)?.id });
    } else {
      const error = errorSchema.safeParse(body);
      outcomes.push({
        fitness: solution.fitness,
        accepted: false,
        error: error.success ? `${response.status} ${error.data.error.code}: ${error.data.error.message}` : `HTTP ${response.status}`,
      });
    }
  }
  return outcomes;
}
