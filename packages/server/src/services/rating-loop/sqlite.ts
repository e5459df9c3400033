import { SqliteError, type Statement } from 'better-sqlite3';
import { GroupCommit } from '../../db/group-commit.js';
import type { Db } from '../../db/open.js';
import type { PairChoice, PairVoteResult, RatingLoop, RatingLoopSettings, Task, VoteResult } from './contract.js';
import {
  assertKind,
  choosePartner,
  drawsPair,
  FIRST_CANDIDATES,
  PARTNER_CANDIDATES,
  pairOutcome,
  placeSides,
  type PairCandidate,
} from './pair-rules.js';
import { TASK_FOR_VOTE_COLUMNS, type TaskForVote, type TaskRow } from './rows.js';
import {
  alreadyRated,
  assertReleasable,
  assertVotable,
  drawShuffle,
  drawsGold,
  eligibleSql,
  openLimit,
  pairEligibleSql,
  openTaskToGive,
  POLICY_QUEUES,
  releaseFreesLease,
  SweepSchedule,
  voteEffect,
  type AssignmentQueue,
} from './rules.js';

interface QueueRow {
  id: number;
  load: number;
  shuffle: number;
  critic_margin: number;
}

type Except = { except: number; except2: number };

/** A queue's two statements: its lowest eligible row, and the first at that load from a point of the shuffle order. */
interface QueueStatements {
  first: Statement<[{ rater: string; target: number } & Except], QueueRow>;
  from: Statement<[{ rater: string; load: number; margin: number; from: number } & Except], number>;
}

/** A pair's first side as the pick reads it. */
interface PairFirstRow extends PairCandidate {
  skeleton: string;
}

/**
 * The rating loop on SQLite: every lease and vote is a unit of one group
 * commit (db/group-commit.ts) over synchronous prepared statements, so
 * concurrent requests share commits, and the promise settles once the unit
 * is durable. One process owns the database file, so its own sequence of
 * units is the only order there is: no locks are needed.
 */
export class SqliteRatingLoop implements RatingLoop {
  readonly writes: GroupCommit;
  readonly tasks;
  readonly ratings;
  private readonly schedule = new SweepSchedule();
  private readonly statements;
  private readonly queues: { queue: AssignmentQueue; statements: QueueStatements }[];

  constructor(
    db: Db,
    private readonly settings: RatingLoopSettings,
    private readonly now: () => number,
    /** Called inside each vote's unit (the reliability fit marks itself stale). */
    private readonly onVote: () => void = () => {},
  ) {
    this.writes = new GroupCommit(db);
    // A sweep that was rolled back must run again, from the next unit on.
    this.writes.onRollback(() => this.schedule.forget());
    this.statements = prepareStatements(db);
    prepareQueueIndex(db, settings.assignment === 'active');
    this.queues = POLICY_QUEUES[settings.assignment].map((queue) => ({ queue, statements: prepareQueue(db, queue) }));
    this.tasks = {
      assign: (raterId: string, ahead = false, pairs = false): Promise<Task | undefined> => this.writes.run(() => this.assignUnit(raterId, this.now(), ahead, pairs)),
      release: (raterId: string, taskId: number): Promise<void> => this.writes.run(() => this.releaseUnit(raterId, taskId)),
    };
    this.ratings = {
      vote: (raterId: string, taskId: number, value: 0 | 1, glitch = false): Promise<VoteResult> =>
        this.writes.run(() => this.voteUnit(raterId, taskId, value, glitch, this.now())),
      votePair: (raterId: string, taskId: number, choice: PairChoice): Promise<PairVoteResult> =>
        this.writes.run(() => this.votePairUnit(raterId, taskId, choice, this.now())),
    };
  }

