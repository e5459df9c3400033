import { mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PassThrough } from 'node:stream';
import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { openDatabase } from '../db/open.js';
import { createApp } from '../http/app.js';
import { openTestPgStore, testPgUrl } from '../test-support/pg-test-store.js';
import { insertEpisodeSolutions } from '../test-support/episode-solutions.js';
import { insertSolution, makeSqliteApp, newRater, snapshot, sqliteSql } from '../test-support/harness.js';
import { runAdmin } from './admin.js';
import { runClipExport } from './clip-export.js';
import { createRng, decodeClip, decodeGenome, encodeGenome, findCycle, parseExperimentConfig, randomGenome, resolveExperiment, runEpisode, skeletonSpecOf } from '@crowdanim/core/sim';
import { readDemoSet } from '../demo/load.js';
import { runExport } from './export.js';

/** A database file with two solutions and one vote, made through the app. */
async function fixture() {
  const dir = mkdtempSync(join(tmpdir(), 'crowdanim-cli-'));
  const file = join(dir, 'crowd.db');
  const h = await makeSqliteApp({ db: openDatabase(file), goldRate: 0 });
  const first = await insertSolution(h.app);
  const rater = await newRater(h.app);
  const task = (await request(h.app).post('/api/tasks').set('Authorization', rater.auth)).body as { taskId: number };
  await request(h.app).post(`/api/tasks/${task.taskId}/rating`).set('Authorization', rater.auth).send({ value: 1, glitch: true }).expect(201);
  await insertSolution(h.app, { fitness: 2 });
  h.db.close();
  return { dir, file, first, raterId: rater.raterId };
}

function capture() {
  const lines: string[] = [];
  return { lines, push: (line: string) => void lines.push(line) };
}

describe('pnpm crowd:admin', () => {
  it('marks gold, hides, bans and lists the log (via cli), on the database directly', async () => {
    const { file, first, raterId } = await fixture();
    const out = capture();
    expect(await runAdmin(['gold', String(first), 'good', '--db', file], out.push)).toBe(0);
    expect(await runAdmin(['hide', '2', '--db', file], out.push)).toBe(0);
    expect(await runAdmin(['ban', raterId, '--db', file], out.push)).toBe(0);
    expect(await runAdmin(['refit', '--db', file], out.push)).toBe(0);
    expect(await runAdmin(['log', '--db', file], out.push)).toBe(0);
    expect(out.lines[0]).toMatch(new RegExp(`^gold solution:${first} \\{"label":"good"\\} \\(admin log 1\\)$`));
    expect(out.lines.join('\n')).toContain('refit: 1 votes');
    const db = openDatabase(file);
    expect(db.prepare('SELECT gold, hidden, vote_count, gold_count FROM solutions ORDER BY id').all()).toEqual([
      { gold: 1, hidden: 0, vote_count: 0, gold_count: 1 },
      { gold: null, hidden: 1, vote_count: 0, gold_count: 0 },
    ]);
    expect(db.prepare('SELECT banned FROM raters').pluck().get()).toBe(1);
    expect(db.prepare('SELECT via, action FROM admin_log ORDER BY id').all()).toEqual([
      { via: 'cli', action: 'gold' },
      { via: 'cli', action: 'hide' },
      { via: 'cli', action: 'ban' },
    ]);
    db.close();
  });

  it('exits 2 on bad arguments and 1 on an unknown target, changing nothing', async () => {
    const { file, first } = await fixture();
    const before = await (async () => {
      const db = openDatabase(file);
      const s = await snapshot(sqliteSql(db));
      db.close();
      return s;
    })();
    const bad: [string[], number, string][] = [
      [[], 2, 'a command is missing'],
      [['promote', '1'], 2, 'unknown command "promote"'],
      [['gold', String(first), 'great'], 2, 'the class is good, poor or none'],
      [['gold', 'x', 'good'], 2, 'a solution id is a positive integer'],
      [['gold', String(first)], 2, 'the class is missing'],
      [['ban', 'not-a-uuid'], 2, 'a rater id is a UUID'],
      [['hide', '1', '2'], 2, 'too many arguments'],
      [['hide', '1', '--force'], 2, "Unknown option '--force'"],
      [['hide', '999'], 1, 'no solution 999'],
      [['ban', '00000000-0000-4000-8000-000000000000'], 1, 'no rater'],
    ];
    for (const [args, code, message] of bad) {
      const err = capture();
      expect([args.join(' '), await runAdmin([...args, '--db', file], () => {}, err.push)]).toEqual([args.join(' '), code]);
      expect(err.lines.join('\n')).toContain(message);
    }
    const db = openDatabase(file);
    expect(await snapshot(sqliteSql(db))).toEqual(before);
    db.close();
  });
});

