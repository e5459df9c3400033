import type { Db } from '../db/open.js';

/** A small key/value table for server state (demo set loaded, export key). */
export class MetaRepository {
  private readonly getStmt;
  private readonly setStmt;
  private readonly insertStmt;

  constructor(db: Db) {
    this.getStmt = db.prepare<[string], string>('SELECT value FROM meta WHERE key = ?').pluck();
    this.setStmt = db.prepare<[string, string]>(
      'INSERT INTO meta (key, value) VALUES (?, ?) ON CONFLICT (key) DO UPDATE SET value = excluded.value',
    );
    this.insertStmt = db.prepare<[string, string]>('INSERT INTO meta (key, value) VALUES (?, ?) ON CONFLICT (key) DO NOTHING');
  }

  get(key: string): string | undefined {
    return this.getStmt.get(key);
  }

  set(key: string, value: string): void {
    this.setStmt.run(key, value);
  }

  /** Stores `value` unless the key exists; returns the stored value either way. */
  getOrInsert(key: string, value: string): string {
    this.insertStmt.run(key, value);
    return this.get(key)!;
  }
}
