/**
 * Seeding a run from the crowd: which stored solutions can share a
 * population with a config, and how the top-rated ones are gathered from a
 * server. One rule for every client (the studio, `pnpm batch --seed-from`,
 * `pnpm crowd:loop`); pure: the caller passes the HTTP calls in.
 */
import { parseExperimentConfig, resolveExperiment, skeletonIdOf, type ExperimentConfig } from '../config/experiment.js';
import { bytesToBase64, bytesToGenome } from '../controller/genome.js';

/**
 * Why a stored solution is no seed for a config, in the order the rule
 * checks: `config` (its config does not parse), `skeleton` (another
 * skeleton id, or a custom skeleton with other content), `observation`,
 * `network` (other layer sizes), `actuation` (a torque genome and a servo
 * genome have the same length but their outputs mean different things: a
 * force, a target angle), `genome` (the stored genome does not fit the
 * network or holds a non-finite value).
 */
export const SEED_MISMATCHES = ['config', 'skeleton', 'observation', 'network', 'actuation', 'genome'] as const;
export type SeedMismatch = (typeof SEED_MISMATCHES)[number];

/** JSON with sorted keys, so two equal specs compare equal whatever their key order. */
function canonical(value: unknown): string {
  if (Array.isArray(value)) return `[${value.map(canonical).join(',')}]`;
  if (value !== null && typeof value === 'object') {
    const record = value as Record<string, unknown>;
    return `{${Object.keys(record)
      .sort()
      .filter((key) => record[key] !== undefined)
      .map((key) => `${JSON.stringify(key)}:${canonical(record[key])}`)
      .join(',')}}`;
  }
  return JSON.stringify(value);
}

/**
 * Why `other` (a stored solution's config, unparsed) cannot seed a run of
 * `config`, or null when it can: same skeleton (a custom skeleton on either
 * side must have the same content, not only the same id), observation,
 * network layout and actuation. Run settings (population, seed, optimiser,
 * fitness, servo gain, clock) do not matter.
 */
export function seedMismatch(config: ExperimentConfig, other: unknown): Exclude<SeedMismatch, 'genome'> | null {
  let parsed: ExperimentConfig;
  try {
    parsed = parseExperimentConfig(other);
  } catch {
    return 'config';
  }
  if (skeletonIdOf(parsed) !== skeletonIdOf(config)) return 'skeleton';
  const mine = resolveExperiment(config);
  const theirs = resolveExperiment(parsed);
  if ((typeof config.skeleton !== 'string' || typeof parsed.skeleton !== 'string') && canonical(mine.skeleton) !== canonical(theirs.skeleton)) return 'skeleton';
  if (parsed.observation !== config.observation) return 'observation';
  if (mine.layout.sizes.join(':') !== theirs.layout.sizes.join(':')) return 'network';
  if (parsed.control.actuation !== config.control.actuation) return 'actuation';
  return null;
}

/** Whether a stored solution's config can share a population with `config` (seedMismatch is null). */
export const compatibleSeed = (config: ExperimentConfig, other: unknown): boolean => seedMismatch(config, other) === null;

/** What a stored genome's bytes say against the config's network: null when they fit. */
export function genomeMismatch(config: ExperimentConfig, bytes: Uint8Array): 'genome' | null {
  if (bytes.length !== resolveExperiment(config).layout.genomeLength * 4) return 'genome';
  return bytesToGenome(bytes).every((v) => Number.isFinite(v)) ? null : 'genome';
}

/** The HTTP calls the gathering needs (GET /api/solutions?skeleton=&sort=rating, /api/solutions/:id, /api/solutions/:id/genome). */
export interface CrowdSeedSource {
  /** One page of the skeleton's solutions, best rated first; `cursor` null for the first page. */
  list(skeleton: string, cursor: string | null, limit: number): Promise<{ items: readonly { id: number }[]; nextCursor: string | null }>;
  /** A solution's stored config. */
  config(id: number): Promise<unknown>;
  /** A solution's stored genome (little-endian float32 bytes). */
  genome(id: number): Promise<Uint8Array>;
}

/** Listing page size (the API's maximum). */
export const CROWD_SEED_PAGE = 100;
/** At most this many listed solutions are examined, compatible or not. */
export const CROWD_SEED_MAX_SCANNED = 500;
/** Solution details read at once. */
const PARALLEL = 4;

