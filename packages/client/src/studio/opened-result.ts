import { parseExperimentConfig, resultFileSchema, type ExperimentConfig, type ResultFile } from '@crowdanim/core/schema';
import { fromReplayWorkerSchema } from './replay-protocol';

/** A run result file opened in the studio, its best replayed. */
export interface OpenedResult {
  fileName: string;
  config: ExperimentConfig;
  result: ResultFile & { best: NonNullable<ResultFile['best']> };
  clip: Uint8Array;
}

/** Reads a result file's text: what is wrong with it, said for a person, or the parsed file with its config. */
export function readResultFile(text: string, fileName: string): { error: string } | { result: OpenedResult['result']; config: ExperimentConfig } {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (e) {
    return { error: `${fileName} is not JSON: ${e instanceof Error ? e.message : String(e)}` };
  }
  const parsed = resultFileSchema.safeParse(json);
  if (!parsed.success) {
    const issue = parsed.error.issues[0]!;
    return { error: `${fileName} is not a run result: ${issue.path.length > 0 ? `${issue.path.join('.')}: ` : ''}${issue.message}` };
  }
  const best = parsed.data.best;
  if (!best) return { error: `${fileName} has no best solution (the run ended before its first generation)` };
  try {
    return { result: { ...parsed.data, best }, config: parseExperimentConfig(parsed.data.config) };
  } catch (e) {
    return { error: `${fileName}: its config is not valid: ${e instanceof Error ? e.message : String(e)}` };
  }
}

let worker: Worker | null = null;
let nextRequest = 0;

/** Replays a genome's episode in the replay worker (never on the page's thread); resolves with its clip. */
export function replayInWorker(config: ExperimentConfig, genome: string): Promise<{ clip: Uint8Array; fitness: number }> {
  worker ??= new Worker(new URL('./replay-worker.ts', import.meta.url), { type: 'module' });
  const requestId = ++nextRequest;
  const own = worker;
  return new Promise((resolve, reject) => {
    const onMessage = (event: MessageEvent<unknown>) => {
      const reply = fromReplayWorkerSchema.safeParse(event.data);
      if (!reply.success || reply.data.requestId !== requestId) return;
      own.removeEventListener('message', onMessage);
      if (reply.data.type === 'error') reject(new Error(reply.data.message));
      else resolve({ clip: reply.data.clip, fitness: reply.data.fitness });
    };
    own.addEventListener('message', onMessage);
    own.postMessage({ type: 'replay', requestId, config, genome });
  });
}
