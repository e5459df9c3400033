import type { Request, Response } from 'express';
import { notFound } from '../errors.js';
import type { Services } from '../services/index.js';

/** GET /api/critic: the newest trained naturalness critic, its held-out metrics and the ratings behind it. */
export const getCritic = (services: Services) => (_input: unknown, _req: Request, res: Response) => {
  const critic = services.critics.latest();
  if (!critic) throw notFound('no critic has been trained yet (pnpm critic:train)');
  res.json(critic);
};

/** GET /api/critic/model.json: the newest critic as a tfjs LayersModel (tf.loadLayersModel('/api/critic/model.json')). */
export const getCriticModelJson = (services: Services) => (_input: unknown, _req: Request, res: Response) => {
  const { id, modelJson } = services.critics.tfjs();
  res.setHeader('Cache-Control', 'no-cache');
  res.setHeader('X-Critic-Id', String(id));
  res.type('application/json').send(modelJson);
};

/** GET /api/critic/weights.bin: its weights (the path model.json's weightsManifest names). */
export const getCriticWeights = (services: Services) => (_input: unknown, _req: Request, res: Response) => {
  const { id, weights } = services.critics.tfjs();
  res.setHeader('Cache-Control', 'no-cache');
  res.setHeader('X-Critic-Id', String(id));
  res.type('application/octet-stream').send(weights);
};
