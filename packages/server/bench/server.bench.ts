/**
 * `pnpm --filter @crowdanim/server bench`: the crowd server under load, on
 * loopback.
 *
 * 1. The real server (src/main.ts as a child process: helmet, pino request
 *    logs to a file, zod validation, rate limits raised out of the way but
 *    still evaluated, SQLite in WAL mode on a temporary file) with a few
 *    thousand stored solutions. 16 raters, each on its own keep-alive
 *    connection (one autocannon instance each, so each keeps its token),
 *    loop "POST /api/tasks, POST /api/tasks/:id/rating" for DURATION_S.
 * 2. The ceiling: the same two requests against a bare Express 5 + helmet
 *    app (bench/bare-app.ts) with no database or logic.
 * 3. Re-simulation: median round trip of uploading a paper walker (10 s,
 *    21:30:30:30:4, no early termination: all 600 steps) to the real server.
 *
 * 4. PostgreSQL: a PostgreSQL 15 server of the benchmark's own
 *    (test-support's startPostgres: a temporary directory, fsync off);
 *    first pgbench on a scratch database of it (Debian's, beside initdb:
 *    `-b tpcb-like`, scale 10, 8 clients on 2 threads, prepared,
 *    BENCH_PGBENCH_SECONDS, 20 by default), then the same solutions copied
 *    (crowd:migrate-db) into another database, BENCH_PG_RATERS (40)
 *    raters against one instance on it, then against two instances on the
 *    one database (raters split between them). On this two-core machine
 *    the two instances, PostgreSQL and the load generator share the cores,
 *    so the second figure shows the multi-instance path under contention
 *    (row locks, advisory locks, shared rate limits), not scaling. The
 *    table's cpu ms/trip counts the crowd servers; pg cpu ms counts
 *    PostgreSQL's processes.
 *
 * Also prints how many lease and vote writes shared a transaction (the
 * server logs its group commit's totals when it shuts down).
 *
 * Prints a table, then `key: value` lines: ratings_per_s, p99_ms (per
 * request, both kinds), bare_round_trips_per_s, ratio_vs_bare, resim_ms,
 * pgbench_tpcb_tps, pg_ratings_per_s, pg_ratio_vs_pgbench, pg_p99_ms,
 * pg2_ratings_per_s, pg2_p99_ms, and pg2_solutions_over_target (0: no
 * solution leased past the target). BENCH_ONLY=sqlite or pg runs one part.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { once } from 'node:events';
import { closeSync, mkdtempSync, openSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import autocannon from 'autocannon';
import { decodeGenome, encodeGenome, parseExperimentConfig, runEpisode } from '@crowdanim/core/sim';
import { SERVER_DIR } from '../src/config/paths.js';
import { migrate } from '../src/db/migrate.js';
import { openDatabase } from '../src/db/open.js';
import { readDemoSet } from '../src/demo/load.js';
import { runMigrateDb } from '../src/cli/migrate-db.js';
import { redactUrl } from '../src/db/engine.js';
import { createPgPool } from '../src/db/pg/pool.js';
import { createRepositories } from '../src/repositories/index.js';
import { findPostgresBin, startPostgres, type PostgresProcess } from '../src/test-support/postgres-server.js';
import { drawShuffle } from '../src/services/rating-loop/index.js';

const RATERS = Number(process.env.BENCH_RATERS ?? 16);
/** Raters on PostgreSQL (the figure: 40). */
const PG_RATERS = Number(process.env.BENCH_PG_RATERS ?? 40);
/** `sqlite`, `pg` or both (default): which parts to run, for a quicker look at one engine. */
const PARTS = new Set((process.env.BENCH_ONLY ?? 'sqlite,pg').split(','));
const PGBENCH_SECONDS = Number(process.env.BENCH_PGBENCH_SECONDS ?? 20);
const DURATION_S = Number(process.env.BENCH_DURATION_S ?? 10);
const SOLUTIONS = Number(process.env.BENCH_SOLUTIONS ?? 4000);
const UPLOADS = 15;
const RAISED = '10000000';

