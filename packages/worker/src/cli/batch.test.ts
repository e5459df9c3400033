import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createServer as createHttpServer, type Server } from 'node:http';
import { createServer, type AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { DEFAULT_NATURALNESS_WEIGHT, encodeGenome, FEATURE_COUNT, parseExperimentConfig, runExperiment, type ExperimentConfig } from '@crowdanim/core/sim';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startCrowdServer, type CrowdServer } from '../crowd/server-process.js';
import { publishSolutions } from './server-api.js';

const BATCH = new URL('./batch.ts', import.meta.url).pathname;
/** tsx resolves from the package; relative paths resolve from INIT_CWD, as under pnpm. */
const PACKAGE_DIR = new URL('../..', import.meta.url).pathname;
const dir = mkdtempSync(join(tmpdir(), 'crowdanim-batch-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

interface Child {
  code: Promise<number | null>;
  stdout: () => string;
  stderr: () => string;
  kill(signal: NodeJS.Signals): void;
  /** Resolves when stdout has printed a line matching the pattern. */
  waitFor(pattern: RegExp): Promise<void>;
}

function batch(args: string[]): Child {
  const child = spawn(process.execPath, ['--import', 'tsx', BATCH, ...args], { cwd: PACKAGE_DIR, env: { ...process.env, INIT_CWD: dir } });
  let stdout = '';
  let stderr = '';
  const waiters: { pattern: RegExp; resolve: () => void }[] = [];
  child.stdout.on('data', (chunk: Buffer) => {
    stdout += chunk.toString();
    for (const w of waiters.splice(0)) (w.pattern.test(stdout) ? w.resolve : (x: () => void) => waiters.push({ ...w, resolve: x }))(w.resolve);
  });
  child.stderr.on('data', (chunk: Buffer) => (stderr += chunk.toString()));
  const code = new Promise<number | null>((resolve) => child.on('close', (c, signal) => resolve(c ?? (signal ? -1 : null))));
  return {
    code,
    stdout: () => stdout,
    stderr: () => stderr,
    kill: (signal) => child.kill(signal),
    waitFor: (pattern) =>
      new Promise<void>((resolve, reject) => {
        if (pattern.test(stdout)) return resolve();
        waiters.push({ pattern, resolve });
        void code.then(() => reject(new Error(`batch exited before printing ${pattern}: ${stderr}`)));
      }),
  };
}

/** A loopback port nobody listens on: bound by the OS, then released. */
function closedPort(): Promise<number> {
  return new Promise((resolve) => {
    const server = createServer();
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address() as AddressInfo;
      server.close(() => resolve(port));
    });
  });
}

const experiment = ['--population', '8', '--generations', '6', '--episode-seconds', '1.5', '--seed', '4', '--workers', '2'];

