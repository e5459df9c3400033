import { getClipBytes, requestTask } from '../api/client';
import type { Task } from '../api/types';
import { voteQueue } from '../offline/votes';

/** The rating page's first answer: a task with its clip's bytes, nothing left, or votes that wait for the network. */
export type FirstTask = { kind: 'task'; task: Task; bytes: Uint8Array } | { kind: 'empty' } | { kind: 'offline' };

/**
 * The task and clip of /rate, asked for as soon as the entry script runs
 * (main.tsx), before React renders: on a slow phone network the requests
 * then overlap the page's start instead of following it. Queued votes go
 * first, or the server would hand back the task one of them answers.
 */
export async function fetchFirstTask(): Promise<FirstTask> {
  if ((await voteQueue.flush()) === 'offline') return { kind: 'offline' };
  const task = await requestTask();
  if (!task) return { kind: 'empty' };
  return { kind: 'task', task, bytes: await getClipBytes(task.solutionId) };
}

let early: Promise<FirstTask> | undefined;

export function prefetchFirstTask(): void {
  early ??= fetchFirstTask();
  // Whoever takes it handles its failure; until then it must not count as unhandled.
  early.catch(() => undefined);
}

/** The prefetched answer, once (a later load asks again). */
export function takeFirstTask(): Promise<FirstTask> | undefined {
  const taken = early;
  early = undefined;
  return taken;
}