async function freePort(): Promise<number> {
  const server = createServer();
  server.listen(0, '127.0.0.1');
  await once(server, 'listening');
  const port = (server.address() as { port: number }).port;
  server.close();
  await once(server, 'close');
  return port;
}

/**
 * Starts a child with its stdout on a file (the request logs go straight to
 * disk, as in production, not through a pipe this busy process would have
 * to drain) and waits for its "listening on URL" line there.
 */
async function startChild(args: string[], env: Record<string, string>, logFile: string): Promise<{ child: ChildProcess; url: string }> {
  const port = await freePort();
  const out = openSync(logFile, 'w');
  const child = spawn(process.execPath, args, {
    cwd: SERVER_DIR,
    env: { ...process.env, NODE_ENV: 'production', PORT: String(port), ...env },
    stdio: ['ignore', out, 'inherit'],
  });
  closeSync(out);
  let exited = false;
  child.once('exit', () => (exited = true));
  for (const started = Date.now(); Date.now() - started < 60_000; ) {
    const match = /listening on (http:\/\/\S+)/.exec(readFileSync(logFile, 'utf8'));
    if (match) return { child, url: match[1]! };
    if (exited) throw new Error(`${args.join(' ')} exited with ${child.exitCode} before listening`);
    await new Promise((resolve) => setTimeout(resolve, 50));
  }
  throw new Error(`${args.join(' ')} did not listen within 60 s`);
}

async function stop(child: ChildProcess): Promise<void> {
  if (child.exitCode !== null) return;
  child.kill('SIGTERM');
  await once(child, 'exit');
}

/** CPU seconds a process has used (user + system, all threads), from /proc; NaN where there is no /proc. */
function cpuSeconds(pid: number | undefined): number {
  try {
    const fields = readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1]!.split(' ');
    return (Number(fields[11]) + Number(fields[12])) / 100;
  } catch {
    return NaN;
  }
}

/**
 * CPU seconds of a PostgreSQL server's processes (the postmaster listening
 * on `port` and its children: backends, writer, autovacuum), by pid, from
 * /proc; empty where there is none.
 */
function postgresCpu(port: number): Map<number, number> {
  const cpu = new Map<number, number>();
  try {
    const procs = readdirSync('/proc').filter((name) => /^\d+$/.test(name));
    const stat = (pid: string) => readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1]!.split(' ');
    const postmaster = procs.find((pid) => {
      try {
        const args = readFileSync(`/proc/${pid}/cmdline`, 'utf8').split('\0');
        return args.some((arg) => arg.endsWith('/postgres')) && args.includes('-p') && args[args.indexOf('-p') + 1] === String(port);
      } catch {
        return false;
      }
    });
    if (!postmaster) return cpu;
    for (const pid of procs) {
      try {
        const fields = stat(pid);
        if (pid === postmaster || fields[1] === postmaster) cpu.set(Number(pid), (Number(fields[11]) + Number(fields[12])) / 100);
      } catch {
        // gone meanwhile
      }
    }
  } catch {
    // no /proc
  }
  return cpu;
}

/** CPU seconds PostgreSQL's processes used between two postgresCpu() readings (those that ended meanwhile are missed). */
function postgresCpuBetween(before: Map<number, number>, after: Map<number, number>): number {
  let sum = 0;
  for (const [pid, seconds] of after) sum += seconds - (before.get(pid) ?? 0);
  return sum;
}

interface LoadResult {
  roundTripsPerS: number;
  requestsPerS: number;
  p50: number;
  p99: number;
  errors: number;
  non2xx: number;
  /** Server CPU time per round trip (ms). */
  cpuMsPerTrip: number;
  /** PostgreSQL's CPU time per round trip (ms); NaN without it. */
  pgCpuMsPerTrip: number;
}

function percentile(sorted: Float64Array, p: number): number {
  if (sorted.length === 0) return NaN;
  return sorted[Math.min(sorted.length - 1, Math.floor((p / 100) * sorted.length))]!;
}

/** Each autocannon instance's per-loop context: its rater's header and the task in hand. */
interface RaterContext {
  auth: string;
  taskId?: number | undefined;
}
const ctx = (context: object) => context as RaterContext;

