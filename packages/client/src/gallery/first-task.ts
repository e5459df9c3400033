import { requestTask } from '../api/client';
import type { Task } from '../api/types';
import type { Scene } from '../clip/scene';
import { voteQueue } from '../offline/votes';
import { loadTaskScenes } from './task-kind';

/** The rating page's first answer: a task with its clips' scenes (one, or a pair's two), nothing left, or votes that wait for the network. */
export type FirstTask = { kind: 'task'; task: Task; scenes: Scene[] } | { kind: 'empty' } | { kind: 'offline' };

/**
 * The task and clip of /rate, asked for as soon as the early entry runs
 * (boot/early.ts), while the main chunk still downloads: on a slow phone
 * network the requests then overlap the download instead of following it,
 * and the clip is decoded while the CPU would wait anyway. Queued votes go
 * first, or the server would hand back the task one of them answers.
 */
export async function fetchFirstTask(): Promise<FirstTask> {
  if ((await voteQueue.flush()) === 'offline') return { kind: 'offline' };
  const task = await requestTask();
  if (!task) return { kind: 'empty' };
  return { kind: 'task', task, scenes: await loadTaskScenes(task) };
}

let early: Promise<FirstTask> | undefined;
let settled: FirstTask | undefined;
/** Asked already in this page load: both entries call prefetchFirstTask, in either order, and the page may have taken the answer before the second call. */
let requested = false;

/** Starts the first task's request, once per page load (a later call, even after the page took the answer, does nothing). */
export function prefetchFirstTask(): void {
  if (requested) return;
  requested = true;
  const started = fetchFirstTask();
  early = started;
  // Whoever takes it handles its failure; until then it must not count as unhandled.
  started.then(
    (answer) => {
      if (early === started) settled = answer;
    },
    () => undefined,
  );
}

/** The prefetched answer if it has already arrived (the page's first render can show it at once); it stays to be taken. */
export const peekFirstTask = (): FirstTask | undefined => settled;

/** The prefetched answer, once (a later load asks again). */
export function takeFirstTask(): Promise<FirstTask> | undefined {
  const taken = early;
  early = undefined;
  settled = undefined;
  return taken;
}
