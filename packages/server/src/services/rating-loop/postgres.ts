import type pg from 'pg';
import type { GroupCommitStats } from '../../db/group-commit.js';
import { PgBatcher, settledError, settledValue, type Settled } from '../../db/pg/batcher.js';
import { installPgFunctions, type PgFunction } from '../../db/pg/functions.js';
import { inTransaction } from '../../db/pg/pool.js';
import { notFound } from '../../errors.js';
import { rows, statement } from '../../repositories/pg/query.js';
import type { LoopWrites, PairChoice, PairVoteResult, RatingLoop, RatingLoopSettings, Task, TaskAssigner, VoteRecorder, VoteResult } from './contract.js';
import { assertKind, choosePartner, drawsPair, FIRST_CANDIDATES, PARTNER_CANDIDATES, pairOutcome, placeSides, type PairCandidate } from './pair-rules.js';
import { leaseFunction, VOTE_FUNCTION } from './postgres-functions.js';
import type { TaskForVote, TaskRow } from './rows.js';
import {
  alreadyRated,
  assertReleasable,
  assertVotable,
  drawShuffle,
  drawsGold,
  eligibleSql,
  openLimit,
  openTaskToGive,
  pairEligibleSql,
  POLICY_QUEUES,
  releaseFreesLease,
  SweepSchedule,
  voteEffect,
  type AssignmentQueue,
  type VoteEffect,
} from './rules.js';

/** Eligibility ($1 the rater, $2 and $3 the solutions of the rater's other open task or 0), and the same with `?` placeholders (rater, except, except2, rater). */
const ELIGIBLE = eligibleSql('$1', '$2', '$3');
const ELIGIBLE_Q = ELIGIBLE.replaceAll(/\$[123]/g, '?');
/** A pair side's eligibility: $1 the rater, $2 and $3 the solutions to avoid. */
const PAIR_ELIGIBLE = pairEligibleSql('$1', '$2', '$3');

type Except = { except: number; except2: number };

/** What the lease function answers (postgres-functions.ts), per lease that found a task. */
interface LeaseRow extends SolutionCountRow {
  o_index: number;
  o_task: number;
  o_solution: number;
  o_other: number | null;
  o_expires: number;
  o_issued: number;
  o_gold: number;
}

/** A solution's counts as the functions answer them. */
interface SolutionCountRow {
  o_vote_sum: number;
  o_vote_count: number;
  o_uncertain: number;
  o_settled: number;
  o_solution_gold: number | null;
  o_gold_sum: number;
  o_gold_count: number;
}

/** The vote function's answer for one vote; with `changed`, the task and solution as they are (VOTE_ROW_COLUMNS). */
interface VoteAnswerRow extends SolutionCountRow {
  o_task: number;
  o_status: 'stored' | 'changed' | 'already_rated' | 'missing';
  o_rater: string;
  o_solution: number;
  o_issued: number;
  o_expires: number;
  o_used: number;
  o_released: number;
  o_gold: number;
  o_other: number | null;
}

type SolutionCounts = Pick<TaskForVote, 'vote_sum' | 'vote_count' | 'uncertain' | 'settled' | 'solution_gold' | 'gold_sum' | 'gold_count'>;

const countsOf = (row: SolutionCountRow): SolutionCounts => ({
  vote_sum: row.o_vote_sum,
  vote_count: row.o_vote_count,
  uncertain: row.o_uncertain,
  settled: row.o_settled,
  solution_gold: row.o_solution_gold,
  gold_sum: row.o_gold_sum,
  gold_count: row.o_gold_count,
});

/** Entries the instance's caches keep at most (the oldest go first): tasks leased and not yet voted on, and their solutions' counts. */
const CACHE_ENTRIES = 50_000;

/** `map.set`, forgetting the oldest entry past CACHE_ENTRIES. */
function remember<K, V>(map: Map<K, V>, key: K, value: V): void {
  map.delete(key);
  map.set(key, value);
  if (map.size > CACHE_ENTRIES) map.delete(map.keys().next().value!);
}

interface LeaseUnit {
  raterId: string;
  limit: 1 | 2;
  pairs: boolean;
  gold: boolean;
}

