import type { SolutionSort } from '@crowdanim/core/api';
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
  /** |score - 0.5| under the newest critic (0 without one). */
  criticMargin?: number;
  /** The newest critic's id and score of the clip (null without one). */
  critic?: { id: number; score: number } | null;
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
  gold: number | null;
  gold_sum: number;
  gold_count: number;
  hidden: number;
  glitch_flags: number;
  weighted: number | null;
  critic_score: number | null;
  critic_id: number | null;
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
  weighted: number | null;
  glitch_flags: number;
}

/** What the gallery's lists leave out unless asked: flagged solutions (hidden and gold ones always). */
export interface ListFilter {
  skeleton?: string | undefined;
  /** Leave out solutions with at least this many glitch flags; undefined keeps them. */
  maxGlitchFlags?: number | undefined;
}

/** The counts a vote changes, for the general (rare) form of recordVote. */
export interface VoteChange {
  /** 1 when the vote counts in the average (the solution is not gold), else 0. */
  counted: 0 | 1;
  value: 0 | 1;
  /** 1 when the task held a lease count on the solution (not a gold check). */
  lease: 0 | 1;
  glitch: 0 | 1;
}

interface QueueRow {
  id: number;
  load: number;
  shuffle: number;
}

interface ActiveQueueRow extends QueueRow {
  critic_margin: number;
}

export type { SolutionSort };

/** Keyset position after which a page starts: the sort's key columns of the last row shown. */
export type SortKey = { sort: 'rating'; wilson: number; votes: number; id: number } | { sort: 'fitness'; fitness: number; id: number } | { sort: 'recent'; id: number };

