import { beforeEach, describe, expect, it, vi } from 'vitest';

const requestTask = vi.fn();
vi.mock('../api/client', () => ({ requestTask: () => requestTask() }));
vi.mock('../clip/load', () => ({ loadSolutionScene: async (id: number) => ({ id }) }));
vi.mock('../offline/votes', () => ({ voteQueue: { flush: async () => 'sent' } }));

describe('the rating page’s first task', () => {
  beforeEach(() => {
    vi.resetModules();
    requestTask.mockReset();
    requestTask.mockResolvedValue({ taskId: 1, solutionId: 5, expiresAt: '2030-01-01T00:00:00.000Z' });
  });

  it('is asked for once per page load, whichever entry calls first and even after the page took it', async () => {
    const { prefetchFirstTask, takeFirstTask } = await import('./first-task');
    prefetchFirstTask();
    prefetchFirstTask();
    const taken = takeFirstTask();
    expect(taken).toBeDefined();
    await expect(taken).resolves.toMatchObject({ kind: 'task', task: { taskId: 1 } });
    // The other entry's script runs late: it must not ask again, nor leave a second answer to be taken.
    prefetchFirstTask();
    expect(takeFirstTask()).toBeUndefined();
    expect(requestTask).toHaveBeenCalledTimes(1);
  });
});
