/**
 * The checkpointer thread: its own connection to the database file copies
 * committed WAL frames into the database (PRAGMA wal_checkpoint(PASSIVE),
 * which never blocks the writer) every intervalMs, so the fsync a
 * checkpoint needs happens here and not inside a request's commit.
 */
import { parentPort, workerData } from 'node:worker_threads';
import Database from 'better-sqlite3';
import { z } from 'zod';

const data = z.object({ entry: z.string(), file: z.string(), intervalMs: z.int().positive() }).parse(workerData);
const port = parentPort;
if (!port) throw new Error('checkpoint-worker.ts must run in a worker thread');

const db = new Database(data.file, { fileMustExist: true });
db.pragma('busy_timeout = 1000');
db.pragma('wal_autocheckpoint = 0');
const checkpoint = () => db.pragma('wal_checkpoint(PASSIVE)');

const timer = setInterval(checkpoint, data.intervalMs);
port.on('message', (message: unknown) => {
  if (z.literal('stop').safeParse(message).success) {
    clearInterval(timer);
    checkpoint();
    db.close();
    port.postMessage('stopped');
    port.close();
  }
});
port.postMessage('ready');