describe('pnpm crowd:admin retrain', () => {
  it('trains the critic in the command, records the attempt (via cli), and says why when it cannot', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'crowdanim-cli-'));
    const file = join(dir, 'crowd.db');
    const env = { CROWDANIM_CRITIC_MIN_SOLUTIONS: '10', CROWDANIM_CRITIC_MIN_VOTES: '4' };
    const h = await makeSqliteApp({ db: openDatabase(file) });
    const solutions = await insertEpisodeSolutions(h.app, 12, 7);
    h.db.close();

    const err = capture();
    expect(await runAdmin(['retrain', '--db', file], () => {}, err.push, env)).toBe(1);
    expect(err.lines.join('\n')).toContain('retrain rejected: a critic needs 10 labelled solutions (each with at least 4 votes); there are 0');
    expect(await runAdmin(['retrain', 'now', '--db', file], () => {}, err.push, env)).toBe(2);
    expect(await runAdmin(['retrain', '--db', file], () => {}, err.push, { CROWDANIM_CRITIC_MIN_SOLUTIONS: '3' })).toBe(2);
    expect(err.lines.at(-1)).toMatch(/CROWDANIM_CRITIC_MIN_SOLUTIONS="3": must be at least 8/);

    const db = openDatabase(file);
    const median = [...solutions.map((s) => s.distance)].sort((a, b) => a - b)[6]!;
    for (const { id, distance } of solutions) db.prepare('UPDATE solutions SET vote_sum = ?, vote_count = 5, load = 5 WHERE id = ?').run(distance >= median ? 4 : 1, id);
    db.close();
    const out = capture();
    expect(await runAdmin(['retrain', '--db', file], out.push, err.push, env)).toBe(0);
    expect(out.lines[0]).toMatch(/^retrain: critic 1 is the newest \(AUC [0-9.]+, accuracy [0-9.]+, 12 solutions, 60 ratings\) \(training 2\)$/);
    const after = openDatabase(file);
    expect(after.prepare('SELECT via, action, target FROM admin_log ORDER BY id').all()).toEqual([
      { via: 'cli', action: 'critic_retrain', target: 'training:1' },
      { via: 'cli', action: 'critic_retrain', target: 'training:2' },
    ]);
    expect(after.prepare("SELECT count(*) FROM solutions WHERE critic_id = 1").pluck().get()).toBe(12);
    after.close();
  });
});

