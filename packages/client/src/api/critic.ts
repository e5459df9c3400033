import { criticModelSchema, type CriticModel, type CriticReport, type CriticStatus } from '@crowdanim/core/schema';
import { z } from 'zod';
import { ApiError, request } from './client';

/**
 * The crowd's naturalness critic: GET /api/critic (the newest),
 * GET /api/critic/:id and GET /api/critic/status. The answers are checked
 * with zod: the model goes into a config's `fitness.critic`, so it must be
 * exactly what core's criticModelSchema takes, and the studio shows the
 * figures as they are.
 */

const count = z.int().min(0);

const criticSummarySchema = z.object({
  id: z.int(),
  createdAt: z.string(),
  ratings: count,
  solutions: count,
  metrics: z.object({
    auc: z.number().nullable(),
    accuracy: z.number(),
    trainSamples: count,
    heldOutSamples: count,
    folds: count,
  }),
});

/** A critic as the server reports it, with its model checked by core's schema. */
export type CrowdCritic = Omit<CriticReport, 'model'> & { model: CriticModel };

export const criticReportSchema = criticSummarySchema.extend({ model: criticModelSchema }) satisfies z.ZodType<CrowdCritic>;

const criticTrainingSchema = z.object({
  id: z.int(),
  trigger: z.enum(['ratings', 'admin']),
  startedAt: z.string(),
  finishedAt: z.string().nullable(),
  outcome: z.enum(['running', 'accepted', 'rejected', 'failed']),
  reason: z.string().nullable(),
  criticId: z.int().nullable(),
  auc: z.number().nullable(),
  accuracy: z.number().nullable(),
  solutions: count,
  ratings: count,
});

export const criticStatusSchema = z.object({
  critic: criticSummarySchema.nullable(),
  retrain: z.object({
    enabled: z.boolean(),
    everyRatings: count,
    minSolutions: count,
    minVotes: count,
    labelledSolutions: count,
    ratingsSinceLast: count,
    solutionsNeeded: count,
    ratingsNeeded: count,
    running: z.boolean(),
  }),
  lastTraining: criticTrainingSchema.nullable(),
}) satisfies z.ZodType<CriticStatus>;

function checked<T>(schema: z.ZodType<T>, value: unknown, what: string): T {
  const result = schema.safeParse(value);
  if (result.success) return result.data;
  const issue = result.error.issues[0];
  const where = issue && issue.path.length > 0 ? `${issue.path.join('.')}: ` : '';
  throw new ApiError(502, 'bad_response', `${what} is not what the contract says (${where}${issue?.message ?? 'invalid'})`);
}

async function getJson(path: string, signal?: AbortSignal): Promise<unknown> {
  const response = await request(path, signal ? { signal } : {});
  return (await response.json()) as unknown;
}

export async function getCriticStatus(signal?: AbortSignal): Promise<CriticStatus> {
  return checked(criticStatusSchema, await getJson('/critic/status', signal), 'GET /api/critic/status');
}

/** The newest critic, or null before the server has trained one (404 not_found). */
export async function getNewestCritic(signal?: AbortSignal): Promise<CrowdCritic | null> {
  try {
    return checked(criticReportSchema, await getJson('/critic', signal), 'GET /api/critic');
  } catch (error) {
    if (error instanceof ApiError && error.status === 404) return null;
    throw error;
  }
}

/** A stored critic by its number (404 not_found when the server has none of that number). */
export async function getCritic(id: number, signal?: AbortSignal): Promise<CrowdCritic> {
  return checked(criticReportSchema, await getJson(`/critic/${encodeURIComponent(String(id))}`, signal), `GET /api/critic/${id}`);
}
