import type { Statement } from 'better-sqlite3';
import type { Db } from '../db/open.js';
import type { VoteStanding } from '../domain/wilson.js';

export interface NewSolutionRow {
  skeleton: string;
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
}

/** A solution without its BLOBs. */
export interface SolutionRow {
  id: number;
  skeleton: string;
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
}

export interface SolutionListRow {
  id: number;
  skeleton: string;
  network: string;
  fitness: number;
  vote_sum: number;
  vote_count: number;
  wilson_lower: number;
  created_at: number;
}

interface QueueRow {
  id: number;
  load: number;
  shuffle: number;
}

export type SolutionSort = 'rating' | 'fitness' | 'recent';
export const SOLUTION_SORTS = ['rating', 'fitness', 'recent'] as const satisfies readonly SolutionSort[];

/** Keyset position after which a page starts: the sort's key columns of the last row shown. */
export type SortKey = { sort: 'rating'; wilson: number; votes: number; id: number } | { sort: 'fitness'; fitness: number; id: number } | { sort: 'recent'; id: number };

const ORDER: Record<SolutionSort, { order: string; after: string; params: (key: SortKey) => (number | string)[] }> = {
  rating: {
    order: 'wilson_lower DESC, vote_count DESC, id DESC',
    after: '(wilson_lower, vote_count, id) < (?, ?, ?)',
    params: (k) => (k.sort === 'rating' ? [k.wilson, k.votes, k.id] : []),
  },
  fitness: {
    order: 'fitness DESC, id DESC',
    after: '(fitness, id) < (?, ?)',
    params: (k) => (k.sort === 'fitness' ? [k.fitness, k.id] : []),
  },
  recent: { order: 'id DESC', after: 'id < ?', params: (k) => [k.id] },
};

const LIST_COLUMNS = 'id, skeleton, network, fitness, vote_sum, vote_count, wilson_lower, created_at';
const DETAIL_COLUMNS =
  's.id, s.skeleton, s.network, s.fitness, s.source, s.parent_id, s.generation, s.contributor_id, s.created_at, s.vote_sum, s.vote_count, s.open_leases, s.wilson_lower, s.terms';

