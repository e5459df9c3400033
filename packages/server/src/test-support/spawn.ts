/**
 * Runs the real server command (node --import tsx src/main.ts) as a child
 * process, and waits for events, never for fixed times.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { once } from 'node:events';
import { SERVER_DIR } from '../config/paths.js';

export interface ServerProcess {
  child: ChildProcess;
  url: string;
  stdout: () => string;
  stderr: () => string;
  /** Resolves with the exit code (null when killed) and signal. */
  exited: Promise<{ code: number | null; signal: NodeJS.Signals | null }>;
}

export function runServer(args: string[], env: Record<string, string>): { child: ChildProcess; out: { stdout: string; stderr: string }; exited: ServerProcess['exited'] } {
  const child = spawn(process.execPath, ['--import', 'tsx', 'src/main.ts', ...args], {
    cwd: SERVER_DIR,
    env: { ...process.env, CROWDANIM_LOG_LEVEL: 'warn', ...env },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  const out = { stdout: '', stderr: '' };
  child.stdout!.setEncoding('utf8').on('data', (chunk: string) => (out.stdout += chunk));
  child.stderr!.setEncoding('utf8').on('data', (chunk: string) => (out.stderr += chunk));
  const exited = once(child, 'exit').then(([code, signal]) => ({ code: code as number | null, signal: signal as NodeJS.Signals | null }));
  return { child, out, exited };
}

/** Starts the server on a free port and resolves once it says it listens. */
export async function startServerProcess(args: string[], env: Record<string, string>): Promise<ServerProcess> {
  const { child, out, exited } = runServer(args, { PORT: '0', ...env });
  const url = await new Promise<string>((resolve, reject) => {
    const onData = () => {
      const match = /listening on (http:\/\/[^\s]+)/.exec(out.stdout);
      if (match) {
        child.stdout!.off('data', onData);
        resolve(match[1]!);
      }
    };
    child.stdout!.on('data', onData);
    void exited.then(({ code, signal }) => reject(new Error(`the server exited (${code ?? signal}) before listening:\n${out.stderr}`)));
  });
  return { child, url, stdout: () => out.stdout, stderr: () => out.stderr, exited };
}
