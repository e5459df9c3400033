import { once } from 'node:events';
import type { Worker } from 'node:worker_threads';
import { spawnTsWorker } from '../threads/spawn.js';
import type { Db } from './open.js';

const ENTRY = new URL('./checkpoint-worker.ts', import.meta.url);
/** SQLite's own default: checkpoint once the WAL holds this many pages. */
const AUTO_CHECKPOINT_PAGES = 1000;

/**
 * Moves WAL checkpoints off the request path: the main connection stops
 * checkpointing on commit (wal_autocheckpoint = 0) and a worker thread with
 * its own connection checkpoints every intervalMs. Should that thread die,
 * the main connection checkpoints on commit again, as SQLite does by default.
 */
export class Checkpointer {
  private constructor(
    private readonly db: Db,
    private readonly worker: Worker,
  ) {}

  static async start(db: Db, file: string, intervalMs = 500, onError?: (error: Error) => void): Promise<Checkpointer> {
    const worker = spawnTsWorker(ENTRY, { file, intervalMs });
    const [message] = (await Promise.race([once(worker, 'message'), once(worker, 'error').then(([e]) => Promise.reject(e as Error))])) as [unknown];
    if (message !== 'ready') throw new Error(`the checkpoint thread said ${String(message)}`);
    db.pragma('wal_autocheckpoint = 0');
    const checkpointer = new Checkpointer(db, worker);
    worker.on('error', (error: Error) => onError?.(error));
    worker.on('exit', () => {
      if (db.open) db.pragma(`wal_autocheckpoint = ${AUTO_CHECKPOINT_PAGES}`);
    });
    return checkpointer;
  }

  /** A last checkpoint, then the thread ends. */
  async stop(): Promise<void> {
    if (this.worker.threadId === -1) return;
    const exited = once(this.worker, 'exit');
    this.worker.postMessage('stop');
    await exited;
  }
}
