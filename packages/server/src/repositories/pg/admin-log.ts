import type pg from 'pg';
import type { AdminLogRow, AdminVia } from '../admin-log.js';
import { ORDER } from '../solutions.js';
import type { AdminLogStore } from '../store.js';
import { first, rows } from './query.js';

/** The `admin_log` table. */
export function pgAdminLogStore(pool: pg.Pool): AdminLogStore {
  return {
    insert: async (at: number, via: AdminVia, action: string, target: string, detail: Record<string, unknown>) =>
      (await first<{ id: number }>(pool, 'INSERT INTO admin_log (at, via, action, target, detail) VALUES (?, ?, ?, ?, ?) RETURNING id', [at, via, action, target, JSON.stringify(detail)]))!.id,
    recent: (limit) => rows<AdminLogRow>(pool, 'SELECT * FROM admin_log ORDER BY id DESC LIMIT ?', [limit]),
  };
}
