import type { Db } from '../db/open.js';

export class RatersRepository {
  private readonly insertStmt;
  private readonly byHashStmt;
  private readonly countStmt;

  constructor(db: Db) {
    this.insertStmt = db.prepare<[string, Buffer, number, number]>('INSERT INTO raters (id, token_hash, created_at, simulated) VALUES (?, ?, ?, ?)');
    this.byHashStmt = db.prepare<[Buffer], string>('SELECT id FROM raters WHERE token_hash = ?').pluck();
    this.countStmt = db.prepare<[], number>('SELECT count(*) FROM raters').pluck();
  }

  insert(id: string, tokenHash: Buffer, createdAt: number, simulated = false): void {
    this.insertStmt.run(id, tokenHash, createdAt, simulated ? 1 : 0);
  }

  idByTokenHash(tokenHash: Buffer): string | undefined {
    return this.byHashStmt.get(tokenHash);
  }

  count(): number {
    return this.countStmt.get()!;
  }
}
