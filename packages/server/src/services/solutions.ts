import type { ComparisonScore, SolutionSource } from '@crowdanim/core/api';
import type { SolutionDetail, SolutionSummary, UploadResult } from '@crowdanim/core/schema';
import { builtInSkeletons, resolveSkeletonId, type ExperimentConfig } from '@crowdanim/core/schema';
import { aggregate, type Aggregate } from '../domain/aggregate.js';
import { wilsonInterval } from '../domain/wilson.js';
import { ApiError, badRequest, notFound, unavailable, unprocessable } from '../errors.js';
import { NO_COMPARISON, type NewSolutionRow, type SolutionListRow, type SolutionSort, type SortKey } from '../repositories/solutions.js';
import type { Store } from '../repositories/store.js';
import { ResimBusyError, ResimRejectedError, ResimTimeoutError } from '../resim/errors.js';
import type { ResimJob, ResimResult } from '../resim/pool.js';
import { criticView, LatestCriticScorer } from '../critic/margin.js';
import { checkConfig } from './config-check.js';
import { decodeCursor, encodeCursor } from './cursor.js';
import { checkUploadedGenome } from './genome-check.js';
import { drawShuffle } from './rating-loop/index.js';

/** Where a solution comes from (core's contract): the sources a client may name, and `demo`, the committed demo set's. */
export type { SolutionSource };

export interface UploadInput {
  config: unknown;
  /** Base64 of the little-endian float32 genome. */
  genome: string;
  /** The fitness the uploader computed; must equal the server's own exactly. */
  fitness: number;
  parentId?: number | undefined;
  generation?: number | undefined;
  source?: SolutionSource | undefined;
}

/** An upload that passed every check, with the server's own episode result. */
export interface VerifiedSolution {
  skeleton: string;
  network: string;
  config: ExperimentConfig;
  genome: Uint8Array;
  parentId: number | null;
  generation: number | null;
  source: SolutionSource;
  own: ResimResult;
}

export type { SolutionDetail, SolutionSummary, UploadResult };

/** Anything that re-simulates (the worker pool; tests may pass another). */
export interface Resimulator {
  run(job: ResimJob): Promise<ResimResult>;
}


export interface ListQuery {
  skeleton?: string | undefined;
  /** Keep solutions flagged as glitches (the default views leave them out). */
  flagged?: boolean | undefined;
  sort: SolutionSort;
  limit: number;
  cursor?: string | undefined;
}

const iso = (ms: number) => new Date(ms).toISOString();

/** What a config's own skeleton is called: its description ('' for a built-in skeleton, named by id). */
export function characterNameOf(config: unknown): string {
  const skeleton = (config as { skeleton?: unknown } | null)?.skeleton;
  if (skeleton === null || typeof skeleton !== 'object') return '';
  const description = (skeleton as { description?: unknown }).description;
  return typeof description === 'string' ? description.trim() : '';
}

/** The character's name in the API: its own description, else the built-in skeleton's, else the skeleton id. */
export function characterOf(row: Pick<SolutionListRow, 'character_name' | 'skeleton'>): string {
  if (row.character_name !== '') return row.character_name;
  const builtIn = builtInSkeletons[row.skeleton]?.description;
  return builtIn !== undefined && builtIn !== '' ? builtIn : row.skeleton;
}

function summary(row: SolutionListRow, glitchThreshold: number): SolutionSummary {
  return {
    id: row.id,
    skeleton: row.skeleton,
    character: characterOf(row),
    network: row.network,
    fitness: row.fitness,
    ...aggregate(row.vote_sum, row.vote_count),
    score: row.wilson_lower,
    weighted: row.weighted,
    glitchFlags: row.glitch_flags,
    flagged: row.glitch_flags >= glitchThreshold,
    comparison: comparisonOf(row),
    createdAt: iso(row.created_at),
  };
}

/** The Bradley–Terry score with its tallies; null before the first pair vote (or before the first fit that saw it). */
function comparisonOf(row: Pick<SolutionListRow, 'pair_wins' | 'pair_losses' | 'pair_ties' | 'bt_score' | 'bt_sd'>): ComparisonScore | null {
  if (row.bt_score === null || row.bt_sd === null) return null;
  return { score: row.bt_score, sd: row.bt_sd, wins: row.pair_wins, losses: row.pair_losses, ties: row.pair_ties };
}

const sortKey = (row: SolutionListRow): SortKey => ({
  wilson: row.wilson_lower,
  votes: row.vote_count,
  fitness: row.fitness,
  id: row.id,
  comparison: row.bt_score ?? NO_COMPARISON,
});

export class SolutionService {
  private readonly critic = new LatestCriticScorer();

  constructor(
    private readonly repos: Store,
    private readonly resim: Resimulator,
    private readonly now: () => number,
    /** Glitch flags that make a solution "flagged". */
    private readonly glitchThreshold = 3,
  ) {}

  /**
   * Validates, re-simulates off the event loop and stores an upload. The
   * stored fitness, terms and clip are the server's own; the claim must
   * equal the fitness exactly (core is deterministic across engines).
   */
  async upload(contributorId: string | null, input: UploadInput): Promise<UploadResult> {
    const verified = await this.verify(input);
    return this.store(contributorId, verified);
  }

