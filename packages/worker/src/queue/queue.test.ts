import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { FITNESS_TERM_IDS } from '@crowdanim/core/schema';
import { createRng, parseExperimentConfig, randomGenome, resolveExperiment, type ExperimentConfig } from '@crowdanim/core/sim';
import { Queue, QueueEvents } from 'bullmq';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createNodePool } from '../node/node-pool.js';
import { PoolFailure } from '../pool.js';
import type { WorkerEvaluation } from '../protocol.js';
import { redisClient } from './connection.js';
import {
  decodeGenomes,
  decodeResults,
  DEFAULT_QUEUE_NAME,
  encodeGenomes,
  encodeResults,
  hashConfig,
  parseRedisUrl,
  QUEUE_PROTOCOL_VERSION,
  SHARD_JOB_NAME,
  type ShardJob,
} from './protocol.js';
import { QueuePool } from './queue-pool.js';
import { startRedis, type RedisProcess } from './redis-server.js';
import { serveQueue } from './serve.js';

const PACKAGE_DIR = new URL('../..', import.meta.url).pathname;
const BATCH = new URL('../cli/batch.ts', import.meta.url).pathname;
const SERVE = new URL('../cli/worker-serve.ts', import.meta.url).pathname;
const dir = mkdtempSync(join(tmpdir(), 'crowdanim-queue-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('queue protocol', () => {
  it('carries results bit for bit, -0 and clips included; NaN and ±Infinity arrive and are refused as by the local pool', () => {
    const terms = (values: Partial<WorkerEvaluation['terms']>) => ({ ...Object.fromEntries(FITNESS_TERM_IDS.map((id) => [id, 0.1 + 0.2])), ...values }) as WorkerEvaluation['terms'];
    const results: WorkerEvaluation[] = [
      { fitness: -0, terms: terms({ distance: 1e-310, energy: -0 }), steps: 3, terminated: false },
      { fitness: 12.5, terms: terms({}), steps: 0, terminated: true, clip: new Uint8Array([0, 1, 255]) },
    ];
    const back = decodeResults(encodeResults(results));
    expect(back).toEqual(results);
    expect(Object.is(back[0]!.fitness, -0)).toBe(true);
    for (const bad of [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY]) {
      expect(() => decodeResults(encodeResults([{ ...results[0]!, fitness: bad }]))).toThrow(/expected number/);
    }
  });

  it('carries genomes as float32, exactly', () => {
    const genomes = [new Float32Array([1.5, -0, 3e-39]), new Float32Array([Math.fround(0.1), 2, 3])];
    expect(decodeGenomes(encodeGenomes(genomes, 0, 2), 2)).toEqual(genomes);
    expect(() => decodeGenomes(encodeGenomes(genomes, 0, 2), 4)).toThrow(/do not split into 4 genomes/);
  });

  it('takes redis:// URLs only', () => {
    expect(parseRedisUrl('redis://127.0.0.1:6379').port).toBe('6379');
    expect(() => parseRedisUrl('http://x:1')).toThrow(/must be a redis:\/\//);
    expect(() => parseRedisUrl('nonsense')).toThrow(/must be a Redis URL/);
  });
});

interface Child {
  code: Promise<number | null>;
  output: () => string;
  pid: number;
  kill(signal: NodeJS.Signals): void;
  /** Resolves when stdout or stderr has printed a match. */
  waitFor(pattern: RegExp): Promise<void>;
}

function run(script: string, args: string[]): Child {
  const child = spawn(process.execPath, ['--import', 'tsx', script, ...args], { cwd: PACKAGE_DIR, env: { ...process.env, INIT_CWD: dir } });
  let output = '';
  const waiters: { pattern: RegExp; resolve: () => void }[] = [];
  const onData = (chunk: Buffer) => {
    output += chunk.toString();
    for (let i = waiters.length - 1; i >= 0; i--) {
      if (waiters[i]!.pattern.test(output)) waiters.splice(i, 1)[0]!.resolve();
    }
  };
  child.stdout.on('data', onData);
  child.stderr.on('data', onData);
  const code = new Promise<number | null>((resolve) => child.on('close', (c, signal) => resolve(c ?? (signal ? -1 : null))));
  return {
    code,
    output: () => output,
    pid: child.pid!,
    kill: (signal) => child.kill(signal),
    waitFor: (pattern) =>
      new Promise<void>((resolve, reject) => {
        if (pattern.test(output)) return resolve();
        waiters.push({ pattern, resolve });
        void code.then(() => reject(new Error(`${script} exited before printing ${pattern}: ${output}`)));
      }),
  };
}

describe('queue flags', () => {
  it.each([
    ['batch', BATCH, ['--queue', 'http://127.0.0.1:6379'], 2, /batch: --queue must be a redis:\/\/ \(or rediss:\/\/\) URL/],
    ['batch', BATCH, ['--queue', 'redis://127.0.0.1:6379', '--workers', '2'], 2, /--workers counts local threads/],
    ['batch', BATCH, ['--shard-size', '4'], 2, /--shard-size sizes the queue's jobs: give --queue too/],
    ['batch', BATCH, ['--population', '4', '--generations', '1', '--queue', 'redis://127.0.0.1:1'], 1, /batch: --queue: cannot reach Redis at redis:\/\/127\.0\.0\.1:1 \(ECONNREFUSED\)/],
    ['worker:serve', SERVE, [], 2, /worker:serve: --queue redis:\/\/HOST:PORT is required/],
    ['worker:serve', SERVE, ['--queue', 'redis://127.0.0.1:1', '--concurrency', '0'], 2, /--concurrency must be an integer of at least 1/],
    ['worker:serve', SERVE, ['--queue', 'redis://127.0.0.1:1'], 1, /worker:serve: cannot reach Redis at redis:\/\/127\.0\.0\.1:1 \(ECONNREFUSED\)/],
  ])('%s %s %j exits %i with a message naming the problem', async (_name, script, args, exit, message) => {
    const child = run(script, args);
    expect(await child.code, child.output()).toBe(exit);
    expect(child.output()).toMatch(message);
  });
});

describe('evaluation through a BullMQ queue on a real Redis', () => {
  let redis: RedisProcess;
  beforeAll(async () => {
    // Fails (never skips) when redis-server is missing: scripts/ensure-redis.sh installs it.
    redis = await startRedis();
  });
  afterAll(async () => {
    await redis?.stop();
  });

  const config = parseExperimentConfig({ population: 12, episodeSeconds: 1, seed: 3 });
  const experiment = resolveExperiment(config);
  const rng = createRng('seeded', 5);
  const genomes = Array.from({ length: 12 }, () => randomGenome(experiment.layout, rng));

  it('a QueuePool returns what the local pool returns, in order, bit for bit', async () => {
    const server = await serveQueue({ url: redis.url, concurrency: 2, log: () => {} });
    await server.ready;
    const pool = await QueuePool.connect({ url: redis.url, shardSize: 5 });
    const local = createNodePool({ workers: 2 });
    try {
      expect(await pool.workersServing()).toBe(1);
      pool.configure(config);
      local.configure(config);
      const [viaQueue, viaThreads] = await Promise.all([pool.evaluate(genomes), local.evaluate(genomes)]);
      expect(viaQueue).toEqual(viaThreads);
      expect(pool.lastTimings).toHaveLength(3);
      for (const t of pool.lastTimings) expect(t.roundTripMs).toBeGreaterThanOrEqual(t.evaluationMs);
      // A second generation under the same config, and clips.
      const clipped = await pool.evaluate(genomes.slice(0, 2), { recordClip: true });
      expect(clipped[0]!.clip).toBeInstanceOf(Uint8Array);
      expect(clipped[0]!.clip!.length).toBeGreaterThan(0);
    } finally {
      await Promise.all([pool.close(), local.close(), server.close()]);
    }
  });

  it('a shard that fails on every attempt fails the evaluation with a clear message', async () => {
    const logs: string[] = [];
    const server = await serveQueue({ url: redis.url, concurrency: 1, log: (line) => logs.push(line) });
    await server.ready;
    const pool = await QueuePool.connect({ url: redis.url, maxAttempts: 2 });
    try {
      // A config no worker can use: every attempt fails.
      pool.configure({ ...config, population: -1 } as unknown as ExperimentConfig);
      const failure = await pool.evaluate(genomes.slice(0, 3)).catch((error: unknown) => error);
      expect(failure).toBeInstanceOf(PoolFailure);
      expect((failure as Error).message).toMatch(/shard 0 of generation 0 \(genomes 0\.\.2\) failed on the queue after 2 attempts \(last: .*population.*\); stopping/);
      expect(logs.join('\n')).toMatch(/failed \(attempt 1 of 2\)/);
    } finally {
      await Promise.all([pool.close(), server.close()]);
    }
  });

  it('a worker refuses a config that does not match its hash, and drops jobs of a run no batch waits for, without retries', async () => {
    const logs: string[] = [];
    const server = await serveQueue({ url: redis.url, concurrency: 1, log: (line) => logs.push(line) });
    await server.ready;
    const clients = [redisClient(redis.url), redisClient(redis.url)] as const;
    const queue = new Queue(DEFAULT_QUEUE_NAME, { connection: clients[0] });
    const events = new QueueEvents(DEFAULT_QUEUE_NAME, { connection: clients[1] });
    const live = await QueuePool.connect({ url: redis.url }); // its run id has a liveness key
    try {
      await events.waitUntilReady();
      const configJson = JSON.stringify(config);
      const job = (runId: string, hash: string): ShardJob => ({
        v: QUEUE_PROTOCOL_VERSION, runId, generation: 0, shard: 0, start: 0, count: 1, config: configJson, configHash: hash, genomes: encodeGenomes(genomes, 0, 1), recordClip: false,
      });
      const tampered = await queue.add(SHARD_JOB_NAME, job(live.runId, hashConfig(configJson.replace('"seed":3', '"seed":4'))), { attempts: 3 });
      await expect(tampered.waitUntilFinished(events)).rejects.toThrow(/generation 0 shard 0: the config does not match its hash; refused/);
      const gone = await queue.add(SHARD_JOB_NAME, job('rgone', hashConfig(configJson)), { attempts: 3 });
      await expect(gone.waitUntilFinished(events)).rejects.toThrow(/the run is gone \(no batch waits for it\); dropped/);
      expect((await queue.getJob(tampered.id!))?.attemptsMade).toBe(1);
      expect((await queue.getJob(gone.id!))?.attemptsMade).toBe(1);
      expect(logs.join('\n')).toMatch(/run rgone generation 0 shard 0: no batch waits for this run any more; dropped/);
    } finally {
      await Promise.all([live.close(), events.close(), queue.close(), server.close()]);
      for (const client of clients) client.disconnect();
    }
  });

  it('fails fast when Redis cannot be reached', async () => {
    await expect(QueuePool.connect({ url: 'redis://127.0.0.1:1' })).rejects.toThrow(/cannot reach Redis at redis:\/\/127\.0\.0\.1:1 \(ECONNREFUSED\)/);
  });

  it('pnpm batch --queue with two worker:serve processes, one SIGKILLed mid-shard, writes the local run\'s result file; a killed batch resumes', async () => {
    // Episodes that run to the end, so a shard lasts long enough to be killed in.
    writeFileSync(join(dir, 'config.json'), JSON.stringify({ population: 16, generations: 4, episodeSeconds: 4, seed: 9, fitness: { terminate: false } }));
    const local = run(BATCH, ['--config', 'config.json', '--workers', '2', '--out', 'local.json']);
    expect(await local.code, local.output()).toBe(0);
    const reference = readFileSync(join(dir, 'local.json'), 'utf8');

    const serveArgs = ['--queue', redis.url, '--concurrency', '1', '--lock-ms', '2000'];
    const a = run(SERVE, serveArgs);
    const b = run(SERVE, serveArgs);
    const servers: Child[] = [a, b];
    try {
      await Promise.all([a.waitFor(/serving queue crowdanim-eval/), b.waitFor(/serving queue crowdanim-eval/)]);
      const batch = run(BATCH, ['--config', 'config.json', '--queue', redis.url, '--out', 'queue.json']);
      await batch.waitFor(/batch: queue: 2 workers serving/);
      // Freeze A as soon as it starts a shard of generation 1 (it cannot finish it), then kill it.
      await a.waitFor(/generation [1-3] shard \d+: evaluating/);
      a.kill('SIGSTOP');
      a.kill('SIGKILL');
      expect(await a.code).toBe(-1);
      expect(await batch.code, batch.output()).toBe(0);
      expect(readFileSync(join(dir, 'queue.json'), 'utf8')).toBe(reference);
      expect(b.output()).toMatch(/stalled .*back in the queue/);
      expect(batch.output()).toMatch(/batch: queue: 1 worker serving \(was 2\)/);

      // A batch SIGKILLed after a checkpoint, resumed through the queue, ends with the same file.
      const c = run(SERVE, serveArgs);
      servers.push(c);
      await c.waitFor(/serving queue/);
      const first = run(BATCH, ['--config', 'config.json', '--queue', redis.url, '--out', 'resumed.json', '--checkpoint', 'resumed.checkpoint.json']);
      await first.waitFor(/^generation 1 /m);
      first.kill('SIGKILL');
      expect(await first.code).toBe(-1);
      const resumed = run(BATCH, ['--resume', 'resumed.checkpoint.json', '--queue', redis.url]);
      // SIGTERM to a worker while it evaluates one of the resumed run's shards: it finishes and returns it, then exits 0.
      await resumed.waitFor(/\(run r[0-9a-f]+,/);
      const runId = /\(run (r[0-9a-f]+),/.exec(resumed.output())![1]!;
      await c.waitFor(new RegExp(`run ${runId} generation \\d+ shard \\d+: evaluating`));
      c.kill('SIGTERM');
      expect(await c.code, c.output()).toBe(0);
      // A shard takes a few hundred ms here: the signal arrives while it runs, and its result still goes back.
      expect(c.output()).toMatch(new RegExp(`worker:serve: SIGTERM: finishing 1 running shard[^]*run ${runId} generation \\d+ shard \\d+: 8 genomes in[^]*worker:serve: stopped`));
      expect(await resumed.code, resumed.output()).toBe(0);
      expect(readFileSync(join(dir, 'resumed.json'), 'utf8')).toBe(reference);

      // SIGTERM: a worker finishes what it runs and exits 0.
      b.kill('SIGTERM');
      expect(await b.code, b.output()).toBe(0);
      expect(b.output()).toMatch(/worker:serve: SIGTERM: finishing \d running shard/);
      expect(b.output()).toMatch(/worker:serve: stopped/);
    } finally {
      for (const s of servers) s.kill('SIGKILL');
      await Promise.all(servers.map((s) => s.code));
    }
  }, 300_000);
});