/** RATERS autocannon instances of one connection each, all at once, for DURATION_S; rater i talks to urls[i % urls.length]; CPU is summed over `pids`. */
async function load(urls: string[], tokens: string[], pids: (number | undefined)[], pgPort?: number): Promise<LoadResult> {
  let votes = 0;
  const cpuOf = (): number => pids.reduce<number>((sum, pid) => sum + cpuSeconds(pid), 0);
  const cpuBefore = cpuOf();
  const pgBefore = pgPort === undefined ? undefined : postgresCpu(pgPort);
  const latencies: number[] = [];
  const instances = tokens.map((token, i) =>
    autocannon({
      url: urls[i % urls.length]!,
      connections: 1,
      pipelining: 1,
      duration: DURATION_S,
      initialContext: { auth: `Bearer ${token}` },
      requests: [
        {
          method: 'POST',
          path: '/api/tasks',
          setupRequest: (req, context) => ({ ...req, headers: { ...req.headers, authorization: ctx(context).auth } }),
          onResponse: (status, body, context) => {
            ctx(context).taskId = status === 201 ? (JSON.parse(body) as { taskId: number }).taskId : undefined;
          },
        },
        {
          method: 'POST',
          setupRequest: (req, context) => {
            const { auth, taskId } = ctx(context);
            // No task (204): returning nothing restarts this rater's loop.
            if (taskId === undefined) return undefined as unknown as typeof req;
            return {
              ...req,
              path: `/api/tasks/${taskId}/rating`,
              headers: { ...req.headers, authorization: auth, 'content-type': 'application/json' },
              body: `{"value":${taskId % 2}}`,
            };
          },
          onResponse: (status) => {
            if (status === 201) votes++;
          },
        },
      ],
    }),
  );
  for (const instance of instances) {
    (instance as unknown as NodeJS.EventEmitter).on('response', (_client: unknown, _status: number, _bytes: number, ms: number) => latencies.push(ms));
  }
  const results = await Promise.all(instances);
  const cpu = cpuOf() - cpuBefore;
  const pgCpu = pgPort === undefined || !pgBefore ? NaN : postgresCpuBetween(pgBefore, postgresCpu(pgPort));
  const sorted = Float64Array.from(latencies).sort();
  const seconds = results.reduce((s, r) => Math.max(s, r.duration), 0);
  return {
    roundTripsPerS: votes / seconds,
    requestsPerS: latencies.length / seconds,
    p50: percentile(sorted, 50),
    p99: percentile(sorted, 99),
    errors: results.reduce((n, r) => n + r.errors + r.timeouts, 0),
    non2xx: results.reduce((n, r) => n + r.non2xx, 0),
    cpuMsPerTrip: (cpu * 1000) / votes,
    pgCpuMsPerTrip: (pgCpu * 1000) / votes,
  };
}

/** A new database on the benchmark's PostgreSQL server; its URL. */
async function createPgDatabase(serverUrl: string, name: string): Promise<string> {
  const admin = createPgPool(serverUrl, { max: 1 });
  await admin.query(`CREATE DATABASE ${name}`);
  await admin.end();
  const url = new URL(serverUrl);
  url.pathname = `/${name}`;
  return url.toString();
}

/** Solutions whose votes plus open leases exceed the target after the two-instance run (must be 0). */
async function countOverTarget(url: string): Promise<number> {
  const pool = createPgPool(url, { max: 1 });
  try {
    return Number((await pool.query<{ n: number }>('SELECT count(*) AS n FROM solutions WHERE vote_count + open_leases > 10')).rows[0]!.n);
  } finally {
    await pool.end();
  }
}

/**
 * PostgreSQL's own figure on the same server: pgbench (Debian's, beside
 * initdb) on a scratch database of its own, TPC-B-like, scale 10, 8
 * clients on 2 threads, prepared statements, PGBENCH_SECONDS; the scratch
 * database is dropped afterwards. Its transactions per second.
 */