  private assignUnit(raterId: string, now: number, ahead: boolean, pairs: boolean): Task | undefined {
    const s = this.statements;
    if (this.schedule.due(now)) {
      for (const task of s.releaseExpired.all(now)) this.freeLease(task);
      this.schedule.swept(s.nextExpiry.get() ?? undefined);
    }
    const open = openTaskToGive(s.openForRater[pairs ? 'any' : 'single'][openLimit(ahead)].all(raterId, now), ahead);
    if (open.given) return taskAnswer(open.given);
    const except = { except: open.except, except2: open.except2 };
    const expiresAt = now + this.settings.leaseMs;
    if (drawsPair(this.settings.pairShare, pairs)) {
      const pair = this.assignPair(raterId, now, expiresAt, except);
      if (pair) return pair;
    }
    const solutionId = this.pick(raterId, except);
    if (solutionId === undefined) return undefined;
    this.schedule.leased(expiresAt);
    const goldId = drawsGold(this.settings.goldRate) ? s.pickGold.get({ rater: raterId, ...except }) : undefined;
    if (goldId !== undefined) return { taskId: Number(s.insertTask.run(raterId, goldId, now, expiresAt, 1, null).lastInsertRowid), solutionId: goldId, expiresAt };
    const taskId = Number(s.insertTask.run(raterId, solutionId, now, expiresAt, 0, null).lastInsertRowid);
    s.lease.run(drawShuffle(), solutionId);
    return { taskId, solutionId, expiresAt };
  }

  /** Hands a task's lease counts back (an expired or released task): a single task's load, or a pair's pair loads. */
  private freeLease(task: Pick<TaskRow, 'solution_id' | 'gold' | 'other_solution_id'>): void {
    if (!releaseFreesLease(task)) return;
    const s = this.statements;
    if (task.other_solution_id === null) {
      s.releaseLease.run(task.solution_id);
      return;
    }
    s.releasePairLease.run(task.solution_id);
    s.releasePairLease.run(task.other_solution_id);
  }

  /**
   * A new pair task, or undefined when no pair is left for the rater: the
   * lowest pair loads first, each with its most informative partner
   * (pair-rules.ts); with the gold share, a gold pair of that skeleton
   * instead (a poor gold against a good one) while real work is left.
   */
  private assignPair(raterId: string, now: number, expiresAt: number, except: Except): Task | undefined {
    const s = this.statements;
    const target = this.settings.targetVotes;
    const firsts = s.pairFirsts.all({ rater: raterId, target, from: drawShuffle(), ...except });
    for (const first of firsts) {
      const partner = choosePartner(first, s.pairPartners.all({ rater: raterId, target, a: first.id, skeleton: first.skeleton, ...except }));
      if (!partner) continue;
      this.schedule.leased(expiresAt);
      const gold = drawsGold(this.settings.goldRate) ? this.pickGoldPair(raterId, first.skeleton, except) : undefined;
      const sides = gold ?? placeSides(first.id, partner.id);
      const taskId = Number(s.insertTask.run(raterId, sides.left, now, expiresAt, gold ? 1 : 0, sides.right).lastInsertRowid);
      if (!gold) {
        s.pairLease.run(drawShuffle(), sides.left);
        s.pairLease.run(drawShuffle(), sides.right);
      }
      return { taskId, solutionId: sides.left, otherSolutionId: sides.right, expiresAt };
    }
    return undefined;
  }

  /** A poor gold and a good gold of one skeleton that the rater has not compared, in a random order; undefined when there is none. */
  private pickGoldPair(raterId: string, skeleton: string, except: Except): { left: number; right: number } | undefined {
    const s = this.statements;
    const golds = s.pairGolds.all({ rater: raterId, skeleton, ...except });
    for (const poor of golds.filter((g) => g.gold === 0)) {
      for (const good of golds.filter((g) => g.gold === 1)) {
        if (s.compared.get({ rater: raterId, a: poor.id, b: good.id }) === undefined) return placeSides(poor.id, good.id);
      }
    }
    return undefined;
  }