interface VoteUnit {
  raterId: string;
  taskId: number;
  value: 0 | 1;
  glitch: boolean;
}

/** Rounds a vote may take (or calls a lease batch, after deadlocks) before it fails: each needs another instance's write to have slipped in first. */
const MAX_VOTE_ROUNDS = 16;
/** PostgreSQL's deadlock_detected: one of two batches locking the same rows was cancelled; it is retried. */
const DEADLOCK = '40P01';

interface TallyRow {
  pair_wins: number;
  pair_losses: number;
  pair_ties: number;
}

/**
 * The rating loop on PostgreSQL, correct with any number of instances on
 * one database, in few round trips (the leases, and the votes, that arrive
 * together are one call each: PgBatcher, postgres-functions.ts):
 * - a lease batch is one transaction that takes its raters'
 *   transaction-level advisory locks (at most two open tasks per rater, the
 *   second only when asked ahead, however many requests race), picks each
 *   solution FOR NO KEY UPDATE SKIP LOCKED among those whose load (votes +
 *   open leases) is below the target, and increments the load of that
 *   locked row: the row lock and the re-checked `load < target` mean no two
 *   instances ever lease past the target (a row another transaction holds
 *   is skipped, not waited for); a lease that tries a pair (its partner is
 *   chosen here) is a transaction of several statements, under the same
 *   rater lock;
 * - a vote batch locks each vote's task and solution rows and writes a vote
 *   only if they are what its effect was computed from (what this instance
 *   last knew); otherwise it is worked out again from the rows the call
 *   answers: no lost update;
 * - expired leases are handed back by whichever instance gets the sweep's
 *   try-lock first (pg_try_advisory_xact_lock), in a transaction of its
 *   own, never by two at once.
 * Ties among equal loads start at a random point of the shuffle order and
 * wrap around, as on SQLite.
 */
export class PgRatingLoop implements TaskAssigner, VoteRecorder, LoopWrites, RatingLoop {
  private readonly schedule = new SweepSchedule();
  private inFlight = 0;
  private idleWaiters: (() => void)[] = [];
  readonly stats: GroupCommitStats = { transactions: 0, units: 0 };
  readonly tasks: TaskAssigner = this;
  readonly ratings: VoteRecorder = this;
  readonly writes: LoopWrites = this;
  private readonly lease: PgFunction;
  private installing: Promise<void> | undefined;
  /** Single tasks this instance leased and that were not voted on yet, and the latest counts it knows of their solutions. */
  private readonly leased = new Map<number, TaskRow>();
  private readonly counts = new Map<number, SolutionCounts>();
  private readonly leases = new PgBatcher<LeaseUnit, Task | undefined>((units) => this.leaseBatch(units));
  private readonly votes = new PgBatcher<VoteUnit, VoteResult>((units) => this.voteBatch(units));

  constructor(
    private readonly pool: pg.Pool,
    private readonly settings: RatingLoopSettings,
    private readonly now: () => number,
    /** Called after each vote's commit. */
    private readonly onVote: () => void = () => {},
  ) {
    this.lease = leaseFunction(settings.assignment);
  }

  assign(raterId: string, ahead = false, pairs = false): Promise<Task | undefined> {
    return this.track(async () => {
      const now = this.now();
      if (this.schedule.due(now)) await this.sweep(now);
      // A pair needs its partner chosen here (pair-rules.ts): that lease is a transaction of several statements.
      if (drawsPair(this.settings.pairShare, pairs)) return this.assignWithPair(raterId, now, ahead, pairs);
      await this.installed();
      return this.leases.run({ raterId, limit: openLimit(ahead), pairs, gold: drawsGold(this.settings.goldRate) });
    }, false);
  }

