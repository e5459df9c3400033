import type { Request, Response } from 'express';
import type { Services } from '../services/index.js';

export const createRater = (services: Services) => (input: { body: { simulated?: boolean } | undefined }, _req: Request, res: Response) => {
  res.status(201).json(services.raters.create({ simulated: input.body?.simulated ?? false }));
};
