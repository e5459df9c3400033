import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createServer, type AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';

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
    [['--preset', 'fastest'], /--preset must be one of default, paper, got "fastest"/],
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
    expect(defaults.config).toMatchObject({ version: 2, observation: 'gait', network: { hidden: [8] }, control: { actuation: 'servo' }, optimizer: { id: 'sep-cma-es' } });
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
