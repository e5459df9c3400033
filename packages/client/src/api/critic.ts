import { criticReportSchema, criticStatusSchema } from '@crowdanim/core/api';
import { criticModelSchema, formatZodIssues, type CriticModel, type CriticReport, type CriticStatus } from '@crowdanim/core/schema';
import type { z } from 'zod';
import { ApiError, getCriticAnswer, getCriticStatusAnswer, getNewestCriticAnswer } from './client';

/**
 * The crowd's naturalness critic: GET /api/critic (the newest),
 * GET /api/critic/:id and GET /api/critic/status. The answers are checked
 * with the contract's schemas, and the model with core's criticModelSchema:
 * it goes into a config's `fitness.critic`, so it must be exactly what a
 * run takes, and the studio shows the figures as they are.
 */

/** A critic as the server reports it, with its model checked by core's schema. */
export type CrowdCritic = Omit<CriticReport, 'model'> & { model: CriticModel };

function checked<T>(schema: z.ZodType<T>, value: unknown, what: string): T {
  const result = schema.safeParse(value);
  if (result.success) return result.data;
  throw new ApiError(502, 'bad_response', `${what} is not what the contract says (${formatZodIssues(result.error, { max: 1 })})`);
}

/** The contract's critic report with its model held to what a run takes. */
const crowdCriticSchema = criticReportSchema.extend({ model: criticModelSchema }) satisfies z.ZodType<CrowdCritic>;

const crowdCritic = (report: CriticReport, what: string): CrowdCritic => checked(crowdCriticSchema, report, what);

export async function getCriticStatus(signal?: AbortSignal): Promise<CriticStatus> {
  return checked(criticStatusSchema, await getCriticStatusAnswer(signal), 'GET /api/critic/status');
}

/** The newest critic, or null before the server has trained one (404 not_found). */
export async function getNewestCritic(signal?: AbortSignal): Promise<CrowdCritic | null> {
  const report = await getNewestCriticAnswer(signal);
  return report === null ? null : crowdCritic(report, 'GET /api/critic');
}

/** A stored critic by its number (404 not_found when the server has none of that number). */
export async function getCritic(id: number, signal?: AbortSignal): Promise<CrowdCritic> {
  return crowdCritic(await getCriticAnswer(id, signal), `GET /api/critic/${id}`);
}