export const ORDER: Record<SolutionSort, { order: string; after: string; params: (key: SortKey) => (number | string)[] }> = {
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

export const LIST_COLUMNS = 'id, skeleton, network, fitness, vote_sum, vote_count, wilson_lower, created_at, weighted, glitch_flags';
export const DETAIL_COLUMNS =
  's.id, s.skeleton, s.network, s.fitness, s.source, s.parent_id, s.generation, s.contributor_id, s.created_at, s.vote_sum, s.vote_count, s.open_leases, s.wilson_lower, s.terms, s.gold, s.gold_sum, s.gold_count, s.hidden, s.glitch_flags, s.weighted, s.critic_score, s.critic_id';

/** What the solutions export reads: a solution row without contributor, leases or config. */
export type ExportSolutionRow = Pick<
  SolutionRow,
  | 'id'
  | 'skeleton'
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
  private readonly recordVoteStmt;
  private readonly recordVoteFlagsStmt;
  private readonly recordVoteGeneralStmt;
  private readonly pickGoldStmt;
  private readonly setGoldStmt;
  private readonly setHiddenStmt;
  private readonly setAggregatesStmt;
  private readonly setWeightedStmt;
  private readonly clearWeightedStmt;
  private readonly goldLabelsStmt;
  private readonly leaseStmt;
  private readonly releaseStmt;
  private readonly firstFewestStmt;
  private readonly fromFewestStmt;
  private activeQueue:
    | {
        first: Statement<[{ rater: string; target: number; uncertain: number; except: number }], ActiveQueueRow>;
        from: Statement<[{ rater: string; uncertain: number; load: number; margin: number; from: number; except: number }], number>;
      }
    | undefined;
  private readonly eligible: string;
  private readonly countStmt;
  private readonly completeStmt;
  private readonly exportStmt;
  private readonly listStmts = new Map<string, Statement<unknown[], SolutionListRow>>();

  constructor(private readonly db: Db) {
    this.insertStmt = db.prepare<[NewSolutionRow & { criticScore: number | null; criticId: number | null }]>(
      `INSERT INTO solutions (skeleton, network, fitness, source, parent_id, generation, contributor_id, created_at, shuffle, terms, critic_margin, critic_score, critic_id)
       VALUES (@skeleton, @network, @fitness, @source, @parentId, @generation, @contributorId, @createdAt, @shuffle, @terms, @criticMargin, @criticScore, @criticId)`,
    );
    this.insertPayloadStmt = db.prepare<[number, string, Uint8Array, Uint8Array]>(
      'INSERT INTO solution_payloads (solution_id, config, genome, clip) VALUES (?, ?, ?, ?)',
    );
    this.insertTx = db.transaction((row: NewSolutionRow): number => {
      const id = Number(this.insertStmt.run({ ...row, critic: null, criticMargin: row.criticMargin ?? 0, criticScore: row.critic?.score ?? null, criticId: row.critic?.id ?? null }).lastInsertRowid);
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
    this.recordVoteStmt = db.prepare<[number, number, number, number, number]>(
      'UPDATE solutions SET vote_sum = ?, vote_count = ?, open_leases = open_leases - 1, wilson_lower = ?, glitch_flags = glitch_flags + ? WHERE id = ?',
    );
    this.recordVoteFlagsStmt = db.prepare<[number, number, number, number, number, number, number]>(
      `UPDATE solutions SET vote_sum = ?, vote_count = ?, open_leases = open_leases - 1, wilson_lower = ?, uncertain = ?, settled = ?,
         glitch_flags = glitch_flags + ?
       WHERE id = ?`,
    );
    // A vote on a gold solution, or on a gold check's task of a solution that
    // is no longer gold: these move the load, which the common forms leave alone.
    this.recordVoteGeneralStmt = db.prepare<[VoteChange & { id: number; wilson: number; uncertain: number; settled: number }]>(
      `UPDATE solutions SET
         vote_sum = vote_sum + @counted * @value, vote_count = vote_count + @counted,
         gold_sum = gold_sum + (1 - @counted) * @value, gold_count = gold_count + (1 - @counted),
         open_leases = open_leases - @lease, load = load + @counted - @lease,
         wilson_lower = @wilson, uncertain = @uncertain, settled = @settled, glitch_flags = glitch_flags + @glitch
       WHERE id = @id`,
    );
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
    this.leaseStmt = db.prepare<[number, number]>(
      'UPDATE solutions SET open_leases = open_leases + 1, load = load + 1, shuffle = ? WHERE id = ?',
    );
    this.releaseStmt = db.prepare<[number]>('UPDATE solutions SET open_leases = open_leases - 1, load = load - 1 WHERE id = ?');
    // The queue: lowest load (votes + open leases) first; never the rater's
    // own, never one the rater already rated. Among equal loads the pick
    // starts at a random point of the shuffle order and wraps around.
    // @except: the solution of the rater's other open task (0: none), so a task fetched ahead is never the same solution.
    const eligible = `(contributor_id IS NULL OR contributor_id <> @rater) AND hidden = 0 AND id <> @except
      AND NOT EXISTS (SELECT 1 FROM ratings r WHERE r.rater_id = @rater AND r.solution_id = solutions.id)`;
    this.eligible = eligible;
    this.firstFewestStmt = db.prepare<[{ rater: string; target: number; except: number }], QueueRow>(
      `SELECT id, load, shuffle FROM solutions INDEXED BY solutions_queue
       WHERE load < @target AND gold IS NULL AND ${eligible}
       ORDER BY load, shuffle LIMIT 1`,
    );
    this.fromFewestStmt = db
      .prepare<[{ rater: string; load: number; from: number; except: number }], number>(
        `SELECT id FROM solutions INDEXED BY solutions_queue
         WHERE load = @load AND shuffle >= @from AND gold IS NULL AND ${eligible}
         ORDER BY shuffle LIMIT 1`,
      )
      .pluck();
    // Gold sets are small: a random pick among the rater's unrated ones.
    this.pickGoldStmt = db
      .prepare<[{ rater: string; except: number }], number>(
        `SELECT id FROM solutions INDEXED BY solutions_gold WHERE gold IS NOT NULL AND ${eligible} ORDER BY random() LIMIT 1`,
      )
      .pluck();
    this.countStmt = db.prepare<[], number>('SELECT count(*) FROM solutions').pluck();
    this.completeStmt = db.prepare<[number], number>('SELECT count(*) FROM solutions WHERE vote_count >= ?').pluck();
    this.exportStmt = db.prepare<[number, number], ExportSolutionRow>(
      `SELECT id, skeleton, network, fitness, source, parent_id, generation, created_at, vote_sum, vote_count, wilson_lower, terms,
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

  /**
   * Stores the counts after a vote, turning the voter's lease into it, with
   * the new standing; `flagsChanged` when uncertain or settled differ from
   * what the vote read.
   */
  recordVote(id: number, voteSum: number, voteCount: number, standing: VoteStanding, flagsChanged: boolean, glitch: 0 | 1): void {
    const changes = flagsChanged
      ? this.recordVoteFlagsStmt.run(voteSum, voteCount, standing.wilsonLower, standing.uncertain ? 1 : 0, standing.settled ? 1 : 0, glitch, id).changes
      : this.recordVoteStmt.run(voteSum, voteCount, standing.wilsonLower, glitch, id).changes;
    if (changes !== 1) throw new Error(`solution ${id} vanished while voting`);
  }

  /** Any vote (gold or counted, with or without a lease); `standing` is that of the counted votes after it. */
  recordVoteGeneral(id: number, change: VoteChange, standing: VoteStanding): void {
    const changes = this.recordVoteGeneralStmt.run({
      id,
      ...change,
      wilson: standing.wilsonLower,
      uncertain: standing.uncertain ? 1 : 0,
      settled: standing.settled ? 1 : 0,
    }).changes;
    if (changes !== 1) throw new Error(`solution ${id} vanished while voting`);
  }

  /** A random gold solution this rater may rate (not theirs, not rated, not hidden). */
  pickGold(rater: string, except = 0): number | undefined {
    return this.pickGoldStmt.get({ rater, except });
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
  pickFewest(rater: string, target: number, from: number, except = 0): number | undefined {
    const first = this.firstFewestStmt.get({ rater, target, except });
    if (!first || first.shuffle >= from) return first?.id;
    return this.fromFewestStmt.get({ rater, load: first.load, from, except }) ?? first.id;
  }

  /**
   * Creates (true) or drops (false) the active policy's queue index
   * (migration 005): it costs every lease an index write, so it exists only
   * while the active policy runs.
   */
  useActiveQueue(enabled: boolean): void {
    if (!enabled) {
      this.activeQueue = undefined;
      this.db.exec('DROP INDEX IF EXISTS solutions_active_queue');
      return;
    }
    // Migration 006 added critic_margin to the order; an index of the old shape is replaced.
    const columns = this.db.prepare<[], string>("SELECT name FROM pragma_index_info('solutions_active_queue') ORDER BY seqno").pluck().all();
    if (columns.length > 0 && columns.join(',') !== 'settled,uncertain,load,critic_margin,shuffle') this.db.exec('DROP INDEX solutions_active_queue');
    this.db.exec('CREATE INDEX IF NOT EXISTS solutions_active_queue ON solutions (settled, uncertain, load, critic_margin, shuffle)');
    const eligible = this.eligible;
    // No INDEXED BY: should a `fewest` server on the same file drop the index, these still run (slower).
    this.activeQueue = {
      first: this.db.prepare<[{ rater: string; target: number; uncertain: number; except: number }], ActiveQueueRow>(
        `SELECT id, load, critic_margin, shuffle FROM solutions
         WHERE settled = 0 AND uncertain = @uncertain AND load < @target AND gold IS NULL AND ${eligible}
         ORDER BY load, critic_margin, shuffle LIMIT 1`,
      ),
      from: this.db
        .prepare<[{ rater: string; uncertain: number; load: number; margin: number; from: number; except: number }], number>(
          `SELECT id FROM solutions
           WHERE settled = 0 AND uncertain = @uncertain AND load = @load AND critic_margin = @margin AND shuffle >= @from AND gold IS NULL AND ${eligible}
           ORDER BY shuffle LIMIT 1`,
        )
        .pluck(),
    };
  }

  /**
   * As pickFewest, among unsettled solutions that are (or are not)
   * uncertain, the critic's least sure first among equal loads (after
   * useActiveQueue(true)).
   */
  pickActive(rater: string, target: number, uncertain: boolean, from: number, except = 0): number | undefined {
    if (!this.activeQueue) throw new Error('pickActive() before useActiveQueue(true)');
    const flag = uncertain ? 1 : 0;
    const first = this.activeQueue.first.get({ rater, target, uncertain: flag, except });
    if (!first || first.shuffle >= from) return first?.id;
    return this.activeQueue.from.get({ rater, uncertain: flag, load: first.load, margin: first.critic_margin, from, except }) ?? first.id;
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
