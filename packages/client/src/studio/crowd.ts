import { bytesToBase64, collectCrowdSeeds, compatibleSeed, seededPopulation, type CrowdSeeds, type ExperimentConfig } from '@crowdanim/core/schema';
import { getGenomeBytes, getSolution, listSolutions } from '../api/client';
import { skeletonTemplate } from './form-model';

export type { CrowdSeeds } from '@crowdanim/core/schema';

/**
 * Whether a solution's config can share a population with `config`: core's
 * one rule (seedMismatch): same skeleton (a custom one by content),
 * observation, network layout and actuation. A torque genome and a servo
 * genome have the same length but their outputs mean different things (a
 * force, a target angle), so one is no seed for the other.
 */
export const compatible = (config: ExperimentConfig, other: unknown): boolean => compatibleSeed(config, other);

/**
 * The top-rated solutions of the server compatible with `config`, best
 * first, at most `max` of them: core's collectCrowdSeeds over this
 * client's API calls (GET /api/solutions?skeleton=&sort=rating&limit=100,
 * following nextCursor; each one's config and genome), as `pnpm batch
 * --seed-from` does it. `describeCrowdSeeds(seeds)` says what was left out.
 */
export function fetchCrowdSeeds(config: ExperimentConfig, max: number): Promise<CrowdSeeds> {
  return collectCrowdSeeds(
    config,
    {
      list: async (skeleton, cursor, limit) => listSolutions({ skeleton, sort: 'rating', limit, cursor: cursor ?? undefined }),
      // A solution that cannot be read counts as one whose config is unreadable.
      config: (id) => getSolution(id).then((detail) => detail.config, () => undefined),
      genome: (id) => getGenomeBytes(id),
    },
    { max },
  );
}

/** The initial population of a run seeded from the crowd: the crowd's genomes first, then the config's own, each once. */
export const crowdSeededPopulation = (config: ExperimentConfig, seeds: CrowdSeeds): string[] => seededPopulation(config, seeds.genomes);

/** A solution's config with its genome as the initial population ("Continue evolving from this"). */
/**
 * "Use this character": a solution's skeleton as custom SkeletonSpec JSON
 * for the studio's editor (a built-in one as its spec, under a new id so
 * that a changed copy is not mistaken for the built-in), with its name.
 */
export async function fetchSolutionCharacter(id: number | string): Promise<{ id: number; name: string; skeletonJson: string }> {
  const detail = await getSolution(id);
  const skeleton = (detail.config as { skeleton?: unknown }).skeleton;
  const skeletonJson = typeof skeleton === 'object' && skeleton !== null ? JSON.stringify(skeleton, null, 2) : skeletonTemplate(typeof skeleton === 'string' ? skeleton : detail.skeleton);
  return { id: detail.id, name: detail.character, skeletonJson };
}

export async function fetchSolutionSeed(id: number | string): Promise<{ config: Record<string, unknown>; genome: string; id: number }> {
  const [detail, bytes] = await Promise.all([getSolution(id), getGenomeBytes(id)]);
  const genome = bytesToBase64(bytes);
  const config = { ...(detail.config as Record<string, unknown>), initialPopulation: [genome] };
  return { config, genome, id: detail.id };
}