  /** A batch of single tasks' leases in one call of the lease function (postgres-functions.ts); a deadlock with another instance's batch is retried. */
  private async leaseBatch(units: LeaseUnit[]): Promise<Settled<Task | undefined>[]> {
    const now = this.now();
    const expiresAt = now + this.settings.leaseMs;
    const call = () =>
      rows<LeaseRow>(this.pool, `SELECT * FROM ${this.lease.name}(?::text[], ?::int[], ?::boolean[], ?::boolean[], ?::bigint[], ?::bigint[], ?, ?, ?)`, [
        units.map((u) => u.raterId),
        units.map((u) => u.limit),
        units.map((u) => u.pairs),
        units.map((u) => u.gold),
        units.map(() => drawShuffle()),
        units.map(() => drawShuffle()),
        now,
        expiresAt,
        this.settings.targetVotes,
      ]);
    let answer: LeaseRow[] | undefined;
    for (let attempt = 1; answer === undefined; attempt++) {
      try {
        answer = await call();
      } catch (error) {
        if ((error as { code?: unknown }).code !== DEADLOCK || attempt === MAX_VOTE_ROUNDS) throw error;
      }
    }
    this.stats.transactions++;
    this.stats.units += units.length;
    const byIndex = new Map(answer.map((row) => [row.o_index, row]));
    return units.map((_, k) => {
      const row = byIndex.get(k + 1);
      if (!row) return settledValue(undefined);
      this.schedule.leased(row.o_expires);
      const task: Task = { taskId: row.o_task, solutionId: row.o_solution, expiresAt: row.o_expires };
      if (row.o_other !== null) task.otherSolutionId = row.o_other;
      else {
        // What a vote on it will be worked out from, without reading it again.
        remember(this.leased, row.o_task, {
          id: row.o_task,
          rater_id: units[k]!.raterId,
          solution_id: row.o_solution,
          issued_at: row.o_issued,
          expires_at: row.o_expires,
          used: 0,
          released: 0,
          gold: row.o_gold,
          other_solution_id: null,
        });
        remember(this.counts, row.o_solution, countsOf(row));
      }
      return settledValue(task);
    });
  }

  /** The server-side functions, created once per process when the schema lacks them (a failure is tried again on the next call). */
  private installed(): Promise<void> {
    return (this.installing ??= installPgFunctions(this.pool, [this.lease, VOTE_FUNCTION]).catch((error: unknown) => {
      this.installing = undefined;
      throw error;
    }));
  }

  /** A lease that tries a pair first (one transaction of several statements), a single task when no pair is left for the rater. */
  private async assignWithPair(raterId: string, now: number, ahead: boolean, pairs: boolean): Promise<Task | undefined> {
    const task = await this.pairLease(raterId, now, ahead, pairs);
    this.stats.transactions++;
    this.stats.units++;
    return task;
  }

  private pairLease(raterId: string, now: number, ahead: boolean, pairs: boolean): Promise<Task | undefined> {
    return inTransaction(this.pool, async (client) => {
      await client.query(statement('SELECT pg_advisory_xact_lock(hashtext(current_schema() || $1), hashtext($2))', ['crowdanim:rater', raterId]));
      const open = openTaskToGive(
        await rows<TaskRow>(
          client,
          `SELECT * FROM tasks WHERE rater_id = ? AND used = 0 AND released = 0 AND expires_at > ?${pairs ? '' : ' AND other_solution_id IS NULL'} ORDER BY id LIMIT ?`,
          [raterId, now, openLimit(ahead)],
        ),
        ahead,
      );
      if (open.given) return taskAnswer(open.given);
      const except: Except = { except: open.except, except2: open.except2 };
      const expiresAt = now + this.settings.leaseMs;
      const pair = await this.assignPair(client, raterId, now, expiresAt, except);
      if (pair) return pair;
      const solutionId = await this.pick(client, raterId, except);
      if (solutionId === undefined) return undefined;
      this.schedule.leased(expiresAt);
      if (drawsGold(this.settings.goldRate)) {
        const gold = await client.query<{ id: number }>(
          statement(`SELECT id FROM solutions WHERE gold IS NOT NULL AND ${ELIGIBLE} ORDER BY random() LIMIT 1`, [raterId, except.except, except.except2]),
        );
        if (gold.rows[0]) {
          const taskId = await this.insertTask(client, raterId, gold.rows[0].id, now, expiresAt, 1, null);
          return { taskId, solutionId: gold.rows[0].id, expiresAt };
        }
      }
      const taskId = await this.insertTask(client, raterId, solutionId, now, expiresAt, 0, null);
      await client.query(statement('UPDATE solutions SET open_leases = open_leases + 1, load = load + 1, shuffle = $1 WHERE id = $2', [drawShuffle(), solutionId]));
      return { taskId, solutionId, expiresAt };
    });
  }