/** What the solutions export reads: a solution row without contributor, leases or config. */
export type ExportSolutionRow = Pick<
  SolutionRow,
  'id' | 'skeleton' | 'network' | 'fitness' | 'source' | 'parent_id' | 'generation' | 'created_at' | 'vote_sum' | 'vote_count' | 'wilson_lower' | 'terms'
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
  private readonly recordVoteStmt;
  private readonly recordVoteFlagsStmt;
  private readonly leaseStmt;
  private readonly releaseStmt;
  private readonly firstFewestStmt;
  private readonly fromFewestStmt;
  private readonly firstActiveStmt;
  private readonly fromActiveStmt;
  private readonly countStmt;
  private readonly completeStmt;
  private readonly exportStmt;
  private readonly listStmts = new Map<string, Statement<unknown[], SolutionListRow>>();

  constructor(private readonly db: Db) {
    this.insertStmt = db.prepare<[NewSolutionRow]>(
      `INSERT INTO solutions (skeleton, network, fitness, source, parent_id, generation, contributor_id, created_at, shuffle, terms)
       VALUES (@skeleton, @network, @fitness, @source, @parentId, @generation, @contributorId, @createdAt, @shuffle, @terms)`,
    );
    this.insertPayloadStmt = db.prepare<[number, string, Uint8Array, Uint8Array]>(
      'INSERT INTO solution_payloads (solution_id, config, genome, clip) VALUES (?, ?, ?, ?)',
    );
    this.insertTx = db.transaction((row: NewSolutionRow): number => {
      const id = Number(this.insertStmt.run(row).lastInsertRowid);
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
    // Two forms: the flags of the active-policy queue change rarely, and an
    // UPDATE that does not SET them leaves that index alone.
    this.recordVoteStmt = db.prepare<[number, number, number, number]>(
      'UPDATE solutions SET vote_sum = ?, vote_count = ?, open_leases = open_leases - 1, wilson_lower = ? WHERE id = ?',
    );
    this.recordVoteFlagsStmt = db.prepare<[number, number, number, number, number, number]>(
      `UPDATE solutions SET vote_sum = ?, vote_count = ?, open_leases = open_leases - 1, wilson_lower = ?, uncertain = ?, settled = ?
       WHERE id = ?`,
    );
    this.leaseStmt = db.prepare<[number, number]>(
      'UPDATE solutions SET open_leases = open_leases + 1, load = load + 1, shuffle = ? WHERE id = ?',
    );
    this.releaseStmt = db.prepare<[number]>('UPDATE solutions SET open_leases = open_leases - 1, load = load - 1 WHERE id = ?');
    // The queue: lowest load (votes + open leases) first; never the rater's
    // own, never one the rater already rated. Among equal loads the pick
    // starts at a random point of the shuffle order and wraps around.
    const eligible = `(contributor_id IS NULL OR contributor_id <> @rater)
      AND NOT EXISTS (SELECT 1 FROM ratings r WHERE r.rater_id = @rater AND r.solution_id = solutions.id)`;
    this.firstFewestStmt = db.prepare<[{ rater: string; target: number }], QueueRow>(
      `SELECT id, load, shuffle FROM solutions INDEXED BY solutions_queue
       WHERE load < @target AND ${eligible}
       ORDER BY load, shuffle LIMIT 1`,
    );
    this.fromFewestStmt = db
      .prepare<[{ rater: string; load: number; from: number }], number>(
        `SELECT id FROM solutions INDEXED BY solutions_queue
         WHERE load = @load AND shuffle >= @from AND ${eligible}
         ORDER BY shuffle LIMIT 1`,
      )
      .pluck();
    this.firstActiveStmt = db.prepare<[{ rater: string; target: number; uncertain: number }], QueueRow>(
      `SELECT id, load, shuffle FROM solutions INDEXED BY solutions_active_queue
       WHERE settled = 0 AND uncertain = @uncertain AND load < @target AND ${eligible}
       ORDER BY load, shuffle LIMIT 1`,
    );
    this.fromActiveStmt = db
      .prepare<[{ rater: string; uncertain: number; load: number; from: number }], number>(
        `SELECT id FROM solutions INDEXED BY solutions_active_queue
         WHERE settled = 0 AND uncertain = @uncertain AND load = @load AND shuffle >= @from AND ${eligible}
         ORDER BY shuffle LIMIT 1`,
      )
      .pluck();
    this.countStmt = db.prepare<[], number>('SELECT count(*) FROM solutions').pluck();
    this.completeStmt = db.prepare<[number], number>('SELECT count(*) FROM solutions WHERE vote_count >= ?').pluck();
    this.exportStmt = db.prepare<[number, number], ExportSolutionRow>(
      `SELECT id, skeleton, network, fitness, source, parent_id, generation, created_at, vote_sum, vote_count, wilson_lower, terms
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

  /**
   * Stores the counts after a vote, turning the voter's lease into it, with
   * the new standing; `flagsChanged` when uncertain or settled differ from
   * what the vote read.
   */
  recordVote(id: number, voteSum: number, voteCount: number, standing: VoteStanding, flagsChanged: boolean): void {
    const changes = flagsChanged
      ? this.recordVoteFlagsStmt.run(voteSum, voteCount, standing.wilsonLower, standing.uncertain ? 1 : 0, standing.settled ? 1 : 0, id).changes
      : this.recordVoteStmt.run(voteSum, voteCount, standing.wilsonLower, id).changes;
    if (changes !== 1) throw new Error(`solution ${id} vanished while voting`);
  }

  /** One more open lease; its tie-break key is redrawn. */
  lease(id: number, shuffle: number): void {
    this.leaseStmt.run(shuffle, id);
  }

  releaseLease(id: number): void {
    this.releaseStmt.run(id);
  }

  /**
   * The eligible solution with the lowest load, the tie among equal loads
   * broken by starting at the random point `from` of the shuffle order.
   */
  pickFewest(rater: string, target: number, from: number): number | undefined {
    const first = this.firstFewestStmt.get({ rater, target });
    if (!first || first.shuffle >= from) return first?.id;
    return this.fromFewestStmt.get({ rater, load: first.load, from }) ?? first.id;
  }

  /** As pickFewest, among unsettled solutions that are (or are not) uncertain. */
  pickActive(rater: string, target: number, uncertain: boolean, from: number): number | undefined {
    const flag = uncertain ? 1 : 0;
    const first = this.firstActiveStmt.get({ rater, target, uncertain: flag });
    if (!first || first.shuffle >= from) return first?.id;
    return this.fromActiveStmt.get({ rater, uncertain: flag, load: first.load, from }) ?? first.id;
  }

  list(sort: SolutionSort, skeleton: string | undefined, after: SortKey | undefined, limit: number): SolutionListRow[] {
    const statement = this.listStatement(sort, skeleton !== undefined, after !== undefined);
    const params: (string | number)[] = [];
    if (skeleton !== undefined) params.push(skeleton);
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

  /** Rows with id > afterId, in id order; iterated, never loaded whole. */
  iterateForExport(afterId: number, limit: number): IterableIterator<ExportSolutionRow> {
    return this.exportStmt.iterate(afterId, limit);
  }

  private listStatement(sort: SolutionSort, bySkeleton: boolean, paged: boolean): Statement<unknown[], SolutionListRow> {
    const key = `${sort}:${bySkeleton}:${paged}`;
    let statement = this.listStmts.get(key);
    if (!statement) {
      const where = [bySkeleton ? 'skeleton = ?' : '', paged ? ORDER[sort].after : ''].filter(Boolean);
      statement = this.db.prepare<unknown[], SolutionListRow>(
        `SELECT ${LIST_COLUMNS} FROM solutions ${where.length > 0 ? `WHERE ${where.join(' AND ')}` : ''} ORDER BY ${ORDER[sort].order} LIMIT ?`,
      );
      this.listStmts.set(key, statement);
    }
    return statement;
  }
}
