// worker_threads entry for the server's TypeScript workers: registers tsx's
// ESM loader in this thread, then imports the module named by
// workerData.entry (a file URL). A .ts file cannot be a worker entry
// directly under tsx.
import { workerData } from 'node:worker_threads';

const { register } = await import(import.meta.resolve('tsx/esm/api'));
register();
await import(workerData.entry);
