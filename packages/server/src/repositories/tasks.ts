import type { Db } from '../db/open.js';

export interface TaskRow {
  id: number;
  rater_id: string;
  solution_id: number;
  issued_at: number;
  expires_at: number;
  used: number;
  released: number;
  /** 1 for a gold check: it holds no lease count on its solution. */
  gold: number;
}

/** A task with its solution's current vote counts and flags (what a vote needs). */
export interface TaskForVote extends TaskRow {
  vote_sum: number;
  vote_count: number;
  uncertain: number;
  settled: number;
  /** The solution's gold class now (NULL: not gold): decides whether the vote counts. */
  solution_gold: number | null;
  gold_sum: number;
  gold_count: number;
}

export class TasksRepository {
  private readonly releaseExpiredStmt;
  private readonly openForRaterStmt;
  private readonly insertStmt;
  private readonly forVoteStmt;
  private readonly markUsedStmt;
  private readonly countOpenStmt;
  private readonly nextExpiryStmt;
  private readonly getStmt;
  private readonly releaseStmt;

  constructor(db: Db) {
    this.releaseExpiredStmt = db
      .prepare<[number], [number, number]>(
        'UPDATE tasks INDEXED BY tasks_open_by_rater SET released = 1 WHERE used = 0 AND released = 0 AND expires_at <= ? RETURNING solution_id, gold',
      )
      .raw();
    // One statement per limit: with LIMIT a bound parameter SQLite sorts through a general sorter, about 5x slower (40 against 8 µs).
    const openForRater = (limit: 1 | 2) =>
      db.prepare<[string, number], TaskRow>(
        `SELECT * FROM tasks INDEXED BY tasks_open_by_rater
         WHERE rater_id = ? AND used = 0 AND released = 0 AND expires_at > ? ORDER BY id LIMIT ${limit}`,
      );
    this.openForRaterStmt = { 1: openForRater(1), 2: openForRater(2) };
    this.insertStmt = db.prepare<[string, number, number, number, number]>(
      'INSERT INTO tasks (rater_id, solution_id, issued_at, expires_at, gold) VALUES (?, ?, ?, ?, ?)',
    );
    this.forVoteStmt = db.prepare<[number], TaskForVote>(
      `SELECT t.*, s.vote_sum, s.vote_count, s.uncertain, s.settled, s.gold AS solution_gold, s.gold_sum, s.gold_count
       FROM tasks t JOIN solutions s ON s.id = t.solution_id WHERE t.id = ?`,
    );
    this.markUsedStmt = db.prepare<[number]>('UPDATE tasks SET used = 1 WHERE id = ? AND used = 0 AND released = 0');
    this.getStmt = db.prepare<[number], TaskRow>('SELECT * FROM tasks WHERE id = ?');
    this.releaseStmt = db.prepare<[number]>('UPDATE tasks SET released = 1 WHERE id = ? AND used = 0 AND released = 0');
    this.nextExpiryStmt = db
      .prepare<[], number | null>('SELECT min(expires_at) FROM tasks INDEXED BY tasks_open_by_rater WHERE used = 0 AND released = 0')
      .pluck();
    this.countOpenStmt = db
      .prepare<[number], number>('SELECT count(*) FROM tasks WHERE used = 0 AND released = 0 AND expires_at > ?')
      .pluck();
  }

  /**
   * Marks every lease that expired by `now` as released; returns the
   * solutions whose lease count they held (one entry per lease; gold checks
   * hold none).
   */
  releaseExpired(now: number): number[] {
    return this.releaseExpiredStmt
      .all(now)
      .filter(([, gold]) => gold === 0)
      .map(([solutionId]) => solutionId);
  }

  /** The rater's open tasks, oldest first, at most `limit` (a rater holds at most two). */
  openForRater(raterId: string, now: number, limit: 1 | 2): TaskRow[] {
    return this.openForRaterStmt[limit].all(raterId, now);
  }

  insert(raterId: string, solutionId: number, issuedAt: number, expiresAt: number, gold = false): number {
    return Number(this.insertStmt.run(raterId, solutionId, issuedAt, expiresAt, gold ? 1 : 0).lastInsertRowid);
  }

  forVote(id: number): TaskForVote | undefined {
    return this.forVoteStmt.get(id);
  }

  get(id: number): TaskRow | undefined {
    return this.getStmt.get(id);
  }

  /** Marks an unrated task released (handed back early); false when it was used or released already. */
  release(id: number): boolean {
    return this.releaseStmt.run(id).changes === 1;
  }

  /** Returns false when the task was not open (used or released meanwhile). */
  markUsed(id: number): boolean {
    return this.markUsedStmt.run(id).changes === 1;
  }

  /** The earliest expiry among open leases, or undefined without any. */
  nextExpiry(): number | undefined {
    return this.nextExpiryStmt.get() ?? undefined;
  }

  countOpen(now: number): number {
    return this.countOpenStmt.get(now)!;
  }
}