  /**
   * A new pair task (see the SQLite engine's assignPair): both sides locked
   * with FOR UPDATE SKIP LOCKED and their pair load re-checked against the
   * target, as a single lease locks its solution.
   */
  private async assignPair(client: pg.PoolClient, raterId: string, now: number, expiresAt: number, except: Except): Promise<Task | undefined> {
    const target = this.settings.targetVotes;
    const firsts = await rows<PairCandidate & { skeleton: string }>(
      client,
      `SELECT id, skeleton, parent_id, pair_load, bt_score, bt_sd, critic_score FROM solutions
       WHERE gold IS NULL AND pair_load < ? AND ${PAIR_ELIGIBLE.replaceAll(/\$[123]/g, '?')}
       ORDER BY pair_load, shuffle < ?, shuffle LIMIT ${FIRST_CANDIDATES} FOR UPDATE SKIP LOCKED`,
      [target, raterId, except.except, except.except2, drawShuffle()],
    );
    for (const first of firsts) {
      const candidates = await rows<PairCandidate>(
        client,
        `SELECT id, parent_id, pair_load, bt_score, bt_sd, critic_score FROM solutions
         WHERE gold IS NULL AND skeleton = ? AND pair_load < ? AND id <> ? AND ${PAIR_ELIGIBLE.replaceAll(/\$[123]/g, '?')}
           AND NOT EXISTS (SELECT 1 FROM pair_votes p WHERE p.rater_id = ? AND p.left_id = ? AND p.right_id = solutions.id)
           AND NOT EXISTS (SELECT 1 FROM pair_votes p WHERE p.rater_id = ? AND p.left_id = solutions.id AND p.right_id = ?)
         ORDER BY pair_load LIMIT ${PARTNER_CANDIDATES} FOR UPDATE SKIP LOCKED`,
        [first.skeleton, target, first.id, raterId, except.except, except.except2, raterId, first.id, raterId, first.id],
      );
      const partner = choosePartner(first, candidates);
      if (!partner) continue;
      this.schedule.leased(expiresAt);
      const gold = drawsGold(this.settings.goldRate) ? await this.pickGoldPair(client, raterId, first.skeleton, except) : undefined;
      const sides = gold ?? placeSides(first.id, partner.id);
      const taskId = await this.insertTask(client, raterId, sides.left, now, expiresAt, gold ? 1 : 0, sides.right);
      if (!gold) {
        await client.query(
          statement('UPDATE solutions SET pair_leases = pair_leases + 1, pair_load = pair_load + 1, shuffle = $1 WHERE id = ANY($2::bigint[])', [drawShuffle(), [sides.left, sides.right]]),
        );
      }
      return { taskId, solutionId: sides.left, otherSolutionId: sides.right, expiresAt };
    }
    return undefined;
  }

  /** A poor gold and a good gold of one skeleton that the rater has not compared, in a random order. */
  private async pickGoldPair(client: pg.PoolClient, raterId: string, skeleton: string, except: Except): Promise<{ left: number; right: number } | undefined> {
    const [pair] = await rows<{ poor: number; good: number }>(
      client,
      `SELECT p.id AS poor, g.id AS good FROM solutions p JOIN solutions g ON g.skeleton = p.skeleton AND g.gold = 1
       WHERE p.gold = 0 AND p.skeleton = ?
         AND p.hidden = 0 AND g.hidden = 0
         AND (p.contributor_id IS NULL OR p.contributor_id <> ?) AND (g.contributor_id IS NULL OR g.contributor_id <> ?)
         AND p.id NOT IN (?, ?) AND g.id NOT IN (?, ?)
         AND NOT EXISTS (SELECT 1 FROM pair_votes v WHERE v.rater_id = ? AND ((v.left_id = p.id AND v.right_id = g.id) OR (v.left_id = g.id AND v.right_id = p.id)))
       ORDER BY random() LIMIT 1`,
      [skeleton, raterId, raterId, except.except, except.except2, except.except, except.except2, raterId],
    );
    return pair ? placeSides(pair.poor, pair.good) : undefined;
  }

