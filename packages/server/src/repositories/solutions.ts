import type { SolutionSort } from '@crowdanim/core/api';
import type { Statement } from 'better-sqlite3';
import type { Db } from '../db/open.js';
import type { VoteStanding } from '../domain/wilson.js';

export interface NewSolutionRow {
  skeleton: string;
  /** The config's own skeleton's description ('' for a built-in, the default). */
  characterName?: string;
  network: string;
  fitness: number;
  source: string;
  parentId: number | null;
  generation: number | null;
  contributorId: string | null;
  createdAt: number;
  shuffle: number;
  terms: string;
  config: string;
  genome: Uint8Array;
  clip: Uint8Array;
  /** |score - 0.5| under the newest critic (0 without one). */
  criticMargin?: number;
  /** The newest critic's id and score of the clip (null without one). */
  critic?: { id: number; score: number } | null;
}

/** A solution without its BLOBs. */
export interface SolutionRow {
  id: number;
  skeleton: string;
  character_name: string;
  network: string;
  fitness: number;
  source: string;
  parent_id: number | null;
  generation: number | null;
  contributor_id: string | null;
  created_at: number;
  vote_sum: number;
  vote_count: number;
  open_leases: number;
  wilson_lower: number;
  terms: string;
  config: string;
  gold: number | null;
  gold_sum: number;
  gold_count: number;
  hidden: number;
  glitch_flags: number;
  weighted: number | null;
  critic_score: number | null;
  critic_id: number | null;
  pair_wins: number;
  pair_losses: number;
  pair_ties: number;
  bt_score: number | null;
  bt_sd: number | null;
}

export interface SolutionListRow {
  id: number;
  skeleton: string;
  character_name: string;
  network: string;
  fitness: number;
  vote_sum: number;
  vote_count: number;
  wilson_lower: number;
  created_at: number;
  weighted: number | null;
  glitch_flags: number;
  pair_wins: number;
  pair_losses: number;
  pair_ties: number;
  bt_score: number | null;
  bt_sd: number | null;
}

/** What the gallery's lists leave out unless asked: flagged solutions (hidden and gold ones always). */
export interface ListFilter {
  skeleton?: string | undefined;
  /** Leave out solutions with at least this many glitch flags; undefined keeps them. */
  maxGlitchFlags?: number | undefined;
}

export type { SolutionSort };

/** Keyset position after which a page starts: the key columns of every sort, from the last row shown. */
export interface SortKey {
  wilson: number;
  votes: number;
  fitness: number;
  id: number;
  /** The Bradley–Terry score, NO_COMPARISON without one. */
  comparison: number;
}

/** The comparison sort's key of a solution without pair votes: after every scored one (scores are log-odds, far above). */
export const NO_COMPARISON = -1e9;

export const ORDER: Record<SolutionSort, { order: string; after: string; params: (key: SortKey) => (number | string)[] }> = {
  rating: {
    order: 'wilson_lower DESC, vote_count DESC, id DESC',
    after: '(wilson_lower, vote_count, id) < (?, ?, ?)',
    params: (k) => [k.wilson, k.votes, k.id],
  },
  fitness: {
    order: 'fitness DESC, id DESC',
    after: '(fitness, id) < (?, ?)',
    params: (k) => [k.fitness, k.id],
  },
  recent: { order: 'id DESC', after: 'id < ?', params: (k) => [k.id] },
  // COALESCE: NULLs sort last in both engines (PostgreSQL puts them first in DESC).
  comparison: {
    order: `COALESCE(bt_score, ${NO_COMPARISON}) DESC, id DESC`,
    after: `(COALESCE(bt_score, ${NO_COMPARISON}), id) < (?, ?)`,
    params: (k) => [k.comparison, k.id],
  },
};

export const LIST_COLUMNS =
  'id, skeleton, character_name, network, fitness, vote_sum, vote_count, wilson_lower, created_at, weighted, glitch_flags, pair_wins, pair_losses, pair_ties, bt_score, bt_sd';
export const DETAIL_COLUMNS =
  's.id, s.skeleton, s.character_name, s.network, s.fitness, s.source, s.parent_id, s.generation, s.contributor_id, s.created_at, s.vote_sum, s.vote_count, s.open_leases, s.wilson_lower, s.terms, s.gold, s.gold_sum, s.gold_count, s.hidden, s.glitch_flags, s.weighted, s.critic_score, s.critic_id, s.pair_wins, s.pair_losses, s.pair_ties, s.bt_score, s.bt_sd';