async function runPgbench(serverUrl: string): Promise<number> {
  const bin = findPostgresBin();
  if (!bin) throw new Error('pgbench not found (PostgreSQL is not installed): run `bash scripts/ensure-postgres.sh`');
  const url = await createPgDatabase(serverUrl, 'pgbench_scratch');
  const { hostname, port } = new URL(url);
  const args = ['-h', hostname, '-p', port, '-U', 'postgres'];
  const run = (extra: string[]) =>
    new Promise<string>((resolve, reject) => {
      const child = spawn(join(bin, 'pgbench'), [...args, ...extra, 'pgbench_scratch'], { stdio: ['ignore', 'pipe', 'pipe'] });
      let out = '';
      child.stdout.on('data', (chunk: Buffer) => (out += chunk.toString()));
      child.stderr.on('data', (chunk: Buffer) => (out += chunk.toString()));
      child.on('error', reject);
      child.on('exit', (code) => (code === 0 ? resolve(out) : reject(new Error(`pgbench ${extra.join(' ')} exited with ${code}:\n${out}`))));
    });
  await run(['-i', '-s', '10', '-q']);
  const out = await run(['-b', 'tpcb-like', '-c', '8', '-j', '2', '-T', String(PGBENCH_SECONDS), '-M', 'prepared']);
  const tps = /tps = ([0-9.]+) \(without initial connection time\)/.exec(out);
  if (!tps) throw new Error(`no tps figure in pgbench's output:\n${out}`);
  const admin = createPgPool(serverUrl, { max: 1 });
  await admin.query('DROP DATABASE pgbench_scratch');
  await admin.end();
  return Number(tps[1]);
}

function seedDatabase(file: string): void {
  const db = openDatabase(file);
  migrate(db);
  const repos = createRepositories(db);
  const demo = readDemoSet().solutions.find((s) => s.skeleton === 'walker-v1')!;
  const config = parseExperimentConfig(demo.config);
  const result = runEpisode(config, decodeGenome(demo.genome));
  db.transaction(() => {
    for (let i = 0; i < SOLUTIONS; i++) {
      repos.solutions.insert({
        skeleton: 'walker-v1',
        network: '21:30:30:30:4',
        fitness: result.fitness,
        source: 'batch',
        parentId: null,
        generation: 0,
        contributorId: null,
        createdAt: Date.now(),
        shuffle: drawShuffle(),
        terms: JSON.stringify(result.terms),
        config: JSON.stringify(config),
        genome: Buffer.from(decodeGenome(demo.genome).buffer),
        clip: result.clip,
      });
    }
  })();
  db.close();
}

/** The crowd server's environment: the demo set off, limits raised out of the way but still evaluated. */
const SERVER_ENV = {
  CROWDANIM_DEMO: '0',
  CROWDANIM_LOG_LEVEL: process.env.BENCH_LOG_LEVEL ?? 'info',
  CROWDANIM_TARGET_VOTES: '10',
  CROWDANIM_RATE_IP: RAISED,
  CROWDANIM_RATE_RATER: RAISED,
  CROWDANIM_RATE_RATER_CREATION: RAISED,
  CROWDANIM_RATE_UPLOAD: RAISED,
};

async function createRaters(url: string, n: number): Promise<string[]> {
  const tokens: string[] = [];
  for (let i = 0; i < n; i++) {
    const res = await fetch(`${url}/api/raters`, { method: 'POST' });
    tokens.push(((await res.json()) as { token: string }).token);
  }
  return tokens;
}

async function resimulation(url: string, token: string): Promise<{ median: number; min: number }> {
  // The paper's walker (config version 1), as this figure has always measured: the costliest built-in network.
  const demo = readDemoSet().solutions.find((s) => s.skeleton === 'walker-v1' && s.config.version === 1 && s.gold === undefined)!;
  const config = { version: 1, skeleton: 'walker-v1', episodeSeconds: 10, fitness: { preset: 'walk', terminate: false } };
  const genome = decodeGenome(demo.genome);
  const fitness = runEpisode(config, genome).fitness;
  const body = JSON.stringify({ config, genome: encodeGenome(genome), fitness, source: 'batch' });
  const times: number[] = [];
  for (let i = 0; i < UPLOADS + 3; i++) {
    const start = performance.now();
    const res = await fetch(`${url}/api/solutions`, {
      method: 'POST',
      headers: { authorization: `Bearer ${token}`, 'content-type': 'application/json' },
      body,
    });
    await res.arrayBuffer();
    if (res.status !== 201) throw new Error(`upload answered ${res.status}`);
    if (i >= 3) times.push(performance.now() - start);
  }
  times.sort((a, b) => a - b);
  return { median: times[Math.floor(times.length / 2)]!, min: times[0]! };
}