  /** See TaskAssigner.release: the task row locked, as a vote locks it. */
  release(raterId: string, taskId: number): Promise<void> {
    return this.track(() =>
      inTransaction(this.pool, async (client) => {
        const task = (await rows<TaskRow>(client, 'SELECT * FROM tasks WHERE id = ? FOR UPDATE', [taskId]))[0];
        if (!assertReleasable(task, raterId, taskId) || !task) return;
        await client.query(statement('UPDATE tasks SET released = 1 WHERE id = $1', [taskId]));
        if (!releaseFreesLease(task)) return;
        if (task.other_solution_id === null) {
          await client.query(statement('UPDATE solutions SET open_leases = open_leases - 1, load = load - 1 WHERE id = $1', [task.solution_id]));
        } else {
          await client.query(
            statement('UPDATE solutions SET pair_leases = pair_leases - 1, pair_load = pair_load - 1 WHERE id = ANY($1::bigint[])', [[task.solution_id, task.other_solution_id]]),
          );
        }
      }),
    );
  }

  vote(raterId: string, taskId: number, value: 0 | 1, glitch = false): Promise<VoteResult> {
    return this.track(async () => {
      await this.installed();
      const result = await this.votes.run({ raterId, taskId, value, glitch });
      this.onVote();
      return result;
    }, false);
  }

