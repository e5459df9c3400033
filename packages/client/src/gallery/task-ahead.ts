import { releaseTask, requestTask } from '../api/client';
import type { Task } from '../api/types';
import type { Scene } from '../clip/scene';
import { loadTaskScenes } from './task-kind';

/**
 * A task fetched ahead is shown only with this much of its lease left (ms):
 * time to watch a clip (10 s by default) and answer. Leases last 10
 * minutes by default (CROWDANIM_LEASE_S), so only a rater who lingered over
 * one animation for most of that gets a fresh task instead. (The lease's
 * end is the server's clock; a client clock far off makes this check
 * wrong, and the vote on an expired task is then refused and reported.)
 */
export const MIN_LEASE_LEFT_MS = 30_000;

export interface TaskAhead {
  task: Task;
  /** Its clips' scenes: one, or a pair's two (left first). */
  scenes: Scene[];
}

/** The task after `after` on its way: its id as soon as the server answers, its clips' scenes later. */
export interface Prefetch {
  after: number;
  /** The task once the server has answered (set synchronously, for a release while the page is being left). */
  known: Task | null;
  task: Promise<Task | null>;
  ready: Promise<TaskAhead | null>;
}

/** Hands a task back, best effort: a failure only leaves its lease to expire. */
export function releaseQuietly(taskId: number): Promise<void> {
  return releaseTask(taskId).catch(() => undefined);
}

/**
 * Starts fetching the task after `current` and its clips' scenes (POST
 * /api/tasks?ahead=1, with pairs=1: it may be a pair) while the current one
 * plays, so the next animation is on screen the moment a vote is sent.
 * `ready` is null when there is none or the fetch failed (the page then
 * asks the usual way, which reports the failure); a task whose clips could
 * not be loaded (either of a pair) is handed back.
 */
export function fetchTaskAhead(current: number): Prefetch {
  const prefetch: Prefetch = { after: current, known: null, task: Promise.resolve(null), ready: Promise.resolve(null) };
  prefetch.task = requestTask({ ahead: true }).then(
    (task) => (prefetch.known = task && task.taskId !== current ? task : null),
    () => null,
  );
  prefetch.ready = prefetch.task.then(async (task) => {
    if (!task) return null;
    try {
      return { task, scenes: await loadTaskScenes(task) };
    } catch {
      await releaseQuietly(task.taskId);
      return null;
    }
  });
  return prefetch;
}

/**
 * Hands a prefetched task back unseen (the rater left): at once when its id
 * is known, so the keepalive request leaves while the page is being left;
 * else as soon as the server answers.
 */
export function releasePrefetch(prefetch: Prefetch): void {
  if (prefetch.known) void releaseQuietly(prefetch.known.taskId);
  else void prefetch.task.then((task) => (task ? releaseQuietly(task.taskId) : undefined));
}

/** Whether a task fetched ahead still has time enough to be answered. */
export const stillAnswerable = (task: Task, now = Date.now()): boolean => Date.parse(task.expiresAt) - now >= MIN_LEASE_LEFT_MS;