/** What the solutions export reads: a solution row without contributor, leases or config. */
export type ExportSolutionRow = Pick<
  SolutionRow,
  | 'id'
  | 'skeleton'
  | 'character_name'
  | 'network'
  | 'fitness'
  | 'source'
  | 'parent_id'
  | 'generation'
  | 'created_at'
  | 'vote_sum'
  | 'vote_count'
  | 'wilson_lower'
  | 'terms'
  | 'weighted'
  | 'glitch_flags'
  | 'gold'
  | 'gold_sum'
  | 'gold_count'
  | 'hidden'
>;

export class SolutionsRepository {
  private readonly insertStmt;
  private readonly existsStmt;
  private readonly detailStmt;
  private readonly clipStmt;
  private readonly genomeStmt;
  private readonly childrenStmt;
  private readonly insertPayloadStmt;
  private readonly insertTx;
  private readonly setGoldStmt;
  private readonly setHiddenStmt;
  private readonly setAggregatesStmt;
  private readonly setWeightedStmt;
  private readonly clearWeightedStmt;
  private readonly goldLabelsStmt;
  private readonly countStmt;
  private readonly completeStmt;
  private readonly exportStmt;
  private readonly listStmts = new Map<string, Statement<unknown[], SolutionListRow>>();

  constructor(private readonly db: Db) {
    this.insertStmt = db.prepare<[NewSolutionRow & { criticScore: number | null; criticId: number | null }]>(
      `INSERT INTO solutions (skeleton, character_name, network, fitness, source, parent_id, generation, contributor_id, created_at, shuffle, terms, critic_margin, critic_score, critic_id)
       VALUES (@skeleton, @characterName, @network, @fitness, @source, @parentId, @generation, @contributorId, @createdAt, @shuffle, @terms, @criticMargin, @criticScore, @criticId)`,
    );
    this.insertPayloadStmt = db.prepare<[number, string, Uint8Array, Uint8Array]>(
      'INSERT INTO solution_payloads (solution_id, config, genome, clip) VALUES (?, ?, ?, ?)',
    );
    this.insertTx = db.transaction((row: NewSolutionRow): number => {
      const id = Number(this.insertStmt.run({ ...row, characterName: row.characterName ?? '', critic: null, criticMargin: row.criticMargin ?? 0, criticScore: row.critic?.score ?? null, criticId: row.critic?.id ?? null }).lastInsertRowid);
      this.insertPayloadStmt.run(id, row.config, row.genome, row.clip);
      return id;
    });
    this.existsStmt = db.prepare<[number], number>('SELECT 1 FROM solutions WHERE id = ?').pluck();
    this.detailStmt = db.prepare<[number], SolutionRow>(
      `SELECT ${DETAIL_COLUMNS}, p.config FROM solutions s JOIN solution_payloads p ON p.solution_id = s.id WHERE s.id = ?`,
    );
    this.clipStmt = db.prepare<[number], Buffer>('SELECT clip FROM solution_payloads WHERE solution_id = ?').pluck();
    this.genomeStmt = db.prepare<[number], Buffer>('SELECT genome FROM solution_payloads WHERE solution_id = ?').pluck();
    this.childrenStmt = db.prepare<[number], number>('SELECT id FROM solutions WHERE parent_id = ? ORDER BY id').pluck();
    this.setGoldStmt = db.prepare<[number | null, number]>('UPDATE solutions SET gold = ? WHERE id = ?');
    this.setHiddenStmt = db.prepare<[number, number]>('UPDATE solutions SET hidden = ? WHERE id = ?');
    this.setAggregatesStmt = db.prepare<[{ id: number; sum: number; count: number; goldSum: number; goldCount: number; wilson: number; uncertain: number; settled: number }]>(
      `UPDATE solutions SET vote_sum = @sum, vote_count = @count, gold_sum = @goldSum, gold_count = @goldCount,
         load = @count + open_leases, wilson_lower = @wilson, uncertain = @uncertain, settled = @settled
       WHERE id = @id`,
    );
    this.setWeightedStmt = db.prepare<[number | null, number, number | null]>('UPDATE solutions SET weighted = ? WHERE id = ? AND weighted IS NOT ?');
    this.clearWeightedStmt = db.prepare<[]>('UPDATE solutions SET weighted = NULL WHERE weighted IS NOT NULL');
    this.goldLabelsStmt = db.prepare<[], [number, number]>('SELECT id, gold FROM solutions INDEXED BY solutions_gold WHERE gold IS NOT NULL').raw();
    this.countStmt = db.prepare<[], number>('SELECT count(*) FROM solutions').pluck();
    this.completeStmt = db.prepare<[number], number>('SELECT count(*) FROM solutions WHERE vote_count >= ?').pluck();
    this.exportStmt = db.prepare<[number, number], ExportSolutionRow>(
      `SELECT id, skeleton, character_name, network, fitness, source, parent_id, generation, created_at, vote_sum, vote_count, wilson_lower, terms,
         weighted, glitch_flags, gold, gold_sum, gold_count, hidden
       FROM solutions WHERE id > ? ORDER BY id LIMIT ?`,
    );
  }

