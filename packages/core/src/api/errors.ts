import { z } from 'zod';

/**
 * Every `error.code` the server answers with, by status. A route's entry in
 * routes.ts names the ones it can give; the OpenAPI document lists them
 * under each status.
 */
export const ERROR_CODES = [
  // 400
  'invalid_request',
  'invalid_json',
  // 401
  'unauthorized',
  // 403
  'forbidden',
  'banned',
  'admin_disabled',
  'simulation_disabled',
  'simulation_server',
  // 404
  'not_found',
  // 405
  'method_not_allowed',
  // 409
  'task_used',
  'task_expired',
  'already_rated',
  'wrong_task_kind',
  // 413
  'payload_too_large',
  // 415
  'unsupported_media_type',
  // 422
  'invalid_config',
  'unknown_skeleton',
  'invalid_genome',
  'unknown_parent',
  'fitness_mismatch',
  'no_cycle',
  // 429
  'rate_limited',
  // 500
  'internal',
  // 503
  'database_unavailable',
  'server_busy',
  'resimulation_timeout',
  'resimulation_unavailable',
] as const;
export type ErrorCode = (typeof ERROR_CODES)[number];

/** The body of every non-2xx answer. */
export const errorBodySchema = z
  .object({
    error: z.object({
      code: z.enum(ERROR_CODES),
      /** For people: what was wrong and how to fix it. */
      message: z.string(),
    }),
  })
  .meta({ id: 'Error' });