  /** The first queue's pick that has one: its lowest load, the tie broken at a random point of the shuffle order. */
  private pick(rater: string, except: Except): number | undefined {
    const from = drawShuffle();
    for (const { statements } of this.queues) {
      const first = statements.first.get({ rater, target: this.settings.targetVotes, ...except });
      if (!first) continue;
      if (first.shuffle >= from) return first.id;
      return statements.from.get({ rater, load: first.load, margin: first.critic_margin, from, ...except }) ?? first.id;
    }
    return undefined;
  }

  private releaseUnit(raterId: string, taskId: number): void {
    const s = this.statements;
    const task = s.getTask.get(taskId);
    // A task released early is no longer open, so the expiry sweep leaves it alone.
    if (assertReleasable(task, raterId, taskId) && s.releaseTask.run(taskId).changes === 1 && task) this.freeLease(task);
  }

  private voteUnit(raterId: string, taskId: number, value: 0 | 1, glitch: boolean, now: number): VoteResult {
    const s = this.statements;
    const task = s.forVote.get(taskId);
    assertVotable(task, raterId, taskId, now);
    assertKind(task, 'single');
    const effect = voteEffect(task, value);
    try {
      s.insertRating.run(raterId, task.solution_id, taskId, value, now, this.settings.simulation ? 1 : 0, effect.goldVote ? 1 : 0, glitch ? 1 : 0);
    } catch (error) {
      if (error instanceof SqliteError && error.code === 'SQLITE_CONSTRAINT_UNIQUE') throw alreadyRated(task.solution_id);
      throw error;
    }
    if (s.markUsed.run(taskId).changes !== 1) throw new Error(`task ${taskId} changed state during the vote`);
    const glitchFlag = glitch ? 1 : 0;
    const { standing } = effect;
    let changes: number;
    if (!effect.goldVote && effect.leaseHeld) {
      // The common vote: a lease turns into a vote, the load is unchanged.
      changes = effect.flagsChanged
        ? s.recordVoteFlags.run(effect.voteSum, effect.voteCount, standing.wilsonLower, standing.uncertain ? 1 : 0, standing.settled ? 1 : 0, glitchFlag, task.solution_id).changes
        : s.recordVote.run(effect.voteSum, effect.voteCount, standing.wilsonLower, glitchFlag, task.solution_id).changes;
    } else {
      changes = s.recordVoteGeneral.run({
        id: task.solution_id,
        counted: effect.counted,
        value,
        lease: effect.leaseHeld ? 1 : 0,
        glitch: glitchFlag,
        wilson: standing.wilsonLower,
        uncertain: standing.uncertain ? 1 : 0,
        settled: standing.settled ? 1 : 0,
      }).changes;
    }
    if (changes !== 1) throw new Error(`solution ${task.solution_id} vanished while voting`);
    this.onVote();
    return { solutionId: task.solution_id, ...effect.shown };
  }

  private votePairUnit(raterId: string, taskId: number, choice: PairChoice, now: number): PairVoteResult {
    const s = this.statements;
    const task = s.getTask.get(taskId);
    assertVotable(task, raterId, taskId, now);
    assertKind(task, 'pair');
    const left = task.solution_id;
    const right = task.other_solution_id!;
    s.insertPairVote.run(raterId, taskId, left, right, choice, now, this.settings.simulation ? 1 : 0, task.gold === 1 ? 1 : 0);
    if (s.markUsed.run(taskId).changes !== 1) throw new Error(`task ${taskId} changed state during the vote`);
    this.onVote();
    if (task.gold === 1) return { kind: 'pair', left: tallyOf(left, s.tally.get(left)), right: tallyOf(right, s.tally.get(right)) };
    const outcome = pairOutcome(choice);
    const leftTally = s.recordPair.get(outcome.left.wins, outcome.left.losses, outcome.left.ties, left);
    const rightTally = s.recordPair.get(outcome.right.wins, outcome.right.losses, outcome.right.ties, right);
    return { kind: 'pair', left: tallyOf(left, leftTally), right: tallyOf(right, rightTally) };
  }
}