const dir = mkdtempSync(join(process.env.BENCH_TMP ?? tmpdir(), 'crowdanim-bench-'));
const dbFile = join(dir, 'bench.db');
const children: ChildProcess[] = [];
let postgres: PostgresProcess | undefined;
try {
  console.log(`seeding ${SOLUTIONS} solutions into ${dbFile} ...`);
  seedDatabase(dbFile);

  const keys: [string, string][] = [];
  const table: [string, LoadResult][] = [];
  const notes: string[] = [];
  if (PARTS.has('sqlite')) {
    const server = await startChild(
      [...(process.env.BENCH_PROFILE ? ['--cpu-prof', `--cpu-prof-dir=${process.env.BENCH_PROFILE}`] : []), '--import', 'tsx', 'src/main.ts', '--db', dbFile],
      SERVER_ENV,
      join(dir, 'server.log'),
    );
    children.push(server.child);
    const tokens = await createRaters(server.url, RATERS + 1);
    const uploader = tokens.pop()!;
    console.log(`crowd server at ${server.url}: ${RATERS} raters, ${DURATION_S} s ...`);
    const crowd = await load([server.url], tokens, [server.child.pid]);
    const resim = await resimulation(server.url, uploader);
    await stop(server.child);
    const committed = /"groupCommit":\{"transactions":(\d+),"units":(\d+)\}/.exec(readFileSync(join(dir, 'server.log'), 'utf8'));

    const bare = await startChild([...(process.env.BENCH_PROFILE ? ['--cpu-prof', `--cpu-prof-dir=${process.env.BENCH_PROFILE}/bare`] : []), '--import', 'tsx', 'bench/bare-app.ts'], {}, join(dir, 'bare.log'));
    children.push(bare.child);
    console.log(`bare Express 5 + helmet at ${bare.url}: ${RATERS} raters, ${DURATION_S} s ...`);
    const ceiling = await load([bare.url], tokens, [bare.child.pid]);
    await stop(bare.child);
    table.push(['crowd server', crowd], ['bare express+helmet', ceiling]);
    if (committed) notes.push(`group commit: ${(Number(committed[2]) / Number(committed[1])).toFixed(2)} lease or vote writes per transaction (${committed[1]} transactions)`);
    notes.push(`walker upload (600 steps, re-simulated): median ${resim.median.toFixed(1)} ms, fastest ${resim.min.toFixed(1)} ms over ${UPLOADS}`);
    keys.push(
      ['ratings_per_s', crowd.roundTripsPerS.toFixed(1)],
      ['p99_ms', crowd.p99.toFixed(2)],
      ['bare_round_trips_per_s', ceiling.roundTripsPerS.toFixed(1)],
      ['ratio_vs_bare', (crowd.roundTripsPerS / ceiling.roundTripsPerS).toFixed(3)],
      ['resim_ms', resim.median.toFixed(1)],
    );
  }

  if (PARTS.has('pg')) {
    // PostgreSQL: pgbench's figure on a scratch database of the benchmark's own server, then the same solutions copied
    // into another database of it (pnpm crowd:migrate-db's code), one instance, then two instances on the one database
    // (each rater on one of them).
    postgres = await startPostgres();
    console.log(`pgbench -b tpcb-like, scale 10, 8 clients, ${PGBENCH_SECONDS} s, prepared ...`);
    const pgbenchTps = await runPgbench(postgres.url);
    const pgUrl = await createPgDatabase(postgres.url, 'bench');
    console.log(`copying the database into PostgreSQL (${redactUrl(pgUrl)}) ...`);
    if ((await runMigrateDb(['--from', dbFile, '--to', pgUrl], () => undefined, console.error)) !== 0) throw new Error('the copy into PostgreSQL failed');
    const pgEnv = { ...SERVER_ENV, CROWDANIM_DB: pgUrl };
    const pg1 = await startChild(
      [...(process.env.BENCH_PROFILE ? ['--cpu-prof', `--cpu-prof-dir=${process.env.BENCH_PROFILE}/pg`] : []), '--import', 'tsx', 'src/main.ts'],
      pgEnv,
      join(dir, 'pg1.log'),
    );
    children.push(pg1.child);
    const pgTokens = await createRaters(pg1.url, PG_RATERS);
    console.log(`crowd server on PostgreSQL at ${pg1.url}: ${PG_RATERS} raters, ${DURATION_S} s ...`);
    const onPg = await load([pg1.url], pgTokens, [pg1.child.pid], postgres.port);
    const pg2 = await startChild(['--import', 'tsx', 'src/main.ts'], pgEnv, join(dir, 'pg2.log'));
    children.push(pg2.child);
    const pg2Tokens = await createRaters(pg1.url, PG_RATERS);
    console.log(`two crowd servers on one PostgreSQL at ${pg1.url} and ${pg2.url}: ${PG_RATERS} raters split between them, ${DURATION_S} s ...`);
    const onPg2 = await load([pg1.url, pg2.url], pg2Tokens, [pg1.child.pid, pg2.child.pid], postgres.port);
    await Promise.all([stop(pg1.child), stop(pg2.child)]);
    const overTarget = await countOverTarget(pgUrl);
    table.push(['on PostgreSQL, 1 inst.', onPg], ['on PostgreSQL, 2 inst.', onPg2]);
    // Both runs of the first instance and the second's: how many leases and votes shared a call.
    const pgCommits = ['pg1.log', 'pg2.log'].map((file) => /"groupCommit":\{"transactions":(\d+),"units":(\d+)\}/.exec(readFileSync(join(dir, file), 'utf8')));
    const [calls, units] = pgCommits.reduce(([t, u], m) => (m ? [t + Number(m[1]), u + Number(m[2])] : [t, u]), [0, 0]);
    if (calls > 0) notes.push(`PostgreSQL: ${(units / calls).toFixed(2)} lease or vote writes per call (${calls} calls)`);
    notes.push(`pgbench: ${pgbenchTps.toFixed(0)} TPC-B-like transactions per second`);
    keys.push(
      ['pgbench_tpcb_tps', pgbenchTps.toFixed(1)],
      ['pg_ratings_per_s', onPg.roundTripsPerS.toFixed(1)],
      ['pg_ratio_vs_pgbench', (onPg.roundTripsPerS / pgbenchTps).toFixed(3)],
      ['pg_p99_ms', onPg.p99.toFixed(2)],
      ['pg2_ratings_per_s', onPg2.roundTripsPerS.toFixed(1)],
      ['pg2_p99_ms', onPg2.p99.toFixed(2)],
      ['pg2_solutions_over_target', String(overTarget)],
    );
  }

  const row = (name: string, r: LoadResult) =>
    `${name.padEnd(22)} ${r.roundTripsPerS.toFixed(0).padStart(10)} ${r.requestsPerS.toFixed(0).padStart(10)} ${r.p50.toFixed(2).padStart(8)} ${r.p99.toFixed(2).padStart(8)} ${String(r.errors).padStart(7)} ${String(r.non2xx).padStart(7)} ${r.cpuMsPerTrip.toFixed(3).padStart(12)} ${(Number.isNaN(r.pgCpuMsPerTrip) ? '' : r.pgCpuMsPerTrip.toFixed(3)).padStart(10)}`;
  console.log('');
  console.log(`${'target'.padEnd(22)} ${'trips/s'.padStart(10)} ${'req/s'.padStart(10)} ${'p50 ms'.padStart(8)} ${'p99 ms'.padStart(8)} ${'errors'.padStart(7)} ${'non2xx'.padStart(7)} ${'cpu ms/trip'.padStart(12)} ${'pg cpu ms'.padStart(10)}`);
  for (const [name, result] of table) console.log(row(name, result));
  for (const note of notes) console.log(note);
  console.log('');
  for (const [key, value] of keys) console.log(`${key}: ${value}`);
} finally {
  for (const child of children) if (child.exitCode === null) child.kill('SIGKILL');
  await postgres?.stop();
  rmSync(dir, { recursive: true, force: true });
}