  /**
   * A batch of votes (PgBatcher) in one call of the vote function
   * (postgres-functions.ts), each worked out by the rules from what this
   * instance last knew of its task and solution (the lease's answer, its
   * own later votes): checked (assertVotable) and its effect computed
   * here, one vote per solution a round. The function writes a vote only if
   * its task and solution are still as assumed; otherwise (another
   * instance's vote, an expiry, a task this instance did not lease) it
   * answers them as they are, and the vote is checked and worked out again
   * in the next round. A deadlock between two instances' batches is retried
   * the same way.
   */
  private async voteBatch(units: VoteUnit[]): Promise<Settled<VoteResult>[]> {
    const results: (Settled<VoteResult> | undefined)[] = units.map(() => undefined);
    // Rows the function answered in this batch: the freshest there are.
    const answered = new Map<number, TaskForVote>();
    let pending = units.map((_, i) => i);
    for (let round = 0; pending.length > 0; round++) {
      if (round === MAX_VOTE_ROUNDS) {
        for (const i of pending) results[i] = settledError(new Error(`vote on task ${units[i]!.taskId}: its solution kept changing (${MAX_VOTE_ROUNDS} rounds)`));
        break;
      }
      const now = this.now();
      const next: number[] = [];
      // `task` undefined: nothing known, the call only answers the rows (nothing can match).
      const batch: { i: number; task: TaskForVote | undefined; effect: VoteEffect | undefined }[] = [];
      const solutions = new Set<number>();
      const tasks = new Set<number>();
      for (const i of pending) {
        const unit = units[i]!;
        if (tasks.has(unit.taskId)) {
          next.push(i);
          continue;
        }
        const task = answered.get(unit.taskId) ?? this.known(unit.taskId);
        if (!task) {
          tasks.add(unit.taskId);
          batch.push({ i, task: undefined, effect: undefined });
          continue;
        }
        try {
          assertVotable(task, unit.raterId, unit.taskId, now);
          assertKind(task, 'single');
        } catch (error) {
          this.leased.delete(unit.taskId);
          results[i] = settledError(error);
          continue;
        }
        // One vote per solution (and so per task) a round: the next one is worked out from the counts this one leaves.
        if (solutions.has(task.solution_id)) {
          next.push(i);
          continue;
        }
        solutions.add(task.solution_id);
        tasks.add(unit.taskId);
        batch.push({ i, task, effect: voteEffect(task, unit.value) });
      }
      if (batch.length > 0) {
        batch.sort((a, b) => (a.task?.solution_id ?? 0) - (b.task?.solution_id ?? 0));
        const column = <T>(f: (v: (typeof batch)[number]) => T) => batch.map(f);
        const impossible = -1;
        let answers: VoteAnswerRow[];
        try {
          answers = await rows<VoteAnswerRow>(
            this.pool,
            `SELECT * FROM ${VOTE_FUNCTION.name}(?::bigint[], ?::text[], ?::bigint[], ?::int[], ?::int[], ?::int[], ?::int[], ?::int[], ?::int[], ?::int[], ?::int[], ?::int[], ?::int[], ?::float8[], ?::int[], ?::int[], ?, ?)`,
            [
              column((v) => units[v.i]!.taskId),
              column((v) => units[v.i]!.raterId),
              column((v) => v.task?.solution_id ?? impossible),
              column((v) => units[v.i]!.value),
              column((v) => (units[v.i]!.glitch ? 1 : 0)),
              column((v) => (v.effect?.goldVote ? 1 : 0)),
              column((v) => (v.effect?.leaseHeld ? 1 : 0)),
              column((v) => v.task?.vote_sum ?? impossible),
              column((v) => v.task?.vote_count ?? impossible),
              column((v) => v.task?.gold_sum ?? impossible),
              column((v) => v.task?.gold_count ?? impossible),
              column((v) => v.effect?.voteSum ?? 0),
              column((v) => v.effect?.voteCount ?? 0),
              column((v) => v.effect?.standing.wilsonLower ?? 0),
              column((v) => (v.effect?.standing.uncertain ? 1 : 0)),
              column((v) => (v.effect?.standing.settled ? 1 : 0)),
              now,
              this.settings.simulation ? 1 : 0,
            ],
          );
        } catch (error) {
          if ((error as { code?: unknown }).code !== DEADLOCK) throw error;
          for (const v of batch) next.push(v.i);
          pending = next;
          continue;
        }
        this.stats.transactions++;
        const answerOf = new Map(answers.map((row) => [row.o_task, row]));
        for (const v of batch) {
          const unit = units[v.i]!;
          const answer = answerOf.get(unit.taskId);
          const status = answer?.o_status;
          if (status === 'stored' && v.task && v.effect) {
            this.stats.units++;
            this.leased.delete(unit.taskId);
            const { effect, task } = v;
            remember(this.counts, task.solution_id, {
              vote_sum: effect.voteSum,
              vote_count: effect.voteCount,
              uncertain: effect.standing.uncertain ? 1 : 0,
              settled: effect.standing.settled ? 1 : 0,
              solution_gold: task.solution_gold,
              gold_sum: task.gold_sum + (effect.goldVote ? unit.value : 0),
              gold_count: task.gold_count + (effect.goldVote ? 1 : 0),
            });
            results[v.i] = settledValue({ solutionId: task.solution_id, ...effect.shown });
          } else if (status === 'already_rated' && v.task) {
            this.leased.delete(unit.taskId);
            results[v.i] = settledError(alreadyRated(v.task.solution_id));
          } else if (status === 'missing') {
            this.leased.delete(unit.taskId);
            results[v.i] = settledError(notFound(`no task ${unit.taskId}`));
          } else if (status === 'changed' && answer) {
            const row: TaskForVote = {
              id: unit.taskId,
              rater_id: answer.o_rater,
              solution_id: answer.o_solution,
              issued_at: answer.o_issued,
              expires_at: answer.o_expires,
              used: answer.o_used,
              released: answer.o_released,
              gold: answer.o_gold,
              other_solution_id: answer.o_other,
              ...countsOf(answer),
            };
            answered.set(unit.taskId, row);
            remember(this.counts, row.solution_id, countsOf(answer));
            next.push(v.i);
          } else results[v.i] = settledError(new Error(`the vote function answered ${String(status)} for task ${unit.taskId}`));
        }
      }
      pending = next;
    }
    return results.map((result) => result ?? settledError(new Error('a vote was left unsettled')));
  }

  /** What this instance knows of a task it leased: the lease's row with its solution's latest known counts. */
  private known(taskId: number): TaskForVote | undefined {
    const task = this.leased.get(taskId);
    const counts = task && this.counts.get(task.solution_id);
    return task && counts ? { ...task, ...counts } : undefined;
  }

