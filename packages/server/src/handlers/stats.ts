import type { Request, Response } from 'express';
import type { Services } from '../services/index.js';

export const getStats = (services: Services) => (_input: unknown, _req: Request, res: Response) => {
  res.setHeader('Cache-Control', 'no-store');
  res.json(services.stats.get());
};
