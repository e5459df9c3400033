import type { Db } from '../db/open.js';

/**
 * The `tasks` table outside the rating loop (which leases, releases and
 * uses tasks itself: services/rating-loop/).
 */
export class TasksRepository {
  private readonly countOpenStmt;

  constructor(db: Db) {
    this.countOpenStmt = db
      .prepare<[number], number>('SELECT count(*) FROM tasks WHERE used = 0 AND released = 0 AND expires_at > ?')
      .pluck();
  }

  /** Open leases at `now`. */
  countOpen(now: number): number {
    return this.countOpenStmt.get(now)!;
  }
}