interface TallyRow {
  pair_wins: number;
  pair_losses: number;
  pair_ties: number;
}

function tallyOf(solutionId: number, row: TallyRow | undefined) {
  if (!row) throw new Error(`solution ${solutionId} vanished while voting`);
  return { solutionId, wins: row.pair_wins, losses: row.pair_losses, ties: row.pair_ties };
}

/** An open task as the lease answers it. */
function taskAnswer(task: TaskRow): Task {
  const answer: Task = { taskId: task.id, solutionId: task.solution_id, expiresAt: task.expires_at };
  if (task.other_solution_id !== null) answer.otherSolutionId = task.other_solution_id;
  return answer;
}

function prepareStatements(db: Db) {
  // One statement per limit: with LIMIT a bound parameter SQLite sorts through a general sorter, about 5x slower (40 against 8 µs).
  const openForRater = (limit: 1 | 2, pairs: boolean) =>
    db.prepare<[string, number], TaskRow>(
      `SELECT * FROM tasks INDEXED BY tasks_open_by_rater
       WHERE rater_id = ? AND used = 0 AND released = 0 AND expires_at > ?${pairs ? '' : ' AND other_solution_id IS NULL'} ORDER BY id LIMIT ${limit}`,
    );
  const pairEligible = pairEligibleSql('@rater', '@except', '@except2');
  return {
    releaseExpired: db.prepare<[number], Pick<TaskRow, 'solution_id' | 'gold' | 'other_solution_id'>>(
      'UPDATE tasks INDEXED BY tasks_open_by_rater SET released = 1 WHERE used = 0 AND released = 0 AND expires_at <= ? RETURNING solution_id, gold, other_solution_id',
    ),
    nextExpiry: db.prepare<[], number | null>('SELECT min(expires_at) FROM tasks INDEXED BY tasks_open_by_rater WHERE used = 0 AND released = 0').pluck(),
    // `single`: a client that cannot show pairs is not given the rater's open pair tasks.
    openForRater: { any: { 1: openForRater(1, true), 2: openForRater(2, true) }, single: { 1: openForRater(1, false), 2: openForRater(2, false) } },
    insertTask: db.prepare<[string, number, number, number, 0 | 1, number | null]>(
      'INSERT INTO tasks (rater_id, solution_id, issued_at, expires_at, gold, other_solution_id) VALUES (?, ?, ?, ?, ?, ?)',
    ),
    getTask: db.prepare<[number], TaskRow>('SELECT * FROM tasks WHERE id = ?'),
    releaseTask: db.prepare<[number]>('UPDATE tasks SET released = 1 WHERE id = ? AND used = 0 AND released = 0'),
    forVote: db.prepare<[number], TaskForVote>(`SELECT ${TASK_FOR_VOTE_COLUMNS} FROM tasks t JOIN solutions s ON s.id = t.solution_id WHERE t.id = ?`),
    markUsed: db.prepare<[number]>('UPDATE tasks SET used = 1 WHERE id = ? AND used = 0 AND released = 0'),
    insertRating: db.prepare<[string, number, number, 0 | 1, number, 0 | 1, 0 | 1, 0 | 1]>(
      'INSERT INTO ratings (rater_id, solution_id, task_id, value, created_at, simulated, gold, glitch) VALUES (?, ?, ?, ?, ?, ?, ?, ?)',
    ),
    lease: db.prepare<[number, number]>('UPDATE solutions SET open_leases = open_leases + 1, load = load + 1, shuffle = ? WHERE id = ?'),
    releaseLease: db.prepare<[number]>('UPDATE solutions SET open_leases = open_leases - 1, load = load - 1 WHERE id = ?'),
    // Gold sets are small: a random pick among the rater's unrated ones.
    pickGold: db
      .prepare<[{ rater: string } & Except], number>(
        `SELECT id FROM solutions INDEXED BY solutions_gold WHERE gold IS NOT NULL AND ${eligibleSql('@rater', '@except', '@except2')} ORDER BY random() LIMIT 1`,
      )
      .pluck(),
    // Pairs. The first sides: the lowest pair loads, ties from a random point of the shuffle order.
    pairFirsts: db.prepare<[{ rater: string; target: number; from: number } & Except], PairFirstRow>(
      `SELECT id, skeleton, parent_id, pair_load, bt_score, bt_sd, critic_score FROM solutions
       WHERE gold IS NULL AND pair_load < @target AND ${pairEligible}
       ORDER BY pair_load, shuffle < @from, shuffle LIMIT ${FIRST_CANDIDATES}`,
    ),
    // Its partners: the same skeleton, below the target, never a pair this rater compared (in either order).
    pairPartners: db.prepare<[{ rater: string; target: number; a: number; skeleton: string } & Except], PairCandidate>(
      `SELECT id, parent_id, pair_load, bt_score, bt_sd, critic_score FROM solutions INDEXED BY solutions_pair_partners
       WHERE gold IS NULL AND skeleton = @skeleton AND pair_load < @target AND id <> @a AND ${pairEligible}
         AND NOT EXISTS (SELECT 1 FROM pair_votes p WHERE p.rater_id = @rater AND p.left_id = @a AND p.right_id = solutions.id)
         AND NOT EXISTS (SELECT 1 FROM pair_votes p WHERE p.rater_id = @rater AND p.left_id = solutions.id AND p.right_id = @a)
       ORDER BY pair_load LIMIT ${PARTNER_CANDIDATES}`,
    ),
    pairGolds: db.prepare<[{ rater: string; skeleton: string } & Except], { id: number; gold: 0 | 1 }>(
      `SELECT id, gold FROM solutions INDEXED BY solutions_gold WHERE gold IS NOT NULL AND skeleton = @skeleton AND ${pairEligible} ORDER BY random() LIMIT 32`,
    ),
    compared: db
      .prepare<[{ rater: string; a: number; b: number }], number>(
        `SELECT 1 FROM pair_votes WHERE rater_id = @rater AND ((left_id = @a AND right_id = @b) OR (left_id = @b AND right_id = @a)) LIMIT 1`,
      )
      .pluck(),
    pairLease: db.prepare<[number, number]>('UPDATE solutions SET pair_leases = pair_leases + 1, pair_load = pair_load + 1, shuffle = ? WHERE id = ?'),
    releasePairLease: db.prepare<[number]>('UPDATE solutions SET pair_leases = pair_leases - 1, pair_load = pair_load - 1 WHERE id = ?'),
    insertPairVote: db.prepare<[string, number, number, number, PairChoice, number, 0 | 1, 0 | 1]>(
      'INSERT INTO pair_votes (rater_id, task_id, left_id, right_id, choice, created_at, simulated, gold) VALUES (?, ?, ?, ?, ?, ?, ?, ?)',
    ),
    // A lease turns into a comparison: pair_load is unchanged.
    recordPair: db.prepare<[number, number, number, number], TallyRow>(
      `UPDATE solutions SET pair_leases = pair_leases - 1, pair_wins = pair_wins + ?, pair_losses = pair_losses + ?, pair_ties = pair_ties + ?
       WHERE id = ? RETURNING pair_wins, pair_losses, pair_ties`,
    ),
    tally: db.prepare<[number], TallyRow>('SELECT pair_wins, pair_losses, pair_ties FROM solutions WHERE id = ?'),
    // Two forms: the flags of the active-policy queue change rarely, and an
    // UPDATE that does not SET them leaves that index alone.
    recordVote: db.prepare<[number, number, number, 0 | 1, number]>(
      'UPDATE solutions SET vote_sum = ?, vote_count = ?, open_leases = open_leases - 1, wilson_lower = ?, glitch_flags = glitch_flags + ? WHERE id = ?',
    ),
    recordVoteFlags: db.prepare<[number, number, number, 0 | 1, 0 | 1, 0 | 1, number]>(
      `UPDATE solutions SET vote_sum = ?, vote_count = ?, open_leases = open_leases - 1, wilson_lower = ?, uncertain = ?, settled = ?,
         glitch_flags = glitch_flags + ?
       WHERE id = ?`,
    ),
    // A vote on a gold solution, or on a gold check's task of a solution that
    // is no longer gold: these move the load, which the common forms leave alone.
    recordVoteGeneral: db.prepare<[{ id: number; counted: 0 | 1; value: 0 | 1; lease: 0 | 1; glitch: 0 | 1; wilson: number; uncertain: 0 | 1; settled: 0 | 1 }]>(
      `UPDATE solutions SET
         vote_sum = vote_sum + @counted * @value, vote_count = vote_count + @counted,
         gold_sum = gold_sum + (1 - @counted) * @value, gold_count = gold_count + (1 - @counted),
         open_leases = open_leases - @lease, load = load + @counted - @lease,
         wilson_lower = @wilson, uncertain = @uncertain, settled = @settled, glitch_flags = glitch_flags + @glitch
       WHERE id = @id`,
    ),
  };
}

