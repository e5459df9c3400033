import { mkdtempSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { Checkpointer } from './checkpointer.js';
import { openDatabase } from './open.js';

describe('Checkpointer', () => {
  it('checkpoints from its own thread while the main connection does not', async () => {
    const file = join(mkdtempSync(join(tmpdir(), 'crowdanim-ckpt-')), 'c.db');
    const db = openDatabase(file);
    db.exec('CREATE TABLE t (x BLOB)');
    const checkpointer = await Checkpointer.start(db, file, 50);
    expect(db.pragma('wal_autocheckpoint', { simple: true })).toBe(0);
    const insert = db.prepare('INSERT INTO t VALUES (?)');
    for (let i = 0; i < 200; i++) insert.run(Buffer.alloc(4096, i));
    await checkpointer.stop();
    // The last checkpoint copied every frame into the database file.
    expect(statSync(file).size).toBeGreaterThan(200 * 4096);
    expect(db.pragma('wal_checkpoint(PASSIVE)')).toEqual([{ busy: 0, log: expect.any(Number) as unknown, checkpointed: expect.any(Number) as unknown }]);
    // Without the thread, the main connection checkpoints on commit again.
    expect(db.pragma('wal_autocheckpoint', { simple: true })).toBe(1000);
    expect(db.prepare('SELECT count(*) FROM t').pluck().get()).toBe(200);
    db.close();
  });
});
