import { releaseTask, requestTask } from '../api/client';
import type { Task } from '../api/types';
import { loadSolutionScene } from '../clip/load';
import type { Scene } from '../clip/scene';

/**
 * A task fetched ahead is shown only with this much of its lease left (ms):
 * time to watch a clip (10 s by default) and answer. Leases last 10
 * minutes by default (CROWDANIM_LEASE_S), so only a rater who lingered over
 * one animation for most of that gets a fresh task instead.
 */
export const MIN_LEASE_LEFT_MS = 30_000;

export interface TaskAhead {
  task: Task;
  scene: Scene;
}

/**
 * The task after `current` with its clip's scene (POST /api/tasks?ahead=1),
 * fetched while the current one plays, so the next animation is on screen
 * the moment a vote is sent. null when there is none, or when the fetch
 * failed: the page then asks the usual way, which reports the failure.
 */
export async function fetchTaskAhead(current: number): Promise<TaskAhead | null> {
  try {
    const task = await requestTask({ ahead: true });
    if (!task || task.taskId === current) return null;
    return { task, scene: await loadSolutionScene(task.solutionId) };
  } catch {
    return null;
  }
}

/**
 * Hands a task fetched ahead back, once it has arrived: the rater left
 * without seeing it, and its solution should not wait for the lease to
 * expire. Best effort: a failure only leaves the lease to expire.
 */
export function releaseTaskAhead(next: Promise<TaskAhead | null>): void {
  void next.then((ahead) => (ahead ? releaseTask(ahead.task.taskId) : undefined)).catch(() => undefined);
}

/** Whether a task fetched ahead still has time enough to be answered. */
export const stillAnswerable = (task: Task, now = Date.now()): boolean => Date.parse(task.expiresAt) - now >= MIN_LEASE_LEFT_MS;
