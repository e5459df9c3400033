import type { z } from 'zod';
import { formatPath } from '../skeleton/spec.js';

/**
 * A zod error as one line, "path: message; path: message" (paths as
 * `scenarios[0].terrain.kind`), the form every 400 body, CLI message and
 * worker-protocol refusal uses. An issue at the root is named `root`
 * ("body", "query"; "(root)" by default).
 */
export function formatZodIssues(error: z.ZodError, options: { root?: string; max?: number } = {}): string {
  return error.issues
    .slice(0, options.max ?? error.issues.length)
    .map((issue) => `${issue.path.length > 0 ? formatPath(issue.path as (string | number)[]) : (options.root ?? '(root)')}: ${issue.message}`)
    .join('; ');
}
