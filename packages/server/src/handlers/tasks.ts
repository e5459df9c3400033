import type { Request, Response } from 'express';
import { raterOf } from '../http/auth.js';
import type { Input } from '../http/validate.js';
import type { taskIdParams, taskQuerySchema, voteBodySchema } from '@crowdanim/core/api';
import type { Services } from '../services/index.js';

type TaskInput = Input<{ query: typeof taskQuerySchema }>;
type VoteInput = Input<{ params: typeof taskIdParams; body: typeof voteBodySchema }>;

/** 201 with the rater's open task or a new one (ahead=1: the one after it; pairs=1: it may be a pair); 204 when nothing is left for this rater. */
export const requestTask = (services: Services) => async (input: TaskInput, _req: Request, res: Response) => {
  const task = await services.tasks.assign(raterOf(res), input.query.ahead === '1', input.query.pairs === '1');
  if (!task) {
    res.status(204).end();
    return;
  }
  const expiresAt = new Date(task.expiresAt).toISOString();
  if (task.otherSolutionId !== undefined) {
    res.status(201).json({ taskId: task.taskId, kind: 'pair', left: task.solutionId, right: task.otherSolutionId, expiresAt });
    return;
  }
  res.status(201).json({ taskId: task.taskId, solutionId: task.solutionId, expiresAt });
};

type ReleaseInput = Input<{ params: typeof taskIdParams }>;

/** 204 once the task is no longer open. */
export const releaseTask = (services: Services) => async (input: ReleaseInput, _req: Request, res: Response) => {
  await services.tasks.release(raterOf(res), input.params.taskId);
  res.status(204).end();
};

/** 201 with the solution's new aggregate (a single task) or both sides' tallies (a pair task). */
export const rateTask = (services: Services) => async (input: VoteInput, _req: Request, res: Response) => {
  const rater = raterOf(res);
  const { value, glitch, choice } = input.body;
  const result =
    choice !== undefined
      ? await services.ratings.votePair(rater, input.params.taskId, choice)
      : await services.ratings.vote(rater, input.params.taskId, value!, glitch ?? false);
  res.status(201).json(result);
};
