import { openApiDocument as contractDocument } from '@crowdanim/core/api';
import { SERVER_VERSION } from '../version.js';

/**
 * The OpenAPI 3.1 description of the HTTP API (GET /api/openapi.json),
 * made from core's contract (packages/core/src/api/routes.ts and the zod
 * schemas it names) with this server's version.
 */
export function openApiDocument(): Record<string, unknown> {
  return contractDocument({ version: SERVER_VERSION });
}
