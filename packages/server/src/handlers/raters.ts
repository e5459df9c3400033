import type { Request, Response } from 'express';
import type { Services } from '../services/index.js';

export const createRater = (services: Services) => (_input: unknown, _req: Request, res: Response) => {
  res.status(201).json(services.raters.create());
};