  /** Validation and re-simulation: everything but storing. Throws an ApiError for a rejected upload. */
  async verify(input: UploadInput): Promise<VerifiedSolution> {
    const { config, experiment, skeletonId } = checkConfig(input.config);
    const genome = checkUploadedGenome(input.genome, experiment.layout);
    const parentId = input.parentId ?? null;
    await this.checkParent(parentId);
    const own = await this.resimulate({ config, genome });
    if (own.fitness !== input.fitness) {
      throw unprocessable(
        'fitness_mismatch',
        `the claimed fitness ${input.fitness} is not the re-simulated fitness ${own.fitness} (uploads must carry core's exact value)`,
      );
    }
    return {
      skeleton: skeletonId,
      network: experiment.layout.sizes.join(':'),
      config,
      genome,
      parentId,
      generation: input.generation ?? null,
      source: input.source ?? 'api',
      own,
    };
  }

  /** Stores a verified solution; the stored fitness, terms and clip are the server's own. */
  async store(contributorId: string | null, verified: VerifiedSolution): Promise<UploadResult> {
    await this.checkParent(verified.parentId);
    const row = await this.row(contributorId, verified);
    const id = await this.repos.solutions.insert(row);
    return { id, fitness: verified.own.fitness, terms: verified.own.terms };
  }

  /** The row a verified solution is stored as, with the newest critic's view of its clip. */
  async row(contributorId: string | null, verified: VerifiedSolution): Promise<NewSolutionRow> {
    const { own } = verified;
    const config = JSON.stringify(verified.config);
    const critic = this.critic.get(await this.repos.critics.latest());
    const view = critic ? criticView(critic.scorer, verified.config, own.clip) : undefined;
    return {
      skeleton: verified.skeleton,
      characterName: characterNameOf(verified.config),
      network: verified.network,
      fitness: own.fitness,
      source: verified.source,
      parentId: verified.parentId,
      generation: verified.generation,
      contributorId,
      createdAt: this.now(),
      shuffle: drawShuffle(),
      terms: JSON.stringify(own.terms),
      config,
      genome: verified.genome,
      clip: own.clip,
      criticMargin: view?.margin ?? 0,
      critic: critic && view ? { id: critic.id, score: view.score } : null,
    };
  }

  private async checkParent(parentId: number | null): Promise<void> {
    if (parentId !== null && !(await this.repos.solutions.exists(parentId))) {
      throw unprocessable('unknown_parent', `parentId: there is no solution ${parentId}`);
    }
  }

  private async resimulate(job: ResimJob): Promise<ResimResult> {
    try {
      return await this.resim.run(job);
    } catch (error) {
      if (error instanceof ResimTimeoutError) throw unavailable('resimulation_timeout', `${error.message}; try again later`);
      if (error instanceof ResimBusyError) throw unavailable('server_busy', error.message);
      if (error instanceof ResimRejectedError) throw unprocessable('invalid_config', error.message);
      if (error instanceof ApiError) throw error;
      throw unavailable('resimulation_unavailable', 'the re-simulation workers are not available; try again later');
    }
  }

  async get(id: number): Promise<SolutionDetail> {
    const row = await this.repos.solutions.get(id);
    if (!row) throw notFound(`no solution ${id}`);
    const children = await this.repos.solutions.children(row.id);
    // A gold check shows the tally of its gold votes, as its vote answers do, so it looks like any other solution.
    const gold = row.gold === null ? undefined : { ...aggregate(row.gold_sum, row.gold_count), score: wilsonInterval(row.gold_sum, row.gold_count).lower, weighted: null };
    return {
      ...summary(row, this.glitchThreshold),
      ...gold,
      config: JSON.parse(row.config) as unknown,
      terms: JSON.parse(row.terms) as Record<string, number>,
      hidden: row.hidden === 1,
      source: row.source as SolutionDetail['source'],
      generation: row.generation,
      parentId: row.parent_id,
      children,
      critic: row.critic_id === null || row.critic_score === null ? null : { criticId: row.critic_id, score: row.critic_score },
    };
  }

  async clip(id: number): Promise<Buffer> {
    const clip = await this.repos.solutions.clip(id);
    if (!clip) throw notFound(`no solution ${id}`);
    return clip;
  }

  async genome(id: number): Promise<Buffer> {
    const genome = await this.repos.solutions.genome(id);
    if (!genome) throw notFound(`no solution ${id}`);
    return genome;
  }

  /** One page in the sort's order; nextCursor is null on the last page. */
  async list(query: ListQuery): Promise<{ items: SolutionSummary[]; nextCursor: string | null }> {
    let after: SortKey | undefined;
    if (query.cursor !== undefined) {
      // The route's schema checked the form; a cursor of that form is a position in every sort.
      after = decodeCursor(query.cursor);
      if (!after) throw badRequest('cursor: expected wilson_votes_fitness_id, as nextCursor gives');
    }
    const skeleton = query.skeleton === undefined ? undefined : (resolveSkeletonId(query.skeleton) ?? query.skeleton);
    const filter = { skeleton, maxGlitchFlags: query.flagged ? undefined : this.glitchThreshold };
    const rows = await this.repos.solutions.list(query.sort, filter, after, query.limit + 1);
    const page = rows.slice(0, query.limit);
    const last = page[page.length - 1];
    return {
      items: page.map((row) => summary(row, this.glitchThreshold)),
      nextCursor: rows.length > query.limit && last ? encodeCursor(sortKey(last)) : null,
    };
  }
}
