import type { SkeletonLook } from './skeletons';

/**
 * A config's own skeleton (an object, not a built-in's id), validated by
 * core's parseSkeletonSpec; null when the config has none or it is invalid.
 * Core's schema entry (zod) is imported only here and only when needed, so
 * the pages that draw built-in skeletons never load it.
 */
export async function customSkeleton(config: unknown): Promise<SkeletonLook | null> {
  const skeleton = (config as { skeleton?: unknown } | undefined)?.skeleton;
  if (skeleton === null || typeof skeleton !== 'object') return null;
  const { parseSkeletonSpec } = await import('@crowdanim/core/schema');
  try {
    return parseSkeletonSpec(skeleton);
  } catch {
    return null;
  }
}
