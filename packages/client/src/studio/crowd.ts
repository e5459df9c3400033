import { bytesToBase64, parseExperimentConfig, resolveExperiment, skeletonIdOf, type ExperimentConfig } from '@crowdanim/core/schema';
import { getGenomeBytes, getSolution, listSolutions } from '../api/client';
import type { SolutionDetail } from '../api/types';

export interface CrowdSeeds {
  /** Base64 genomes, best rated first. */
  genomes: string[];
  ids: number[];
}

/**
 * Whether a solution's config can share a population with `config`: same
 * skeleton, observation, network layout and actuation. A torque genome and a
 * servo genome have the same length but their outputs mean different things
 * (a force, a target angle), so one is no seed for the other.
 */
export function compatible(config: ExperimentConfig, other: unknown): boolean {
  let parsed: ExperimentConfig;
  try {
    parsed = parseExperimentConfig(other);
  } catch {
    return false;
  }
  if (skeletonIdOf(parsed) !== skeletonIdOf(config) || parsed.observation !== config.observation) return false;
  if (parsed.control.actuation !== config.control.actuation) return false;
  const a = resolveExperiment(config);
  const b = resolveExperiment(parsed);
  if (typeof config.skeleton !== 'string' && JSON.stringify(a.skeleton) !== JSON.stringify(b.skeleton)) return false;
  return a.layout.sizes.join(':') === b.layout.sizes.join(':');
}

/**
 * The top-rated solutions of the server for the same skeleton and network
 * (GET /api/solutions?skeleton=&sort=rating&limit=100, then each one's
 * config and genome), at most `max` of them.
 */
export async function fetchCrowdSeeds(config: ExperimentConfig, max: number): Promise<CrowdSeeds> {
  const list = await listSolutions({ skeleton: skeletonIdOf(config), sort: 'rating', limit: 100 });
  const matches: SolutionDetail[] = [];
  const BATCH = 4;
  for (let i = 0; i < list.items.length && matches.length < max; i += BATCH) {
    const details = await Promise.all(list.items.slice(i, i + BATCH).map((item) => getSolution(item.id).catch(() => null)));
    for (const detail of details) {
      if (detail && matches.length < max && compatible(config, detail.config)) matches.push(detail);
    }
  }
  const layout = resolveExperiment(config).layout;
  const genomes: string[] = [];
  const ids: number[] = [];
  for (const detail of matches) {
    const bytes = await getGenomeBytes(detail.id);
    if (bytes.length !== layout.genomeLength * 4) continue;
    genomes.push(bytesToBase64(bytes));
    ids.push(detail.id);
  }
  return { genomes, ids };
}

/** A solution's config with its genome as the initial population ("Continue evolving from this"). */
export async function fetchSolutionSeed(id: number | string): Promise<{ config: Record<string, unknown>; genome: string; id: number }> {
  const [detail, bytes] = await Promise.all([getSolution(id), getGenomeBytes(id)]);
  const genome = bytesToBase64(bytes);
  const config = { ...(detail.config as Record<string, unknown>), initialPopulation: [genome] };
  return { config, genome, id: detail.id };
}
