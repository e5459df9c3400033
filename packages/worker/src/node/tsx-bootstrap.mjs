// A worker_threads entry cannot be a .ts file under tsx directly
// (ERR_UNKNOWN_FILE_EXTENSION): register tsx's loader in this thread, then
// import the TypeScript entry named in workerData.entry.
import { workerData } from 'node:worker_threads';

const { register } = await import(import.meta.resolve('tsx/esm/api'));
register();
await import(workerData.entry);
