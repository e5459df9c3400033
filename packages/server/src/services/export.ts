import { createHmac, randomBytes } from 'node:crypto';
import { aggregate } from '../domain/aggregate.js';
import type { Store } from '../repositories/store.js';
import { characterOf } from './solutions.js';

export type ExportFormat = 'csv' | 'json';
export type ExportRecord = Record<string, string | number | boolean | null | Record<string, number>>;

/** Rows read per query; the stream waits for 'drain' between chunks. */
const CHUNK = 500;

/** What the public export (GET /api/export/*) leaves out: which solutions are gold checks, and their votes. */
export interface ExportScope {
  gold: boolean;
}

export const SOLUTION_COLUMNS = [
  'id',
  'skeleton',
  'network',
  'fitness',
  'average',
  'votes',
  'good',
  'score',
  'weighted',
  'glitchFlags',
  'hidden',
  'source',
  'generation',
  'parentId',
  'createdAt',
  'terms',
  'character',
] as const;
export const VOTE_COLUMNS = ['id', 'rater', 'solutionId', 'value', 'createdAt', 'simulated', 'glitch'] as const;
/** The operator's export (pnpm crowd:export) adds the gold checks. */
export const GOLD_SOLUTION_COLUMNS = [...SOLUTION_COLUMNS, 'gold', 'goldVotes', 'goldAverage'] as const;
export const GOLD_VOTE_COLUMNS = [...VOTE_COLUMNS, 'gold'] as const;
export const PAIR_VOTE_COLUMNS = ['id', 'rater', 'left', 'right', 'choice', 'createdAt', 'simulated'] as const;
export const GOLD_PAIR_VOTE_COLUMNS = [...PAIR_VOTE_COLUMNS, 'gold'] as const;

/**
 * Everything for research, streamed in id order: solutions with their
 * aggregates (plain and reliability-weighted, glitch flags, gold status),
 * and votes (gold checks and glitch flags marked) with a pseudonymous rater (an HMAC of the rater id
 * under a per-database secret, so a rater's votes can be grouped but not
 * linked to the rater id the API hands out).
 */
export class ExportService {
  private pseudonymKey: Promise<Buffer> | undefined;

  constructor(private readonly repos: Store) {}

  /** The per-database secret, created by whichever instance asks first (insert-or-read: every instance gets the same). */
  private key(): Promise<Buffer> {
    const key = (this.pseudonymKey ??= this.repos.meta.getOrInsert('export_pseudonym_key', randomBytes(32).toString('hex')).then((hex) => Buffer.from(hex, 'hex')));
    key.catch(() => (this.pseudonymKey = undefined));
    return key;
  }

  async pseudonym(raterId: string): Promise<string> {
    return createHmac('sha256', await this.key()).update(raterId).digest('hex').slice(0, 16);
  }

  /**
   * Solutions after `afterId`, at most one chunk, as export records; empty
   * at the end. Without `scope.gold`, gold checks are left out (a rater
   * must not be able to look them up).
   */
  async solutionChunk(afterId: number, scope: ExportScope = { gold: false }): Promise<{ records: ExportRecord[]; lastId: number }> {
    const records: ExportRecord[] = [];
    let lastId = afterId;
    for (const row of await this.repos.solutions.exportChunk(afterId, CHUNK)) {
      lastId = row.id;
      if (!scope.gold && row.gold !== null) continue;
      records.push({
        id: row.id,
        skeleton: row.skeleton,
        character: characterOf(row),
        network: row.network,
        fitness: row.fitness,
        ...aggregate(row.vote_sum, row.vote_count),
        score: row.wilson_lower,
        weighted: row.weighted,
        glitchFlags: row.glitch_flags,
        hidden: row.hidden === 1,
        ...(scope.gold
          ? { gold: row.gold === null ? null : row.gold === 1 ? 'good' : 'poor', goldVotes: row.gold_count, goldAverage: row.gold_count > 0 ? row.gold_sum / row.gold_count : null }
          : {}),
        source: row.source,
        generation: row.generation,
        parentId: row.parent_id,
        createdAt: new Date(row.created_at).toISOString(),
        terms: JSON.parse(row.terms) as Record<string, number>,
      });
    }
    return { records, lastId };
  }

  /** Votes after `afterId`; without `scope.gold`, votes on gold checks are left out. */
  async voteChunk(afterId: number, scope: ExportScope = { gold: false }): Promise<{ records: ExportRecord[]; lastId: number }> {
    const key = await this.key();
    const records: ExportRecord[] = [];
    let lastId = afterId;
    for (const row of await this.repos.ratings.exportChunk(afterId, CHUNK)) {
      lastId = row.id;
      if (!scope.gold && row.gold === 1) continue;
      records.push({
        id: row.id,
        rater: createHmac('sha256', key).update(row.rater_id).digest('hex').slice(0, 16),
        solutionId: row.solution_id,
        value: row.value,
        createdAt: new Date(row.created_at).toISOString(),
        simulated: row.simulated === 1,
        glitch: row.glitch === 1,
        ...(scope.gold ? { gold: row.gold === 1 } : {}),
      });
    }
    return { records, lastId };
  }

  /** Pair votes after `afterId`, the rater under the same pseudonym as in the votes; without `scope.gold`, votes on gold pairs are left out. */
  async pairVoteChunk(afterId: number, scope: ExportScope = { gold: false }): Promise<{ records: ExportRecord[]; lastId: number }> {
    const key = await this.key();
    const records: ExportRecord[] = [];
    let lastId = afterId;
    for (const row of await this.repos.pairVotes.exportChunk(afterId, CHUNK)) {
      lastId = Number(row.id);
      if (!scope.gold && row.gold === 1) continue;
      records.push({
        id: Number(row.id),
        rater: createHmac('sha256', key).update(row.rater_id).digest('hex').slice(0, 16),
        left: Number(row.left_id),
        right: Number(row.right_id),
        choice: row.choice,
        createdAt: new Date(Number(row.created_at)).toISOString(),
        simulated: row.simulated === 1,
        ...(scope.gold ? { gold: row.gold === 1 } : {}),
      });
    }
    return { records, lastId };
  }
}

function csvField(value: ExportRecord[string] | undefined): string {
  if (value === null || value === undefined) return '';
  const text = typeof value === 'object' ? JSON.stringify(value) : String(value);
  return /[",\n\r]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

export function csvLine(columns: readonly string[], record: ExportRecord | undefined): string {
  return `${columns.map((c) => (record ? csvField(record[c]) : c)).join(',')}\r\n`;
}