describe('pnpm batch', () => {
  it('prints help and exits 0', async () => {
    const child = batch(['--help']);
    expect(await child.code).toBe(0);
    expect(child.stdout()).toMatch(/--seed-from URL/);
  });

  it.each([
    [['--bogus'], /Unknown option '--bogus'/],
    [['--population', 'many'], /--population must be an integer/],
    [['--population', '2'], /population: Too small/],
    [['--optimizer', 'pso'], /optimizer\.id: unknown optimizer "pso"/],
    [['--skeleton', 'spider'], /skeleton: unknown skeleton "spider"/],
    [['--resume', 'missing.json'], /--resume .*missing\.json: no such file/],
    [['--publish', 'ftp://x'], /--publish must be an http\(s\) URL/],
    [['--preset', 'fastest'], /--preset must be one of default, fast, paper, got "fastest"/],
    [['--preset', 'paper', '--config', 'x.json'], /--preset and --config both give the starting config/],
  ])('rejects %j with exit 2 and a message naming it', async (args, message) => {
    const child = batch(args);
    expect(await child.code).toBe(2);
    expect(child.stderr()).toMatch(message);
  });

  it('--preset paper runs the paper\'s setting (version 1: 21:30:30:30:4, torques, DE), the default the walking one', async () => {
    const out = join(dir, 'paper.json');
    const paper = batch(['--preset', 'paper', '--population', '8', '--generations', '1', '--episode-seconds', '1', '--workers', '1', '--out', 'paper.json']);
    expect(await paper.code, paper.stderr()).toBe(0);
    const result = JSON.parse(readFileSync(out, 'utf8')) as { config: Record<string, unknown> };
    expect(result.config).toMatchObject({ version: 1, observation: 'paper', network: { hidden: [30, 30, 30] }, control: { actuation: 'torque' }, optimizer: { id: 'de' } });
    const plain = batch(['--population', '8', '--generations', '1', '--episode-seconds', '1', '--workers', '1', '--out', 'default.json']);
    expect(await plain.code, plain.stderr()).toBe(0);
    const defaults = JSON.parse(readFileSync(join(dir, 'default.json'), 'utf8')) as { config: Record<string, unknown> };
    expect(defaults.config).toMatchObject({
      version: 3,
      observation: 'gait',
      network: { hidden: [8], symmetric: true },
      control: { actuation: 'servo', clock: 'adaptive' },
      fitness: { preset: 'natural-walk' },
      optimizer: { id: 'sep-cma-es' },
    });
    // The result carries the best's gait report.
    expect(defaults).toMatchObject({ gait: { version: 1, legLength: expect.any(Number) as number } });
  });

  it('names the bad field of a --config file', async () => {
    writeFileSync(join(dir, 'bad.json'), JSON.stringify({ episodeSeconds: 120, network: { hidden: [0] } }));
    const child = batch(['--config', 'bad.json']);
    expect(await child.code).toBe(2);
    expect(child.stderr()).toMatch(/episodeSeconds: Too big/);
    expect(child.stderr()).toMatch(/network\.hidden\[0\]/);
  });

  it('after SIGINT or SIGKILL, --resume ends with the same result file as an uninterrupted run', async () => {
    const straight = batch([...experiment, '--out', 'straight.json']);
    expect(await straight.code).toBe(0);
    expect(straight.stdout().trim().split('\n')).toHaveLength(6);
    const reference = readFileSync(join(dir, 'straight.json'), 'utf8');
    expect(JSON.parse(reference).history).toHaveLength(6);

    for (const signal of ['SIGINT', 'SIGKILL'] as const) {
      const out = `${signal}.json`;
      const checkpoint = `${signal}.checkpoint.json`;
      const first = batch([...experiment, '--out', out, '--checkpoint', checkpoint]);
      await first.waitFor(/^generation 2 /m);
      first.kill(signal);
      const code = await first.code;
      expect(code, first.stderr()).toBe(signal === 'SIGINT' ? 130 : -1);
      const saved = JSON.parse(readFileSync(join(dir, checkpoint), 'utf8'));
      expect(saved.run.generation).toBeGreaterThanOrEqual(3);
      expect(saved.run.generation).toBeLessThan(6);
      const resumed = batch(['--resume', checkpoint]);
      expect(await resumed.code).toBe(0);
      expect(readFileSync(join(dir, out), 'utf8')).toBe(reference);
    }
  });

  it('writes the result file and reports clearly when the --publish server is down', async () => {
    const port = await closedPort();
    const child = batch(['--population', '4', '--generations', '1', '--episode-seconds', '1', '--workers', '1', '--out', 'down.json', '--publish', `http://127.0.0.1:${port}`]);
    expect(await child.code).toBe(1);
    expect(child.stderr()).toContain(`could not reach the server at http://127.0.0.1:${port} (ECONNREFUSED)`);
    expect(child.stderr()).toMatch(/the result file .*down\.json was written/);
    expect(JSON.parse(readFileSync(join(dir, 'down.json'), 'utf8')).history).toHaveLength(1);
  });
});

/** A valid critic: a linear model with zero weights scores every motion 0.5. */
const criticModel = (id: string, extra: Record<string, unknown> = {}) => ({
  format: 1,
  featureVersion: 1,
  id,
  hidden: [],
  mean: Array<number>(FEATURE_COUNT).fill(0),
  scale: Array<number>(FEATURE_COUNT).fill(1),
  weights: encodeGenome(new Float32Array(FEATURE_COUNT + 1)),
  ...extra,
});
const report = (id: number) => ({
  id,
  createdAt: '2026-12-17T00:00:00.000Z',
  ratings: 120,
  solutions: 40,
  metrics: { auc: 0.875, accuracy: 0.8, trainSamples: 40, heldOutSamples: 40, folds: 5 },
  model: criticModel(`critic-${id}`),
});

