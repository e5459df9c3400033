import {
  builtInSkeletons,
  experimentConfigSchema,
  formatPath,
  resolveExperiment,
  type ExperimentConfig,
  type ResolvedExperiment,
} from '@crowdanim/core/schema';
import { unprocessable } from '../errors.js';

export interface CheckedConfig {
  /** The parsed config as stored: every default filled, initialPopulation dropped (it plays no part in an episode). */
  config: ExperimentConfig;
  experiment: ResolvedExperiment;
  skeletonId: string;
}

/** Sorted-key JSON, to compare a user's spec with a built-in one. */
function canonical(value: unknown): string {
  return JSON.stringify(value, (_key, v: unknown) =>
    v !== null && typeof v === 'object' && !Array.isArray(v)
      ? Object.fromEntries(Object.entries(v as Record<string, unknown>).sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0)))
      : v,
  );
}

/**
 * Validates an uploaded config with core's schema and bounds. 422
 * `unknown_skeleton` for a skeleton name core does not know, 422
 * `invalid_config` for anything else, naming each field. A whole
 * SkeletonSpec whose id is a built-in id must be that built-in exactly
 * (it is then stored by id): a changed skeleton needs its own id, so stored
 * solutions never change meaning.
 */
export function checkConfig(input: unknown): CheckedConfig {
  const parsed = experimentConfigSchema.safeParse(input);
  if (!parsed.success) {
    const issues = parsed.error.issues;
    const unknownSkeleton = issues.find((i) => i.path.length === 1 && i.path[0] === 'skeleton' && i.message.startsWith('unknown skeleton'));
    if (unknownSkeleton) {
      throw unprocessable(
        'unknown_skeleton',
        `config.skeleton: ${unknownSkeleton.message} (built-in: ${Object.keys(builtInSkeletons).join(', ')})`,
      );
    }
    const lines = issues.slice(0, 10).map((i) => `${formatPath(['config', ...(i.path as (string | number)[])])}: ${i.message}`);
    throw unprocessable('invalid_config', lines.join('; '));
  }
  let config: ExperimentConfig = { ...parsed.data, initialPopulation: [] };
  if (typeof config.skeleton !== 'string') {
    const builtIn = builtInSkeletons[config.skeleton.id];
    if (builtIn) {
      if (canonical(builtIn) !== canonical(config.skeleton)) {
        throw unprocessable(
          'invalid_config',
          `config.skeleton: "${config.skeleton.id}" is a built-in skeleton id but this spec differs from it; give a changed skeleton its own id (e.g. a new version)`,
        );
      }
      config = { ...config, skeleton: builtIn.id };
    }
  }
  const experiment = resolveExperiment(config);
  const skeletonId = typeof config.skeleton === 'string' ? config.skeleton : config.skeleton.id;
  return { config, experiment, skeletonId };
}