export interface CrowdSeedOptions {
  /** Compatible genomes wanted. */
  max: number;
  /** Cap on the listed solutions examined (default CROWD_SEED_MAX_SCANNED). */
  maxScanned?: number;
  /** Only these listed solutions are candidates (e.g. a loop's own publications); others are passed over, uncounted. */
  only?: (id: number) => boolean;
}

export interface CrowdSeeds {
  /** Base64 genomes of the compatible solutions, best rated first. */
  genomes: string[];
  /** Their solution ids, in the same order. */
  ids: number[];
  /** Top-rated solutions examined (compatible or not). */
  examined: number;
  /** Examined solutions left out, by reason. */
  leftOut: Partial<Record<SeedMismatch, number>>;
  /** The listing had more, but the scan stopped at the cap before finding `max`. */
  capped: boolean;
}

/**
 * The server's top-rated solutions compatible with `config`, best first:
 * follows the listing's nextCursor page by page until `max` compatible
 * genomes are found, the list ends, or `maxScanned` solutions were examined.
 */
export async function collectCrowdSeeds(config: ExperimentConfig, source: CrowdSeedSource, options: CrowdSeedOptions): Promise<CrowdSeeds> {
  const maxScanned = options.maxScanned ?? CROWD_SEED_MAX_SCANNED;
  const skeleton = skeletonIdOf(config);
  const result: CrowdSeeds = { genomes: [], ids: [], examined: 0, leftOut: {}, capped: false };
  const leave = (reason: SeedMismatch) => (result.leftOut[reason] = (result.leftOut[reason] ?? 0) + 1);
  let cursor: string | null = null;
  if (options.max <= 0) return result;
  for (;;) {
    const page = await source.list(skeleton, cursor, CROWD_SEED_PAGE);
    const candidates = page.items.filter((item) => options.only?.(item.id) ?? true);
    let next = 0;
    while (next < candidates.length && result.genomes.length < options.max && result.examined < maxScanned) {
      // A few details at once, never more than could still be needed.
      const batch = candidates.slice(next, next + Math.min(PARALLEL, options.max - result.genomes.length, maxScanned - result.examined));
      next += batch.length;
      const reasons = await Promise.all(batch.map(async (item) => seedMismatch(config, await source.config(item.id))));
      for (const [k, item] of batch.entries()) {
        result.examined++;
        const reason = reasons[k]!;
        if (reason !== null) {
          leave(reason);
          continue;
        }
        const bytes = await source.genome(item.id);
        if (genomeMismatch(config, bytes) !== null) {
          leave('genome');
          continue;
        }
        result.genomes.push(bytesToBase64(bytes));
        result.ids.push(item.id);
      }
    }
    if (result.genomes.length >= options.max) break;
    if (result.examined >= maxScanned) {
      result.capped = next < candidates.length || page.nextCursor !== null;
      break;
    }
    cursor = page.nextCursor;
    if (cursor === null) break;
  }
  return result;
}

const REASON_WORDS: Record<SeedMismatch, string> = {
  config: 'unreadable config',
  skeleton: 'other skeleton',
  observation: 'other observation',
  network: 'other network',
  actuation: 'other actuation',
  genome: 'unusable genome',
};

/**
 * The gathering in one sentence, e.g. "3 compatible of 7 top-rated; left
 * out 4: 2 other network, 1 other actuation, 1 other observation".
 */
export function describeCrowdSeeds(seeds: CrowdSeeds): string {
  const out = seeds.examined - seeds.genomes.length;
  const reasons = (Object.entries(seeds.leftOut) as [SeedMismatch, number][])
    .filter(([, n]) => n > 0)
    .sort((a, b) => b[1] - a[1] || SEED_MISMATCHES.indexOf(a[0]) - SEED_MISMATCHES.indexOf(b[0]))
    .map(([reason, n]) => `${n} ${REASON_WORDS[reason]}`);
  return (
    `${seeds.genomes.length} compatible of ${seeds.examined} top-rated` +
    (out > 0 ? `; left out ${out}: ${reasons.join(', ')}` : '') +
    (seeds.capped ? `; stopped after examining ${seeds.examined}` : '')
  );
}

/**
 * The initial population of a run seeded from the crowd: the compatible
 * genomes first (best rated first), then the config's own initial genomes,
 * each once, at most `population` of them.
 */
export function seededPopulation(config: ExperimentConfig, seeds: readonly string[]): string[] {
  return [...new Set([...seeds, ...config.initialPopulation])].slice(0, config.population);
}
