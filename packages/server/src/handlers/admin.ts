import type { Request, Response } from 'express';
import type { adminLogQuerySchema, banBodySchema, goldBodySchema, hiddenBodySchema, raterIdParams, solutionIdParams } from '@crowdanim/core/api';
import type { Input } from '../http/validate.js';
import type { Services } from '../services/index.js';

type GoldInput = Input<{ params: typeof solutionIdParams; body: typeof goldBodySchema }>;
type HiddenInput = Input<{ params: typeof solutionIdParams; body: typeof hiddenBodySchema }>;
type BanInput = Input<{ params: typeof raterIdParams; body: typeof banBodySchema }>;
type LogInput = Input<{ query: typeof adminLogQuerySchema }>;

export const markGold = (services: Services) => async (input: GoldInput, _req: Request, res: Response) => {
  res.json(await services.admin.setGold(input.params.id, input.body.label, 'api'));
};

export const setHidden = (services: Services) => async (input: HiddenInput, _req: Request, res: Response) => {
  res.json(await services.admin.setHidden(input.params.id, input.body.hidden, 'api'));
};

export const banRater = (services: Services) => async (input: BanInput, _req: Request, res: Response) => {
  res.json(await services.admin.setBanned(input.params.raterId, input.body.banned, 'api'));
};

export const adminLog = (services: Services) => async (input: LogInput, _req: Request, res: Response) => {
  res.json({ items: await services.admin.log(input.query.limit) });
};

/** Refits the reliability-weighted estimates now (they refresh in the background too). */
export const refitReliability = (services: Services) => async (_input: unknown, _req: Request, res: Response) => {
  res.json(await services.reliability.refit());
};

/** Refits the Bradley–Terry scores from pair votes now (they refresh in the background too). */
export const refitComparisons = (services: Services) => async (_input: unknown, _req: Request, res: Response) => {
  res.json(await services.comparisons.refit());
};
