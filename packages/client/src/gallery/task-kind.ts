import type { PairTask, Task } from '../api/types';
import { loadSolutionScene } from '../clip/load';
import type { Scene } from '../clip/scene';

/**
 * Single and pair tasks, for the modules of the early entry (first-task.ts,
 * task-ahead.ts): no React here, so the early chunk does not wait for it.
 */

/** A pair task carries `kind: 'pair'`; a single task has no `kind` (as before pairs). */
export const isPair = (task: Task): task is PairTask => 'kind' in task && task.kind === 'pair';

/** The solutions a task shows, in the order on screen: the single one, or the pair's left (top on a phone) and right. */
export const taskSolutions = (task: Task): number[] => (isPair(task) ? [task.left, task.right] : [task.solutionId]);

/** The scenes of a task's clips, in the order of taskSolutions (both of a pair, fetched at once). */
export const loadTaskScenes = (task: Task): Promise<Scene[]> => Promise.all(taskSolutions(task).map((id) => loadSolutionScene(id)));
