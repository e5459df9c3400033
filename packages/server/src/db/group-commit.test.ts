import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { setTimeout as realDelay } from 'node:timers/promises';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { GroupCommit } from './group-commit.js';
import { openDatabase, type Db } from './open.js';

describe('GroupCommit', () => {
  let dir: string;
  let db: Db;
  let reader: Db;
  const stored = () => reader.prepare<[], number>('SELECT v FROM t ORDER BY v').pluck().all();

  beforeEach(() => {
    dir = mkdtempSync(join(tmpdir(), 'crowdanim-group-commit-'));
    db = openDatabase(join(dir, 'g.db'));
    db.exec(`CREATE TABLE t (v INTEGER PRIMARY KEY);
      CREATE TABLE parent (id INTEGER PRIMARY KEY);
      CREATE TABLE child (parent_id INTEGER REFERENCES parent (id) DEFERRABLE INITIALLY DEFERRED);`);
    // A second connection sees only what was committed.
    reader = openDatabase(join(dir, 'g.db'), { readonly: true });
  });
  afterEach(() => {
    reader.close();
    db.close();
    rmSync(dir, { recursive: true, force: true });
  });

  const insert = (v: number) => () => db.prepare('INSERT INTO t (v) VALUES (?)').run(v).changes;

  it('runs the units of one turn in one transaction and settles them only after it committed', async () => {
    const group = new GroupCommit(db);
    const seenAtResolve: number[][] = [];
    const units = [1, 2, 3, 4].map((v) => group.run(insert(v)).then((changes) => (seenAtResolve.push(stored()), changes)));
    expect(group.pending).toBe(4);
    expect(stored()).toEqual([]); // nothing runs before the turn ends
    await expect(Promise.all(units)).resolves.toEqual([1, 1, 1, 1]);
    expect(group.stats).toEqual({ transactions: 1, units: 4 });
    for (const seen of seenAtResolve) expect(seen).toEqual([1, 2, 3, 4]);
    expect(db.inTransaction).toBe(false);
  });

  it('rolls a failing unit back alone: the others of its transaction commit', async () => {
    const group = new GroupCommit(db);
    const first = group.run(insert(1));
    const failing = group.run(() => {
      insert(2)();
      insert(1)(); // primary key conflict: unit 2 must leave nothing behind
    });
    const async = group.run(() => Promise.resolve(5));
    const last = group.run(insert(3));
    await expect(first).resolves.toBe(1);
    await expect(failing).rejects.toMatchObject({ code: 'SQLITE_CONSTRAINT_PRIMARYKEY' });
    await expect(async).rejects.toThrow('group commit work must be synchronous');
    await expect(last).resolves.toBe(1);
    expect(stored()).toEqual([1, 3]);
    expect(group.stats).toEqual({ transactions: 1, units: 2 });
  });

  it('rejects every unit of a transaction whose commit fails, and stores none of them', async () => {
    const group = new GroupCommit(db);
    const fine = group.run(insert(1));
    // A deferred foreign key is checked at COMMIT: this unit passes, the commit fails.
    const orphan = group.run(() => db.prepare('INSERT INTO child (parent_id) VALUES (42)').run().changes);
    await expect(fine).rejects.toMatchObject({ code: 'SQLITE_CONSTRAINT_FOREIGNKEY' });
    await expect(orphan).rejects.toMatchObject({ code: 'SQLITE_CONSTRAINT_FOREIGNKEY' });
    expect(stored()).toEqual([]);
    expect(reader.prepare('SELECT count(*) FROM child').pluck().get()).toBe(0);
    expect(db.inTransaction).toBe(false);
    // The connection is usable again.
    await expect(group.run(insert(7))).resolves.toBe(1);
    expect(stored()).toEqual([7]);
  });

  it('rejects the units before one that ended the whole transaction, and runs the rest in a new one', async () => {
    const group = new GroupCommit(db);
    const before = group.run(insert(1));
    const breaker = group.run(() => db.exec('ROLLBACK'));
    const after = group.run(insert(2));
    await expect(before).rejects.toThrow();
    await expect(breaker).rejects.toThrow();
    await expect(after).resolves.toBe(1);
    expect(stored()).toEqual([2]);
  });

  it('tells its rollback listeners at once, before the next unit runs', async () => {
    const group = new GroupCommit(db);
    const events: string[] = [];
    group.onRollback(() => events.push('rollback'));
    const units = [
      group.run(() => events.push('ok')),
      group.run(() => {
        throw new Error('unit fails');
      }),
      group.run(() => events.push('after')),
    ];
    await Promise.allSettled(units);
    expect(events).toEqual(['ok', 'rollback', 'after']);
    // A failed commit undoes the whole transaction: the listeners hear of it too.
    const orphan = group.run(() => db.prepare('INSERT INTO child (parent_id) VALUES (1)').run());
    await expect(orphan).rejects.toMatchObject({ code: 'SQLITE_CONSTRAINT_FOREIGNKEY' });
    expect(events).toEqual(['ok', 'rollback', 'after', 'rollback']);
  });

  it('rejects asynchronous work without leaving its rejection unhandled', async () => {
    const group = new GroupCommit(db);
    const unhandled = vi.fn();
    process.on('unhandledRejection', unhandled);
    try {
      await expect(group.run(() => Promise.reject(new Error('late')))).rejects.toThrow('group commit work must be synchronous');
      // The event fires after the microtasks of the turn the rejection was left in.
      await new Promise((resolve) => setTimeout(resolve, 0));
      expect(unhandled).not.toHaveBeenCalled();
    } finally {
      process.off('unhandledRejection', unhandled);
    }
  });

  it('resolves idle() once the queue is empty, and runs under fake global timers', async () => {
    const group = new GroupCommit(db);
    await group.idle();
    const unit = group.run(insert(1));
    const idle = group.idle();
    expect(group.pending).toBe(1);
    await idle;
    expect(group.pending).toBe(0);
    await expect(unit).resolves.toBe(1);
    vi.useFakeTimers();
    let outcome: unknown;
    try {
      // Raced against a real timer: a stalled write must fail the test, not hang the run.
      outcome = await Promise.race([group.run(insert(2)), realDelay(2000).then(() => 'stalled')]);
    } finally {
      vi.useRealTimers();
    }
    expect(outcome).toBe(1);
    expect(stored()).toEqual([1, 2]);
  });

  it('splits a long queue into transactions of maxUnits', async () => {
    const group = new GroupCommit(db, { maxUnits: 2 });
    await Promise.all([1, 2, 3, 4, 5].map((v) => group.run(insert(v))));
    expect(group.stats).toEqual({ transactions: 3, units: 5 });
    expect(stored()).toEqual([1, 2, 3, 4, 5]);
    expect(() => new GroupCommit(db, { maxUnits: 0 })).toThrow('maxUnits must be a positive integer');
  });

  it('refuses to commit a transaction someone else left open', async () => {
    const group = new GroupCommit(db);
    const unit = group.run(insert(1));
    db.exec('BEGIN');
    await expect(unit).rejects.toThrow('group commit found a transaction already open');
    db.exec('ROLLBACK');
    expect(stored()).toEqual([]);
  });
});
