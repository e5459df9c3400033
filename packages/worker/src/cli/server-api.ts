import { bytesToBase64, collectCrowdSeeds, type BestSolution, type CrowdSeeds, type ExperimentConfig } from '@crowdanim/core/sim';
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

async function request(base: string, path: string, init?: RequestInit, timeoutMs = 60_000): Promise<Response> {
  try {
    return await fetch(`${base}${path}`, { ...init, signal: init?.signal ? AbortSignal.any([init.signal, AbortSignal.timeout(timeoutMs)]) : AbortSignal.timeout(timeoutMs) });
  } catch (error) {
    if (init?.signal?.aborted) throw error;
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

/**
 * The server's top-rated solutions compatible with `config` (core's one
 * rule, seeds.ts), best first, at most `max`: pages through GET
 * /api/solutions?skeleton=&sort=rating following nextCursor, as the studio
 * does. `describeCrowdSeeds` says what it left out.
 */
export async function fetchCrowdSeeds(base: string, config: ExperimentConfig, max: number, options: { only?: (id: number) => boolean } = {}): Promise<CrowdSeeds> {
  return collectCrowdSeeds(
    config,
    {
      async list(skeleton, cursor, limit) {
        const query = new URLSearchParams({ skeleton, sort: 'rating', limit: String(limit) });
        if (cursor !== null) query.set('cursor', cursor);
        const page = await json(await request(base, `/api/solutions?${query}`), listSchema, 'listing solutions');
        return { items: page.items.map((item) => ({ id: Number(item.id) })), nextCursor: page.nextCursor === undefined || page.nextCursor === null ? null : String(page.nextCursor) };
      },
      async config(id) {
        return (await json(await request(base, `/api/solutions/${id}`), detailSchema, `reading solution ${id}`)).config;
      },
      async genome(id) {
        const response = await request(base, `/api/solutions/${id}/genome`);
        if (!response.ok) throw new ServerError(`reading the genome of solution ${id} failed (HTTP ${response.status})`);
        return new Uint8Array(await response.arrayBuffer());
      },
    },
    { max, ...(options.only ? { only: options.only } : {}) },
  );
}

export interface PublishOutcome {
  fitness: number;
  accepted: boolean;
  id?: string | number;
  error?: string;
}

/** Posts solutions as one rater (POST /api/raters once). */
export interface Publisher {
  publish(config: ExperimentConfig, solution: Pick<BestSolution, 'genome' | 'fitness' | 'generation'>, signal?: AbortSignal): Promise<PublishOutcome>;
}

/** A rater token to publish with; on a simulated-crowd server (experiments) the publisher is a simulated rater too. */
export async function createPublisher(base: string, options: { simulated?: boolean; signal?: AbortSignal } = {}): Promise<Publisher> {
  const raterRequest: RequestInit = options.simulated
    ? { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify({ simulated: true }) }
    : { method: 'POST' };
  if (options.signal) raterRequest.signal = options.signal;
  const rater = await json(await request(base, '/api/raters', raterRequest), raterSchema, 'creating a rater');
  return {
    async publish(config, solution, signal) {
      // The genome alone is the solution: seed genomes are not part of what it means.
      const published = { ...config, initialPopulation: [] };
      const init: RequestInit = {
        method: 'POST',
        headers: { 'content-type': 'application/json', authorization: `Bearer ${rater.token}` },
        body: JSON.stringify({ config: published, genome: solution.genome, fitness: solution.fitness, generation: solution.generation, source: 'batch' }),
      };
      if (signal) init.signal = signal;
      const response = await request(base, '/api/solutions', init);
      const body: unknown = await response.json().catch(() => undefined);
      if (response.status === 201) return { fitness: solution.fitness, accepted: true, id: (body as { id?: string | number } | undefined)?.id };
      const error = errorSchema.safeParse(body);
      return {
        fitness: solution.fitness,
        accepted: false,
        error: error.success ? `${response.status} ${error.data.error.code}: ${error.data.error.message}` : `HTTP ${response.status}`,
      };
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

const recentSchema = z.object({
  items: z.array(z.object({ id: z.int(), createdAt: z.string() }).loose()),
  nextCursor: z.string().nullable(),
});

/**
 * Which of `genomes` (base64) the server already holds, among the skeleton's
 * solutions created at or after `since` (newest first, glitch-flagged ones
 * included): genome -> solution id. For a publisher that may have died
 * between a POST and writing down its answer.
 */
export async function findPublished(base: string, skeleton: string, genomes: readonly string[], since: Date): Promise<Map<string, number>> {
  const wanted = new Set(genomes);
  const found = new Map<string, number>();
  let cursor: string | null = null;
  do {
    const query = new URLSearchParams({ skeleton, sort: 'recent', limit: '100', flagged: 'include' });
    if (cursor !== null) query.set('cursor', cursor);
    const page = await json(await request(base, `/api/solutions?${query}`), recentSchema, 'listing recent solutions');
    for (const item of page.items) {
      // A minute of slack for clocks that disagree.
      if (Date.parse(item.createdAt) < since.getTime() - 60_000) return found;
      const response = await request(base, `/api/solutions/${item.id}/genome`);
      if (!response.ok) continue;
      const genome = bytesToBase64(new Uint8Array(await response.arrayBuffer()));
      if (wanted.has(genome) && !found.has(genome)) found.set(genome, item.id);
      if (found.size === wanted.size) return found;
    }
    cursor = page.nextCursor;
  } while (cursor !== null);
  return found;
}

// --- the critic -------------------------------------------------------------

/** GET /api/critic and /api/critic/:id (core's CriticReport); `model` is checked apart with criticModelSchema, for a message that names its field. */
export const criticReportSchema = z
  .object({
    id: z.int(),
    createdAt: z.string(),
    ratings: z.number(),
    solutions: z.number(),
    metrics: z.object({ auc: z.number().nullable(), accuracy: z.number() }).loose(),
    model: z.unknown(),
  })
  .loose();
export type CriticReportBody = z.infer<typeof criticReportSchema>;

/** GET /api/critic/status (core's CriticStatus), the parts a client reads. */
export const criticStatusSchema = z
  .object({
    critic: z.object({ id: z.int() }).loose().nullable(),
    retrain: z
      .object({
        enabled: z.boolean(),
        everyRatings: z.number(),
        minSolutions: z.number(),
        minVotes: z.number(),
        labelledSolutions: z.number(),
        ratingsSinceLast: z.number(),
        solutionsNeeded: z.number(),
        ratingsNeeded: z.number(),
        running: z.boolean(),
      })
      .loose(),
    lastTraining: z.unknown(),
  })
  .loose();
export type CriticStatusBody = z.infer<typeof criticStatusSchema>;

/** POST /api/admin/critic/retrain (core's CriticTraining). */
export const criticTrainingSchema = z
  .object({
    id: z.int(),
    trigger: z.string(),
    outcome: z.enum(['running', 'accepted', 'rejected', 'failed']),
    reason: z.string().nullable(),
    criticId: z.int().nullable(),
    auc: z.number().nullable(),
  })
  .loose();
export type CriticTrainingBody = z.infer<typeof criticTrainingSchema>;

/** An answer of the server's own: a status and its `{ error: { code, message } }`. */
export class ServerAnswer extends Error {
  override readonly name = 'ServerAnswer';
  constructor(
    readonly status: number,
    readonly code: string,
    message: string,
  ) {
    super(message);
  }
}

async function answer<T>(base: string, path: string, schema: z.ZodType<T>, what: string, init?: RequestInit, timeoutMs?: number): Promise<T> {
  const response = await request(base, path, init, timeoutMs);
  const body: unknown = await response.json().catch(() => undefined);
  if (!response.ok) {
    const error = errorSchema.safeParse(body);
    if (error.success) throw new ServerAnswer(response.status, error.data.error.code, error.data.error.message);
    throw new ServerError(`${what} failed (HTTP ${response.status})`);
  }
  const parsed = schema.safeParse(body);
  if (!parsed.success) throw new ServerError(`${what}: unexpected answer (${parsed.error.issues.map((i) => `${i.path.join('.') || '(root)'}: ${i.message}`).join('; ')})`);
  return parsed.data;
}

/** GET {base}{path} for a critic report (path /api/critic for the newest, /api/critic/N for one); ServerAnswer 404 when there is none. */
export const fetchCriticReport = (base: string, path = '/api/critic'): Promise<CriticReportBody> => answer(base, path, criticReportSchema, `GET ${path}`);

/** The newest critic, or null before the first. */
export async function newestCritic(base: string): Promise<CriticReportBody | null> {
  try {
    return await fetchCriticReport(base);
  } catch (error) {
    if (error instanceof ServerAnswer && error.status === 404) return null;
    throw error;
  }
}

export const fetchCriticStatus = (base: string): Promise<CriticStatusBody> => answer(base, '/api/critic/status', criticStatusSchema, 'GET /api/critic/status');

/** POST /api/admin/critic/retrain: the server trains a critic now and answers once it has finished. */
export const retrainCritic = (base: string, adminToken: string): Promise<CriticTrainingBody> =>
  answer(base, '/api/admin/critic/retrain', criticTrainingSchema, 'POST /api/admin/critic/retrain', {
    method: 'POST',
    headers: { authorization: `Bearer ${adminToken}` },
  }, 30 * 60_000);

const aggregateSchema = z.object({ id: z.union([z.string(), z.number()]), votes: z.int(), average: z.number().nullable() }).loose();

/** A solution's crowd figures (GET /api/solutions/:id). */
export const fetchSolutionAggregate = (base: string, id: number | string): Promise<z.infer<typeof aggregateSchema>> =>
  answer(base, `/api/solutions/${id}`, aggregateSchema, `reading solution ${id}`);

const statsSchema = z.object({ simulation: z.boolean().optional() }).loose();

/** Whether the server hosts a simulated crowd (CROWDANIM_SIMULATION=1: it admits simulated raters only). */
export async function isSimulationServer(base: string): Promise<boolean> {
  return (await answer(base, '/api/stats', statsSchema, 'GET /api/stats')).simulation === true;
}