  votePair(raterId: string, taskId: number, choice: PairChoice): Promise<PairVoteResult> {
    return this.track(async () => {
      const now = this.now();
      const result = await inTransaction(this.pool, async (client) => {
        const task = (await rows<TaskRow>(client, 'SELECT * FROM tasks WHERE id = ? FOR UPDATE', [taskId]))[0];
        assertVotable(task, raterId, taskId, now);
        assertKind(task, 'pair');
        const left = task.solution_id;
        const right = task.other_solution_id!;
        await client.query(
          statement('INSERT INTO pair_votes (rater_id, task_id, left_id, right_id, choice, created_at, simulated, gold) VALUES ($1, $2, $3, $4, $5, $6, $7, $8)', [
            raterId,
            taskId,
            left,
            right,
            choice,
            now,
            this.settings.simulation ? 1 : 0,
            task.gold === 1 ? 1 : 0,
          ]),
        );
        await client.query(statement('UPDATE tasks SET used = 1 WHERE id = $1', [taskId]));
        const tally = async (id: number, delta: { wins: number; losses: number; ties: number } | undefined) => {
          const [row] = delta
            ? await rows<TallyRow>(
                client,
                `UPDATE solutions SET pair_leases = pair_leases - 1, pair_wins = pair_wins + ?, pair_losses = pair_losses + ?, pair_ties = pair_ties + ?
                 WHERE id = ? RETURNING pair_wins, pair_losses, pair_ties`,
                [delta.wins, delta.losses, delta.ties, id],
              )
            : await rows<TallyRow>(client, 'SELECT pair_wins, pair_losses, pair_ties FROM solutions WHERE id = ?', [id]);
          if (!row) throw new Error(`solution ${id} vanished while voting`);
          return { solutionId: id, wins: row.pair_wins, losses: row.pair_losses, ties: row.pair_ties };
        };
        // A gold pair scores the rater and leaves the tallies alone.
        const outcome = task.gold === 1 ? undefined : pairOutcome(choice);
        return { kind: 'pair' as const, left: await tally(left, outcome?.left), right: await tally(right, outcome?.right) };
      });
      this.onVote();
      return result;
    });
  }

  /** Resolves once no lease or vote of this instance is under way. */
  idle(): Promise<void> {
    if (this.inFlight === 0) return Promise.resolve();
    return new Promise((resolve) => this.idleWaiters.push(resolve));
  }

  /** Runs `work` as one of this instance's writes; `ownTransaction`: it was one transaction of one unit (a vote batch counts its own). */
  private async track<T>(work: () => Promise<T>, ownTransaction = true): Promise<T> {
    this.inFlight++;
    try {
      const value = await work();
      if (ownTransaction) {
        this.stats.transactions++;
        this.stats.units++;
      }
      return value;
    } finally {
      if (--this.inFlight === 0) {
        const waiters = this.idleWaiters;
        this.idleWaiters = [];
        for (const resolve of waiters) resolve();
      }
    }
  }

  private async insertTask(client: pg.PoolClient, raterId: string, solutionId: number, now: number, expiresAt: number, gold: 0 | 1, other: number | null): Promise<number> {
    const inserted = await rows<{ id: number }>(
      client,
      'INSERT INTO tasks (rater_id, solution_id, issued_at, expires_at, gold, other_solution_id) VALUES (?, ?, ?, ?, ?, ?) RETURNING id',
      [raterId, solutionId, now, expiresAt, gold, other],
    );
    return inserted[0]!.id;
  }

  /**
   * The policy's pick, locked for this transaction; undefined when nothing
   * is left for the rater. As on SQLite, in index order (the queue indexes
   * are partial: gold IS NULL): the lowest eligible load first, then, at that
   * load, the first shuffle key at or after a random point, else the lowest;
   * each step takes only a row no other transaction holds (SKIP LOCKED), and
   * PostgreSQL re-checks the row's load against the target once locked.
   */
  private async pick(client: pg.PoolClient, raterId: string, except: Except): Promise<number | undefined> {
    const from = drawShuffle();
    for (const queue of POLICY_QUEUES[this.settings.assignment]) {
      const picked = await this.pickIn(client, raterId, except, from, queue);
      if (picked !== undefined) return picked;
    }
    return undefined;
  }

