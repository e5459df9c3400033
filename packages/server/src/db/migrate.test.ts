import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { loadMigrations, migrate } from './migrate.js';
import { openDatabase } from './open.js';

describe('migrations', () => {
  it('are numbered from 001 without gaps', () => {
    const migrations = loadMigrations();
    expect(migrations[0]).toMatchObject({ version: 1, name: 'init' });
    migrations.forEach((m, i) => expect(m.version).toBe(i + 1));
  });

  it('apply once and are recorded in the database', () => {
    const db = openDatabase(':memory:');
    expect(migrate(db, undefined, () => 42)).toEqual(loadMigrations().map((m) => m.version));
    expect(migrate(db)).toEqual([]);
    expect(db.prepare('SELECT version, name, applied_at FROM schema_migrations').all()).toEqual([
      { version: 1, name: 'init', applied_at: 42 },
      { version: 2, name: 'simulated_crowd', applied_at: 42 },
      { version: 3, name: 'critics', applied_at: 42 },
      { version: 4, name: 'trust', applied_at: 42 },
      { version: 5, name: 'active_queue_on_demand', applied_at: 42 },
      { version: 6, name: 'critic_export_and_margin', applied_at: 42 },
      { version: 7, name: 'critic_retraining', applied_at: 42 },
      { version: 8, name: 'pair_votes', applied_at: 42 },
      { version: 9, name: 'critic_pair_watermark', applied_at: 42 },
      { version: 10, name: 'character_name', applied_at: 42 },
    ]);
    const tables = db.prepare("SELECT name FROM sqlite_schema WHERE type = 'table' ORDER BY name").pluck().all();
    expect(tables).toEqual(expect.arrayContaining(['meta', 'raters', 'ratings', 'schema_migrations', 'solution_payloads', 'solutions', 'tasks', 'critics', 'admin_log', 'critic_trainings', 'pair_votes']));
  });

  it('refuse a database newer than this server', () => {
    const db = openDatabase(':memory:');
    migrate(db);
    db.prepare('INSERT INTO schema_migrations VALUES (99, ?, 0)').run('future');
    expect(() => migrate(db)).toThrow('schema version 99');
  });

  it('roll back a failing migration whole', () => {
    const db = openDatabase(':memory:');
    const broken = [...loadMigrations(), { version: loadMigrations().length + 1, name: 'broken', sql: 'CREATE TABLE x (a); INSERT INTO nowhere VALUES (1);' }];
    expect(() => migrate(db, broken)).toThrow();
    expect(db.prepare("SELECT count(*) FROM sqlite_schema WHERE name = 'x'").pluck().get()).toBe(0);
    expect(db.prepare('SELECT max(version) FROM schema_migrations').pluck().get()).toBe(loadMigrations().length);
  });
});

describe('openDatabase', () => {
  it('opens a file in WAL mode with foreign keys on and a busy timeout, creating its folder', () => {
    const file = join(mkdtempSync(join(tmpdir(), 'crowdanim-db-')), 'nested', 'x.db');
    const db = openDatabase(file);
    expect(db.pragma('journal_mode', { simple: true })).toBe('wal');
    expect(db.pragma('foreign_keys', { simple: true })).toBe(1);
    expect(db.pragma('busy_timeout', { simple: true })).toBe(5000);
    db.close();
  });

  it('enforces one rating per rater per solution and foreign keys', () => {
    const db = openDatabase(':memory:');
    migrate(db);
    expect(() => db.prepare("INSERT INTO tasks (rater_id, solution_id, issued_at, expires_at) VALUES ('nobody', 1, 0, 1)").run()).toThrow(/FOREIGN KEY/);
    db.prepare("INSERT INTO raters (id, token_hash, created_at) VALUES ('r', x'00', 0)").run();
    db.prepare(
      "INSERT INTO solutions (skeleton, network, fitness, source, created_at, shuffle, terms) VALUES ('w', 'n', 1, 'api', 0, 0, '{}')",
    ).run();
    db.prepare("INSERT INTO tasks (rater_id, solution_id, issued_at, expires_at) VALUES ('r', 1, 0, 10), ('r', 1, 0, 10)").run();
    db.prepare("INSERT INTO ratings (rater_id, solution_id, task_id, value, created_at) VALUES ('r', 1, 1, 1, 0)").run();
    expect(() => db.prepare("INSERT INTO ratings (rater_id, solution_id, task_id, value, created_at) VALUES ('r', 1, 2, 0, 0)").run()).toThrow(/UNIQUE/);
    expect(() => db.prepare("INSERT INTO ratings (rater_id, solution_id, task_id, value, created_at) VALUES ('r', 1, 2, 2, 0)").run()).toThrow(/CHECK/);
  });
});