/**
 * Creates (active) or drops the active policy's queue index (migration
 * 005): it costs every lease an index write, so it exists only while the
 * active policy runs. Migration 006 added critic_margin to its order; an
 * index of the old shape is replaced.
 */
function prepareQueueIndex(db: Db, active: boolean): void {
  if (!active) {
    db.exec('DROP INDEX IF EXISTS solutions_active_queue');
    return;
  }
  const columns = db.prepare<[], string>("SELECT name FROM pragma_index_info('solutions_active_queue') ORDER BY seqno").pluck().all();
  if (columns.length > 0 && columns.join(',') !== 'settled,uncertain,load,critic_margin,shuffle') db.exec('DROP INDEX solutions_active_queue');
  db.exec('CREATE INDEX IF NOT EXISTS solutions_active_queue ON solutions (settled, uncertain, load, critic_margin, shuffle)');
}

/** A queue's statements, in the order of its index (solutions_queue, or solutions_active_queue: both partial on gold IS NULL). */
function prepareQueue(db: Db, queue: AssignmentQueue): QueueStatements {
  const eligible = `gold IS NULL AND ${eligibleSql('@rater', '@except', '@except2')}`;
  if (queue.kind === 'fewest') {
    return {
      first: db.prepare(`SELECT id, load, shuffle, 0 AS critic_margin FROM solutions INDEXED BY solutions_queue WHERE load < @target AND ${eligible} ORDER BY load, shuffle LIMIT 1`),
      from: db
        .prepare<[{ rater: string; load: number; margin: number; from: number } & Except], number>(
          `SELECT id FROM solutions INDEXED BY solutions_queue WHERE load = @load AND shuffle >= @from AND ${eligible} ORDER BY shuffle LIMIT 1`,
        )
        .pluck(),
    };
  }
  // No INDEXED BY: should a `fewest` server on the same file drop the index, these still run (slower).
  const flags = `settled = 0 AND uncertain = ${queue.uncertain ? 1 : 0}`;
  return {
    first: db.prepare(`SELECT id, load, critic_margin, shuffle FROM solutions WHERE ${flags} AND load < @target AND ${eligible} ORDER BY load, critic_margin, shuffle LIMIT 1`),
    from: db
      .prepare<[{ rater: string; load: number; margin: number; from: number } & Except], number>(
        `SELECT id FROM solutions WHERE ${flags} AND load = @load AND critic_margin = @margin AND shuffle >= @from AND ${eligible} ORDER BY shuffle LIMIT 1`,
      )
      .pluck(),
  };
}