describe('pnpm clip:export', () => {
  it('writes a stored solution or a batch result as glTF, BVH, DragonBones or JSON, offline; bad input exits 2 and writes nothing', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'crowdanim-clip-'));
    const file = join(dir, 'crowd.db');
    const h = await makeSqliteApp({ db: openDatabase(file) });
    const { id } = (await insertEpisodeSolutions(h.app, 1, 3))[0]!;
    h.db.close();
    const out = capture();
    for (const format of ['gltf', 'bvh', 'dragonbones', 'json']) {
      expect(await runClipExport(['--db', file, '--id', String(id), '--format', format, '--out', join(dir, `a.${format}`)], out.push)).toBe(0);
    }
    expect(JSON.parse(readFileSync(join(dir, 'a.gltf'), 'utf8'))).toMatchObject({ asset: { version: '2.0' }, skins: [{ name: 'walker-v1' }], animations: [{ name: 'whole' }] });
    expect(JSON.parse(readFileSync(join(dir, 'a.dragonbones'), 'utf8'))).toMatchObject({ name: `crowdanim-${id}`, version: '5.5', armature: [{ name: 'walker-v1', animation: [{ name: 'whole', duration: 30 }] }] });
    expect(readFileSync(join(dir, 'a.bvh'), 'utf8')).toMatch(/^HIERARCHY\nROOT torso/);
    expect(JSON.parse(readFileSync(join(dir, 'a.json'), 'utf8'))).toMatchObject({ skeleton: 'walker-v1', fps: 30 });
    expect(out.lines[0]).toMatch(/^clip:export: 31 frames of walker-v1 at 30 fps as gltf to .*; animations: whole\)$/);

    // A batch result with a stairs scenario: its best is re-simulated, and the JSON clip carries the world.
    const config = parseExperimentConfig({ episodeSeconds: 1, scenarios: [{ terrain: { kind: 'stairs' } }] });
    const genome = encodeGenome(randomGenome(resolveExperiment(config).layout, createRng('seeded', 1)));
    writeFileSync(join(dir, 'result.json'), JSON.stringify({ format: 'crowdanim-batch-result', version: 1, config, history: [], best: { genome, fitness: 0 } }));
    expect(await runClipExport(['--result', join(dir, 'result.json'), '--format', 'json', '--out', join(dir, 'r.json')], out.push)).toBe(0);
    expect(JSON.parse(readFileSync(join(dir, 'r.json'), 'utf8'))).toMatchObject({ version: 2, world: { terrain: 'stairs' } });

    writeFileSync(join(dir, 'not-a-result.json'), JSON.stringify({ format: 'something' }));
    const bad: [string[], string][] = [
      [['--id', String(id), '--db', file, '--format', 'fbx', '--out', join(dir, 'x')], '--format must be one of gltf, bvh, dragonbones, json, not "fbx"'],
      [['--id', String(id), '--db', file, '--format', 'gltf'], '--out FILE is missing'],
      [['--format', 'gltf', '--out', join(dir, 'x')], 'give either --id N'],
      [['--id', 'x', '--db', file, '--format', 'gltf', '--out', join(dir, 'x')], 'a solution id is a positive integer'],
      [['--result', join(dir, 'not-a-result.json'), '--format', 'gltf', '--out', join(dir, 'x')], 'not a pnpm batch result file'],
      [['--result', join(dir, 'missing.json'), '--format', 'gltf', '--out', join(dir, 'x')], 'ENOENT'],
    ];
    for (const [args, message] of bad) {
      const err = capture();
      expect(await runClipExport(args, () => {}, err.push), args.join(' ')).toBe(2);
      expect(err.lines.join('\n')).toContain(message);
    }
    const unknown = capture();
    expect(await runClipExport(['--id', '999', '--db', file, '--format', 'gltf', '--out', join(dir, 'x')], () => {}, unknown.push)).toBe(1);
    expect(unknown.lines[0]).toContain('no solution 999');
    expect(readdirSync(dir).filter((f) => f.startsWith('x'))).toEqual([]);
  });

  it('--cycle root|inplace writes the gait cycle of a walk; a motion without one exits 1 with the reason, a bad value 2', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'crowdanim-clip-cycle-'));
    const demo = readDemoSet().solutions.find((s) => s.name === 'walker walks, seed 9')!;
    writeFileSync(join(dir, 'walk.json'), JSON.stringify({ format: 'crowdanim-batch-result', version: 1, config: demo.config, history: [], best: { genome: demo.genome, fitness: demo.fitness } }));
    const config = parseExperimentConfig(demo.config);
    const recorded = decodeClip(runEpisode(config, decodeGenome(demo.genome)).clip);
    const cycle = findCycle(recorded, skeletonSpecOf(config));
    if (!cycle.found) throw new Error(`the demo walker has no cycle: ${cycle.message}`);
    const out = capture();
    for (const variant of ['root', 'inplace']) {
      expect(await runClipExport(['--result', join(dir, 'walk.json'), '--format', 'json', '--cycle', variant, '--out', join(dir, `${variant}.json`)], out.push)).toBe(0);
      const clip = JSON.parse(readFileSync(join(dir, `${variant}.json`), 'utf8')) as { frames: number[][][] };
      expect(clip.frames).toHaveLength(cycle.endFrame - cycle.startFrame + 1);
      const travel = clip.frames.at(-1)![0]![0]! - clip.frames[0]![0]![0]!;
      expect(travel).toBeCloseTo(variant === 'root' ? cycle.travel.x : 0, 6);
    }
    expect(out.lines[0]).toMatch(/\(the root cycle\) as json/);
    // glTF and DragonBones: the three animations in one file, the one --cycle names first.
    for (const format of ['gltf', 'dragonbones']) {
      expect(await runClipExport(['--result', join(dir, 'walk.json'), '--format', format, '--cycle', 'inplace', '--out', join(dir, `walk.${format}`)], out.push)).toBe(0);
      expect(out.lines.at(-1)).toMatch(/\(the inplace cycle\) as .*; animations: cycle_inplace, whole, cycle_root\)$/);
    }
    const data = JSON.parse(readFileSync(join(dir, 'walk.dragonbones'), 'utf8')) as { armature: { animation: { name: string; duration: number }[] }[] };
    expect(data.armature[0]!.animation.map((a) => [a.name, a.duration])).toEqual([
      ['cycle_inplace', cycle.endFrame - cycle.startFrame],
      ['whole', recorded.frames.length - 1],
      ['cycle_root', cycle.endFrame - cycle.startFrame],
    ]);
    const err = capture();
    expect(await runClipExport(['--result', join(dir, 'walk.json'), '--format', 'bvh', '--cycle', 'loop', '--out', join(dir, 'x')], () => {}, err.push)).toBe(2);
    expect(err.lines[0]).toContain('--cycle must be one of whole, root, inplace, not "loop"');
    // A one-second episode is too short for a cycle.
    const short = parseExperimentConfig({ episodeSeconds: 1 });
    const genome = encodeGenome(randomGenome(resolveExperiment(short).layout, createRng('seeded', 1)));
    writeFileSync(join(dir, 'short.json'), JSON.stringify({ format: 'crowdanim-batch-result', version: 1, config: short, history: [], best: { genome, fitness: 0 } }));
    const none = capture();
    expect(await runClipExport(['--result', join(dir, 'short.json'), '--format', 'gltf', '--cycle', 'root', '--out', join(dir, 'x')], () => {}, none.push)).toBe(1);
    expect(none.lines[0]).toMatch(/no gait cycle \((too_short|fell)\)/);
    expect(readdirSync(dir).filter((f) => f.startsWith('x'))).toEqual([]);
  });
});

