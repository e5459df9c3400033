import type { Db } from '../db/open.js';

export type AdminVia = 'api' | 'cli';

export interface AdminLogRow {
  id: number;
  at: number;
  via: AdminVia;
  action: string;
  target: string;
  /** JSON. */
  detail: string;
}

export class AdminLogRepository {
  private readonly insertStmt;
  private readonly recentStmt;

  constructor(db: Db) {
    this.insertStmt = db.prepare<[number, AdminVia, string, string, string]>(
      'INSERT INTO admin_log (at, via, action, target, detail) VALUES (?, ?, ?, ?, ?)',
    );
    this.recentStmt = db.prepare<[number], AdminLogRow>('SELECT * FROM admin_log ORDER BY id DESC LIMIT ?');
  }

  insert(at: number, via: AdminVia, action: string, target: string, detail: Record<string, unknown>): number {
    return Number(this.insertStmt.run(at, via, action, target, JSON.stringify(detail)).lastInsertRowid);
  }

  recent(limit: number): AdminLogRow[] {
    return this.recentStmt.all(limit);
  }
}
