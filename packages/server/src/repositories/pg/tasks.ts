import type pg from 'pg';
import type { TasksStore } from '../store.js';
import { scalar } from './query.js';

/** The `tasks` table outside the rating loop (services/rating-loop/). */
export function pgTasksStore(pool: pg.Pool): TasksStore {
  return {
    countOpen: (now) => scalar<number>(pool, 'SELECT count(*) FROM tasks WHERE used = 0 AND released = 0 AND expires_at > ?', [now]),
  };
}
