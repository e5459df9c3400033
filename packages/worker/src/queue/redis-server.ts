/**
 * A real Redis server of its own for the tests and the benchmark: Debian's
 * `redis-server` (or REDIS_SERVER) on a free loopback port with a temporary
 * directory, no persistence; `stop()` ends it and removes the directory.
 * Never assumes one is running; a missing binary is an error that says how
 * to install it (scripts/ensure-redis.sh).
 */
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { createServer, type AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export interface RedisProcess {
  url: string;
  port: number;
  stop(): Promise<void>;
}

const BINARY = process.env.REDIS_SERVER ?? 'redis-server';

function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.on('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address() as AddressInfo;
      server.close(() => resolve(port));
    });
  });
}

export async function startRedis(timeoutMs = 10_000): Promise<RedisProcess> {
  const version = spawnSync(BINARY, ['--version'], { encoding: 'utf8' });
  if (version.error || version.status !== 0) {
    throw new Error(`${BINARY} is not installed (${version.error?.message ?? version.stderr}); run \`bash scripts/ensure-redis.sh\` (apt-get install redis-server)`);
  }
  const major = Number(/v=(\d+)/.exec(version.stdout)?.[1] ?? 0);
  if (major < 6) throw new Error(`${BINARY} is version ${major}; BullMQ needs Redis 6.2 or later (Debian's redis-server is 7)`);
  const port = await freePort();
  const dir = mkdtempSync(join(tmpdir(), 'crowdanim-redis-'));
  const child = spawn(
    BINARY,
    ['--port', String(port), '--bind', '127.0.0.1', '--dir', dir, '--save', '', '--appendonly', 'no', '--daemonize', 'no', '--loglevel', 'notice'],
    { stdio: ['ignore', 'pipe', 'pipe'] },
  );
  let output = '';
  const exited = new Promise<number | null>((resolve) => child.on('exit', (code) => resolve(code)));
  try {
    await new Promise<void>((resolve, reject) => {
      const timer = setTimeout(() => reject(new Error(`redis-server did not accept connections on port ${port} within ${timeoutMs} ms: ${output}`)), timeoutMs);
      const onData = (chunk: Buffer) => {
        output += chunk.toString();
        if (/Ready to accept connections/.test(output)) {
          clearTimeout(timer);
          resolve();
        }
      };
      child.stdout.on('data', onData);
      child.stderr.on('data', (chunk: Buffer) => (output += chunk.toString()));
      void exited.then((code) => {
        clearTimeout(timer);
        reject(new Error(`redis-server exited with code ${code} before it was ready: ${output}`));
      });
    });
  } catch (error) {
    child.kill('SIGKILL');
    rmSync(dir, { recursive: true, force: true });
    throw error;
  }
  let stopped: Promise<void> | undefined;
  return {
    url: `redis://127.0.0.1:${port}`,
    port,
    stop: () =>
      (stopped ??= (async () => {
        if (child.exitCode === null && child.signalCode === null) {
          child.kill('SIGTERM');
          await exited;
        }
        rmSync(dir, { recursive: true, force: true });
      })()),
  };
}
