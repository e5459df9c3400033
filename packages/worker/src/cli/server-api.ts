/**
 * The worker's calls to a crowd server (the batch tool's publish and
 * seed-from, the crowd loop, the simulated crowd, the experiments), all
 * through core's typed client with every answer checked against the
 * contract. Failures are core's ApiError: `status` 0 with code `network`
 * when the server cannot be reached, the server's status and code when it
 * answered with an error.
 */
import { ApiError, checkResponse, createApiClient, type ApiClient, type CriticReport, type CriticStatus, type CriticTraining, type SolutionDetail } from '@crowdanim/core/api';
import { bytesToBase64, collectCrowdSeeds, type BestSolution, type CrowdSeeds, type ExperimentConfig } from '@crowdanim/core/sim';

export { ApiError };

/** A failure of the server's (down, or an error answer) that a CLI reports with exit code 1, naming what it was doing. */
export class ServerError extends Error {
  override readonly name = 'ServerError';
}

/** The server answered with an error body (not: could not be reached, or broke the contract). */
export const isServerAnswer = (error: unknown): error is ApiError => error instanceof ApiError && error.status >= 400 && error.code !== 'bad_response';

/** "the server answered 404 not_found: ..." or the unreachable server's message. */
export function describeServerError(error: ApiError): string {
  return error.status >= 400 && error.code !== 'bad_response' ? `the server answered ${error.status} ${error.code}: ${error.message}` : error.message;
}

/** A client of the server at `base` (http://host:port), checking answers against the contract. */
export const serverClient = (base: string, token?: string): ApiClient => createApiClient({ baseUrl: base, token, check: checkResponse });

/**
 * The server's top-rated solutions compatible with `config` (core's one
 * rule, seeds.ts), best first, at most `max`: pages through GET
 * /api/solutions?skeleton=&sort=rating following nextCursor, as the studio
 * does. `describeCrowdSeeds` says what it left out.
 */
export async function fetchCrowdSeeds(
  base: string,
  config: ExperimentConfig,
  max: number,
  options: { only?: (id: number) => boolean; sort?: 'rating' | 'comparison' } = {},
): Promise<CrowdSeeds> {
  const api = serverClient(base);
  return collectCrowdSeeds(
    config,
    {
      list: (skeleton, cursor, limit) => api.listSolutions({ skeleton, sort: options.sort ?? 'rating', limit, cursor: cursor ?? undefined }),
      config: async (id) => (await api.solution(id)).config,
      genome: (id) => api.genome(id),
    },
    { max, ...(options.only ? { only: options.only } : {}) },
  );
}

export interface PublishOutcome {
  fitness: number;
  accepted: boolean;
  id?: number;
  error?: string;
}

/** Posts solutions as one rater (POST /api/raters once). */
export interface Publisher {
  publish(config: ExperimentConfig, solution: Pick<BestSolution, 'genome' | 'fitness' | 'generation'>, signal?: AbortSignal): Promise<PublishOutcome>;
}

/** A rater token to publish with; on a simulated-crowd server (experiments) the publisher is a simulated rater too. */
export async function createPublisher(base: string, options: { simulated?: boolean; signal?: AbortSignal } = {}): Promise<Publisher> {
  const anonymous = serverClient(base);
  const rater = await anonymous.createRater(options.simulated ? { simulated: true } : undefined, { signal: options.signal });
  const api = anonymous.withToken(rater.token);
  return {
    async publish(config, solution, signal) {
      // The genome alone is the solution: seed genomes are not part of what it means.
      const published = { ...config, initialPopulation: [] };
      try {
        const result = await api.upload({ config: published, genome: solution.genome, fitness: solution.fitness, generation: solution.generation, source: 'batch' }, { signal });
        return { fitness: solution.fitness, accepted: true, id: result.id };
      } catch (error) {
        if (!isServerAnswer(error)) throw error;
        return { fitness: solution.fitness, accepted: false, error: `${error.status} ${error.code}: ${error.message}` };
      }
    },
  };
}

/** Posts solutions, each with the config that scores it, through the API with one rater token it creates; reports each one's fate. */
export async function publishSolutions(
  base: string,
  items: readonly { config: ExperimentConfig; solution: BestSolution }[],
  /** On a simulated-crowd server (experiments) the publisher is a simulated rater too. */
  options: { simulated?: boolean } = {},
): Promise<PublishOutcome[]> {
  const publisher = await createPublisher(base, options);
  const outcomes: PublishOutcome[] = [];
  for (const { config, solution } of items) outcomes.push(await publisher.publish(config, solution));
  return outcomes;
}

/**
 * Which of `genomes` (base64) the server already holds, among the skeleton's
 * solutions created at or after `since` (newest first, glitch-flagged ones
 * included): genome -> solution id. For a publisher that may have died
 * between a POST and writing down its answer.
 */
export async function findPublished(base: string, skeleton: string, genomes: readonly string[], since: Date): Promise<Map<string, number>> {
  const api = serverClient(base);
  const wanted = new Set(genomes);
  const found = new Map<string, number>();
  for await (const item of api.eachSolution({ skeleton, sort: 'recent', flagged: true })) {
    // A minute of slack for clocks that disagree.
    if (Date.parse(item.createdAt) < since.getTime() - 60_000) return found;
    let genome: string;
    try {
      genome = bytesToBase64(await api.genome(item.id));
    } catch (error) {
      if (isServerAnswer(error)) continue;
      throw error;
    }
    if (wanted.has(genome) && !found.has(genome)) found.set(genome, item.id);
    if (found.size === wanted.size) return found;
  }
  return found;
}

/** The newest critic (`id` null) or a stored one; ApiError 404 when there is none. */
export async function fetchCriticReport(base: string, id: number | null = null): Promise<CriticReport> {
  const api = serverClient(base);
  if (id !== null) return api.critic(id);
  const newest = await api.newestCritic();
  if (newest === null) throw new ApiError(404, 'not_found', 'no critic trained yet');
  return newest;
}

/** The newest critic, or null before the first. */
export const newestCritic = (base: string): Promise<CriticReport | null> => serverClient(base).newestCritic();

export const fetchCriticStatus = (base: string): Promise<CriticStatus> => serverClient(base).criticStatus();

/** POST /api/admin/critic/retrain: the server trains a critic now and answers once it has finished. */
export const retrainCritic = (base: string, adminToken: string): Promise<CriticTraining> => serverClient(base, adminToken).admin.retrainCritic();

/** A solution's crowd figures (GET /api/solutions/:id). */
export const fetchSolutionAggregate = (base: string, id: number): Promise<SolutionDetail> => serverClient(base).solution(id);

/** Whether the server hosts a simulated crowd (CROWDANIM_SIMULATION=1: it admits simulated raters only). */
export async function isSimulationServer(base: string): Promise<boolean> {
  return (await serverClient(base).stats()).simulation;
}