  /** Inserts the solution and its payload (one transaction); returns the id. */
  insert(row: NewSolutionRow): number {
    return this.insertTx(row);
  }

  exists(id: number): boolean {
    return this.existsStmt.get(id) !== undefined;
  }

  get(id: number): SolutionRow | undefined {
    return this.detailStmt.get(id);
  }

  clip(id: number): Buffer | undefined {
    return this.clipStmt.get(id);
  }

  genome(id: number): Buffer | undefined {
    return this.genomeStmt.get(id);
  }

  children(id: number): number[] {
    return this.childrenStmt.all(id);
  }

  /** Known class: 1 good, 0 poor, null not gold. */
  setGold(id: number, gold: 0 | 1 | null): void {
    this.setGoldStmt.run(gold, id);
  }

  setHidden(id: number, hidden: boolean): void {
    this.setHiddenStmt.run(hidden ? 1 : 0, id);
  }

  /** Stores recounted aggregates (after a change of gold status). */
  setAggregates(id: number, counted: { sum: number; count: number }, gold: { sum: number; count: number }, standing: VoteStanding): void {
    this.setAggregatesStmt.run({
      id,
      sum: counted.sum,
      count: counted.count,
      goldSum: gold.sum,
      goldCount: gold.count,
      wilson: standing.wilsonLower,
      uncertain: standing.uncertain ? 1 : 0,
      settled: standing.settled ? 1 : 0,
    });
  }

  /** The weighted estimate from a fit (only rows whose value changes are written). */
  setWeighted(id: number, weighted: number | null): void {
    this.setWeightedStmt.run(weighted, id, weighted);
  }

  clearWeighted(): void {
    this.clearWeightedStmt.run();
  }

  /** Every gold solution's class. */
  goldLabels(): Map<number, 0 | 1> {
    return new Map(this.goldLabelsStmt.all().map(([id, gold]) => [id, gold === 1 ? 1 : 0]));
  }

  /** A page of the gallery: never hidden or gold solutions; flagged ones only when the filter keeps them. */
  list(sort: SolutionSort, filter: ListFilter, after: SortKey | undefined, limit: number): SolutionListRow[] {
    const { skeleton, maxGlitchFlags } = filter;
    const statement = this.listStatement(sort, skeleton !== undefined, maxGlitchFlags !== undefined, after !== undefined);
    const params: (string | number)[] = [];
    if (skeleton !== undefined) params.push(skeleton);
    if (maxGlitchFlags !== undefined) params.push(maxGlitchFlags);
    if (after !== undefined) params.push(...ORDER[sort].params(after));
    params.push(limit);
    return statement.all(...params);
  }

  count(): number {
    return this.countStmt.get()!;
  }

  /** Solutions with at least `target` votes. */
  countComplete(target: number): number {
    return this.completeStmt.get(target)!;
  }

  /** At most `limit` rows with id > afterId, in id order (the export reads the table in such chunks). */
  exportChunk(afterId: number, limit: number): ExportSolutionRow[] {
    return this.exportStmt.all(afterId, limit);
  }

  private listStatement(sort: SolutionSort, bySkeleton: boolean, unflagged: boolean, paged: boolean): Statement<unknown[], SolutionListRow> {
    const key = `${sort}:${bySkeleton}:${unflagged}:${paged}`;
    let statement = this.listStmts.get(key);
    if (!statement) {
      const where = ['hidden = 0 AND gold IS NULL', bySkeleton ? 'skeleton = ?' : '', unflagged ? 'glitch_flags < ?' : '', paged ? ORDER[sort].after : ''].filter(Boolean);
      statement = this.db.prepare<unknown[], SolutionListRow>(
        `SELECT ${LIST_COLUMNS} FROM solutions WHERE ${where.join(' AND ')} ORDER BY ${ORDER[sort].order} LIMIT ?`,
      );
      this.listStmts.set(key, statement);
    }
    return statement;
  }
}