describe('pnpm crowd:export', () => {
  it('writes the same streams as the API, to stdout or atomically to a file', async () => {
    const { dir, file } = await fixture();
    const stdout = new PassThrough();
    const chunks: Buffer[] = [];
    stdout.on('data', (chunk: Buffer) => chunks.push(chunk));
    expect(await runExport(['votes', '--db', file], stdout)).toBe(0);
    const votes = JSON.parse(Buffer.concat(chunks).toString('utf8')) as { value: number; glitch: boolean; rater: string }[];
    expect(votes).toEqual([expect.objectContaining({ value: 1, glitch: true, gold: false })]);
    expect(votes[0]!.rater).toMatch(/^[0-9a-f]{16}$/);

    const err = capture();
    expect(await runExport(['solutions', '--format', 'csv', '--out', join(dir, 'solutions.csv'), '--db', file], undefined, err.push)).toBe(0);
    const csv = readFileSync(join(dir, 'solutions.csv'), 'utf8').trim().split('\r\n');
    expect(csv[0]!.split(',')).toEqual(expect.arrayContaining(['average', 'votes', 'weighted', 'glitchFlags', 'gold']));
    expect(csv).toHaveLength(3);
    expect(readdirSync(dir).filter((f) => f.includes('.partial-'))).toEqual([]);

    // Pair votes, gold pairs marked (none in this crowd: a header only).
    expect(await runExport(['pair-votes', '--format', 'csv', '--out', join(dir, 'pairs.csv'), '--db', file], undefined, err.push)).toBe(0);
    expect(readFileSync(join(dir, 'pairs.csv'), 'utf8')).toBe('id,rater,left,right,choice,createdAt,simulated,gold\r\n');
  });

  it('exits 2 naming the mistake', async () => {
    const { file } = await fixture();
    for (const [args, message] of [
      [[], 'solutions or votes'],
      [['ratings'], 'solutions or votes'],
      [['votes', '--format', 'xml'], '--format must be json or csv'],
      [['votes', '--gzip'], "Unknown option '--gzip'"],
      [['votes', '--db', '/nonexistent/crowd.db'], 'there is no database at /nonexistent/crowd.db'],
    ] as [string[], string][]) {
      const err = capture();
      expect(await runExport(args.includes('--db') ? args : [...args, '--db', file], new PassThrough(), err.push)).toBe(2);
      expect(err.lines.join('\n')).toContain(message);
    }
  });
});