  /** One policy queue, the tie at the lowest load broken at `from`. */
  private async pickIn(client: pg.PoolClient, raterId: string, { except, except2 }: Except, from: number, queue: AssignmentQueue): Promise<number | undefined> {
    const uncertain = queue.kind === 'active' ? (queue.uncertain ? 1 : 0) : undefined;
    const target = this.settings.targetVotes;
    const flags = uncertain === undefined ? '' : 'settled = 0 AND uncertain = ? AND ';
    const queueParams = uncertain === undefined ? [] : [uncertain];
    const order = uncertain === undefined ? 'load, shuffle' : 'load, critic_margin, shuffle';
    const eligible = `gold IS NULL AND ${ELIGIBLE_Q}`;
    const [lowest] = await rows<{ id: number; load: number; critic_margin: number }>(
      client,
      `SELECT id, load, critic_margin FROM solutions WHERE ${flags}load < ? AND ${eligible} ORDER BY ${order} LIMIT 1`,
      [...queueParams, target, raterId, except, except2, raterId],
    );
    if (!lowest) return undefined;
    const margin = uncertain === undefined ? '' : 'critic_margin = ? AND ';
    const marginParams = uncertain === undefined ? [] : [lowest.critic_margin];
    const [atFrom] = await rows<{ id: number }>(
      client,
      `SELECT id FROM solutions WHERE ${flags}load = ? AND ${margin}shuffle >= ? AND load < ? AND ${eligible} ORDER BY ${order} LIMIT 1 FOR UPDATE SKIP LOCKED`,
      [...queueParams, lowest.load, ...marginParams, from, target, raterId, except, except2, raterId],
    );
    if (atFrom) return atFrom.id;
    const [any] = await rows<{ id: number }>(
      client,
      `SELECT id FROM solutions WHERE ${flags}load < ? AND ${eligible} ORDER BY ${order} LIMIT 1 FOR UPDATE SKIP LOCKED`,
      [...queueParams, target, raterId, except, except2, raterId],
    );
    return any?.id;
  }

  /** Hands expired leases back, unless another instance is doing it right now. */
  private async sweep(now: number): Promise<void> {
    const next = await inTransaction(this.pool, async (client) => {
      const lock = await client.query<{ locked: boolean }>(statement('SELECT pg_try_advisory_xact_lock(hashtext(current_schema() || $1)) AS locked', ['crowdanim:lease-sweep']));
      if (!lock.rows[0]!.locked) return undefined;
      await client.query(statement(
        // One UPDATE of solutions per statement: a row updated by two of its CTEs would keep only one change.
        `WITH released AS (
           UPDATE tasks SET released = 1 WHERE used = 0 AND released = 0 AND expires_at <= $1 RETURNING solution_id, other_solution_id, gold
         ), sides AS (
           SELECT solution_id AS id, CASE WHEN other_solution_id IS NULL THEN 1 ELSE 0 END AS single, CASE WHEN other_solution_id IS NULL THEN 0 ELSE 1 END AS pair
           FROM released WHERE gold = 0
           UNION ALL
           SELECT other_solution_id, 0, 1 FROM released WHERE gold = 0 AND other_solution_id IS NOT NULL
         ), totals AS (
           SELECT id, sum(single)::int AS singles, sum(pair)::int AS pairs FROM sides GROUP BY id
         )
         UPDATE solutions s SET open_leases = s.open_leases - totals.singles, load = s.load - totals.singles,
           pair_leases = s.pair_leases - totals.pairs, pair_load = s.pair_load - totals.pairs
         FROM totals WHERE s.id = totals.id`,
        [now]));
      const earliest = await rows<{ next: number | null }>(client, 'SELECT min(expires_at) AS next FROM tasks WHERE used = 0 AND released = 0');
      return earliest[0]?.next ?? null;
    });
    // A lease made later anywhere expires at least leaseMs after now.
    if (next !== undefined) this.schedule.swept(next ?? undefined, now + this.settings.leaseMs);
  }
}

/** An open task as the lease answers it. */
function taskAnswer(task: TaskRow): Task {
  const answer: Task = { taskId: Number(task.id), solutionId: Number(task.solution_id), expiresAt: Number(task.expires_at) };
  if (task.other_solution_id !== null) answer.otherSolutionId = Number(task.other_solution_id);
  return answer;
}
