/**
 * The crowd server as a child process (node --import tsx packages/server/src/main.ts)
 * on a free port, for the experiments and the worker's tests: resolves
 * when the server prints that it listens, never after a fixed wait.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { once } from 'node:events';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const REPO_ROOT = fileURLToPath(new URL('../../../../', import.meta.url));

export interface CrowdServerOptions {
  db: string;
  /** CROWDANIM_TARGET_VOTES (default 10). */
  votes?: number;
  /** CROWDANIM_ASSIGNMENT (default fewest). */
  assignment?: 'fewest' | 'active';
  /** CROWDANIM_SIMULATION: a simulated crowd only (default true). */
  simulation?: boolean;
  /** Further environment (CROWDANIM_ADMIN_TOKEN, CROWDANIM_CRITIC_RETRAIN_RATINGS, ...). */
  env?: Record<string, string>;
}

export interface CrowdServer {
  url: string;
  child: ChildProcess;
  /** What it wrote to stderr so far. */
  stderr: () => string;
  /** SIGTERM, and resolves once it has exited. */
  stop(): Promise<void>;
}

export async function startCrowdServer(options: CrowdServerOptions): Promise<CrowdServer> {
  const child = spawn(process.execPath, ['--import', 'tsx', 'src/main.ts'], {
    cwd: join(REPO_ROOT, 'packages/server'),
    env: {
      ...process.env,
      PORT: '0',
      HOST: '127.0.0.1',
      CROWDANIM_DB: options.db,
      CROWDANIM_TARGET_VOTES: String(options.votes ?? 10),
      CROWDANIM_ASSIGNMENT: options.assignment ?? 'fewest',
      CROWDANIM_SIMULATION: options.simulation === false ? '0' : '1',
      CROWDANIM_DEMO: '0',
      // A script is the crowd here: no rate limits.
      CROWDANIM_RATE_IP: '0',
      CROWDANIM_RATE_RATER: '0',
      CROWDANIM_RATE_RATER_CREATION: '0',
      CROWDANIM_RATE_UPLOAD: '0',
      CROWDANIM_RESIM_QUEUE: '1000',
      CROWDANIM_LOG_LEVEL: 'warn',
      ...options.env,
    },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let stdout = '';
  let stderr = '';
  child.stderr!.setEncoding('utf8').on('data', (chunk: string) => (stderr += chunk));
  const exited = once(child, 'exit');
  const url = await new Promise<string>((resolve, reject) => {
    child.stdout!.setEncoding('utf8').on('data', (chunk: string) => {
      stdout += chunk;
      const match = /listening on (http:\/\/\S+)/.exec(stdout);
      if (match) resolve(match[1]!);
    });
    void exited.then(([code, signal]) => reject(new Error(`the server exited (${code ?? signal}) before listening:\n${stderr}`)));
  });
  return {
    url,
    child,
    stderr: () => stderr,
    async stop() {
      if (child.exitCode !== null || child.signalCode !== null) return;
      child.kill('SIGTERM');
      await exited;
    },
  };
}
