import type { Request, Response } from 'express';
import { notFound } from '../errors.js';
import type { Services } from '../services/index.js';

/** GET /api/critic: the newest trained naturalness critic, its held-out metrics and the ratings behind it. */
export const getCritic = (services: Services) => (_input: unknown, _req: Request, res: Response) => {
  const critic = services.critics.latest();
  if (!critic) throw notFound('no critic has been trained yet (pnpm critic:train)');
  res.json(critic);
};