/** A tiny stand-in for the server's critic routes (node:http), answering from `routes` by path. */
async function criticServer(routes: Record<string, [number, unknown]>): Promise<{ url: string; server: Server; asked: string[] }> {
  const asked: string[] = [];
  const server = createHttpServer((req, res) => {
    asked.push(req.url ?? '');
    const [status, body] = routes[req.url ?? ''] ?? [404, { error: { code: 'not_found', message: `no route ${req.url}` } }];
    res.writeHead(status, { 'content-type': 'application/json' }).end(JSON.stringify(body));
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  return { url: `http://127.0.0.1:${(server.address() as AddressInfo).port}`, server, asked };
}

interface Result {
  config: ExperimentConfig;
  best: { terms: Record<string, number> };
}
const tiny = ['--population', '4', '--generations', '1', '--episode-seconds', '1', '--workers', '1'];

describe('pnpm batch --critic', () => {
  let stub: Awaited<ReturnType<typeof criticServer>>;
  let empty: Awaited<ReturnType<typeof criticServer>>;
  beforeAll(async () => {
    stub = await criticServer({
      '/api/critic': [200, report(7)],
      '/api/critic/3': [200, report(3)],
      '/api/critic/8': [200, { ...report(8), model: criticModel('critic-8', { featureVersion: 2 }) }],
    });
    empty = await criticServer({
      '/api/critic/status': [
        200,
        {
          critic: null,
          retrain: { enabled: true, everyRatings: 200, minSolutions: 30, minVotes: 3, labelledSolutions: 12, ratingsSinceLast: 41, solutionsNeeded: 18, ratingsNeeded: 159, running: false },
          lastTraining: null,
        },
      ],
    });
  });
  afterAll(() => {
    stub?.server.close();
    empty?.server.close();
  });

  it('takes a server\'s newest critic or one by id into fitness.critic, naturalness weighted by the default unless told', async () => {
    const newest = batch([...tiny, '--critic', stub.url, '--out', 'critic-newest.json']);
    expect(await newest.code, newest.stderr()).toBe(0);
    expect(newest.stderr()).toMatch(new RegExp(`critic: critic-7 from http://127\\.0\\.0\\.1:\\d+, 5-fold AUC 0\\.875, 40 solutions, 120 ratings; naturalness weight ${DEFAULT_NATURALNESS_WEIGHT}\n`));
    const a = JSON.parse(readFileSync(join(dir, 'critic-newest.json'), 'utf8')) as Result;
    expect(a.config.fitness.critic).toEqual(criticModel('critic-7'));
    expect(a.config.fitness.weights).toEqual({ naturalness: DEFAULT_NATURALNESS_WEIGHT });
    // Zero weights score every motion 0.5, and the term is in the result.
    expect(a.best.terms.naturalness).toBe(0.5);

    const one = batch([...tiny, '--critic', `${stub.url}/api/critic/3`, '--naturalness-weight', '2', '--out', 'critic-3.json']);
    expect(await one.code, one.stderr()).toBe(0);
    const b = JSON.parse(readFileSync(join(dir, 'critic-3.json'), 'utf8')) as Result;
    expect(b.config.fitness.critic?.id).toBe('critic-3');
    expect(b.config.fitness.weights.naturalness).toBe(2);
    expect(stub.asked).toEqual(['/api/critic', '/api/critic/3']);
  });

  it('takes a file holding a critic report or a bare model', async () => {
    writeFileSync(join(dir, 'report.json'), JSON.stringify(report(5)));
    writeFileSync(join(dir, 'model.json'), JSON.stringify(criticModel('critic-local')));
    const fromReport = batch([...tiny, '--critic', 'report.json', '--out', 'critic-report.json']);
    expect(await fromReport.code, fromReport.stderr()).toBe(0);
    expect((JSON.parse(readFileSync(join(dir, 'critic-report.json'), 'utf8')) as Result).config.fitness.critic?.id).toBe('critic-5');
    const fromModel = batch([...tiny, '--critic', 'model.json', '--naturalness-weight', '0.25', '--out', 'critic-model.json']);
    expect(await fromModel.code, fromModel.stderr()).toBe(0);
    const config = (JSON.parse(readFileSync(join(dir, 'critic-model.json'), 'utf8')) as Result).config;
    expect(config.fitness).toMatchObject({ critic: criticModel('critic-local'), weights: { naturalness: 0.25 } });
    expect(fromModel.stderr()).toContain('critic: critic-local from model.json; naturalness weight 0.25');
  });

  it.each([
    ['a weight of 0', () => ['--critic', 'model.json', '--naturalness-weight', '0'], /--naturalness-weight must be a finite number above 0, got "0"/],
    ['a negative weight', () => ['--critic', 'model.json', '--naturalness-weight=-1'], /--naturalness-weight must be a finite number above 0/],
    ['an infinite weight', () => ['--critic', 'model.json', '--naturalness-weight', 'Infinity'], /--naturalness-weight must be a finite number above 0/],
    ['a weight without a critic', () => ['--naturalness-weight', '1'], /--naturalness-weight weights the critic's term: give --critic too/],
    ['a missing file', () => ['--critic', 'nothing.json'], /--critic nothing\.json: cannot read the file \(ENOENT\)/],
    ['a file that is not a critic', () => ['--critic', 'not-critic.json'], /--critic not-critic\.json: not a critic model \(.*weights/],
    ['a critic of other motion features', () => ['--critic', 'old-features.json'], /the critic reads motion features version 0, this build computes version 1/],
    ['an unknown critic id', () => ['--critic', `${stub.url}/api/critic/9`], /--critic http:.*\/api\/critic\/9: the server has no critic 9 \(not_found/],
    ['a server critic of other features', () => ['--critic', `${stub.url}/api/critic/8`], /motion features version 2, this build computes version 1/],
    [
      'a server without a critic',
      () => ['--critic', empty.url],
      /the server has no critic yet: 12 labelled solutions \(3\+ votes each\) of the 30 a critic needs: 18 more; 159 more ratings before it retrains by itself \(every 200\)/,
    ],
    ['a critic with --resume', () => ['--resume', 'x.json', '--critic', 'model.json'], /--resume continues the checkpoint's own experiment; drop --population, --generations, --episode-seconds, --critic/],
  ])('refuses %s: exit 2, a message, nothing written', async (_what, args, message) => {
    writeFileSync(join(dir, 'model.json'), JSON.stringify(criticModel('critic-local')));
    writeFileSync(join(dir, 'not-critic.json'), JSON.stringify(criticModel('critic-x', { weights: encodeGenome(new Float32Array(3)) })));
    writeFileSync(join(dir, 'old-features.json'), JSON.stringify({ model: criticModel('critic-old', { featureVersion: 0 }) }));
    const out = `refused-${_what.replace(/\W+/g, '-')}.json`;
    const child = batch([...tiny, ...args(), '--out', out]);
    expect(await child.code, child.stderr()).toBe(2);
    expect(child.stderr()).toMatch(message);
    expect(existsSync(join(dir, out))).toBe(false);
  });
});

describe('pnpm batch --seed-from', () => {
  let server: CrowdServer;
  const base = { episodeSeconds: 1, population: 8, generations: 1 };
  beforeAll(async () => {
    server = await startCrowdServer({ db: join(dir, 'seeds.db'), simulation: false });
    const setups: Record<string, unknown>[] = [
      {},
      { network: { hidden: [4] } },
      { seed: 2 },
      { control: { actuation: 'torque' } },
      { network: { hidden: [] } },
      { observation: 'extended' },
      { seed: 3 },
    ];
    for (const setup of setups) {
      const run = runExperiment({ ...base, ...setup, population: 4 });
      const [outcome] = await publishSolutions(server.url, [{ config: run.config, solution: run.best! }]);
      expect(outcome?.accepted, outcome?.error).toBe(true);
    }
  });
  afterAll(() => server?.stop());

  it('puts the compatible top-rated genomes first, in the server\'s rating order, and says what it left out', async () => {
    const listing = (await (await fetch(`${server.url}/api/solutions?skeleton=walker-v1&sort=rating&limit=100`)).json()) as { items: { id: number }[] };
    const compatibleIds: number[] = [];
    for (const { id } of listing.items) {
      const detail = (await (await fetch(`${server.url}/api/solutions/${id}`)).json()) as { config: unknown };
      const config = parseExperimentConfig(detail.config);
      if (config.network.hidden.join() === '8' && config.control.actuation === 'servo' && config.observation === 'gait') compatibleIds.push(id);
    }
    expect(compatibleIds).toHaveLength(3);
    const expected = await Promise.all(compatibleIds.map(async (id) => Buffer.from(await (await fetch(`${server.url}/api/solutions/${id}/genome`)).arrayBuffer()).toString('base64')));

    const child = batch(['--population', '8', '--generations', '1', '--episode-seconds', '1', '--workers', '1', '--seed-from', server.url, '--top', '5', '--out', 'seeded.json']);
    expect(await child.code, child.stderr()).toBe(0);
    expect(child.stderr()).toContain(
      `seed-from: 3 compatible of 7 top-rated; left out 4: 2 other network, 1 other observation, 1 other actuation (walker-v1 at ${server.url}); solutions ${compatibleIds.join(', ')} first in the initial population`,
    );
    const result = JSON.parse(readFileSync(join(dir, 'seeded.json'), 'utf8')) as Result;
    expect(result.config.initialPopulation).toEqual(expected);
  });
});
