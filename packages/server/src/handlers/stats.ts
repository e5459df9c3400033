import type { Request, Response } from 'express';
import type { Services } from '../services/index.js';

export const getStats = (services: Services) => async (_input: unknown, _req: Request, res: Response) => {
  const stats = await services.stats.get();
  res.setHeader('Cache-Control', 'no-store');
  res.json(stats);
};