describe('the commands on PostgreSQL', () => {
  it('crowd:admin, crowd:export and clip:export take a postgres:// URL for --db', async () => {
    const opened = await openTestPgStore();
    const app = createApp({ store: opened.store, now: Date.now, clientDir: '/nonexistent/client/dist', goldRate: 0, criticRetrain: { everyRatings: 0 } });
    await app.locals.services.ready();
    const first = await insertSolution(app);
    const rater = await newRater(app);
    const task = (await request(app).post('/api/tasks').set('Authorization', rater.auth)).body as { taskId: number };
    await request(app).post(`/api/tasks/${task.taskId}/rating`).set('Authorization', rater.auth).send({ value: 1, glitch: false }).expect(201);
    // The test's own schema, as a server on that database would have it (search_path in the URL's options).
    const url = new URL(testPgUrl());
    url.searchParams.set('options', `-c search_path=${opened.schema}`);
    const db = url.toString();

    const out = capture();
    expect(await runAdmin(['gold', String(first), 'good', '--db', db], out.push)).toBe(0);
    expect(await runAdmin(['log', '--db', db], out.push)).toBe(0);
    expect(out.lines.join('\n')).toContain(`gold solution:${first}`);
    expect(await opened.sql.value('SELECT gold FROM solutions WHERE id = ?', first)).toBe(1);

    const stdout = new PassThrough();
    const chunks: Buffer[] = [];
    stdout.on('data', (chunk: Buffer) => chunks.push(chunk));
    expect(await runExport(['votes', '--db', db], stdout)).toBe(0);
    expect(JSON.parse(Buffer.concat(chunks).toString('utf8'))).toEqual([expect.objectContaining({ value: 1, gold: true })]);

    const dir = mkdtempSync(join(tmpdir(), 'crowdanim-cli-pg-'));
    const { id: simulated } = (await insertEpisodeSolutions(app, 1, 3))[0]!;
    expect(await runClipExport(['--id', String(simulated), '--db', db, '--format', 'bvh', '--out', join(dir, 'a.bvh')], () => {})).toBe(0);
    expect(readFileSync(join(dir, 'a.bvh'), 'utf8')).toMatch(/^HIERARCHY/);

    const down = capture();
    expect(await runAdmin(['log', '--db', 'postgres://crowd:hunter2@127.0.0.1:1/crowd'], () => {}, down.push)).toBe(1);
    expect(down.lines).toEqual(['crowd:admin: cannot reach PostgreSQL at postgres://crowd:***@127.0.0.1:1/crowd (ECONNREFUSED): start it, or check CROWDANIM_DB']);
    await opened.store.close();
  });
});
