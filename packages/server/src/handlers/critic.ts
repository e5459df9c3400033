import type { Request, Response } from 'express';
import type { criticIdParams } from '@crowdanim/core/api';
import type { Input } from '../http/validate.js';
import type { Services } from '../services/index.js';

type CriticIdInput = Input<{ params: typeof criticIdParams }>;

/** GET /api/critic: the newest trained naturalness critic, its held-out metrics and the ratings behind it. */
export const getCritic = (services: Services) => async (_input: unknown, _req: Request, res: Response) => {
  res.json(await services.critics.newest());
};

/** GET /api/critic/:id: any stored critic (a config's fitness.critic names it "critic-<id>"). */
export const getCriticById = (services: Services) => async (input: CriticIdInput, _req: Request, res: Response) => {
  const critic = await services.critics.byId(input.params.id);
  // A stored critic never changes.
  res.setHeader('Cache-Control', 'public, max-age=31536000, immutable');
  res.json(critic);
};

/** GET /api/critic/status: the newest critic's summary, what the next automatic retraining waits for, the last attempt. */
export const getCriticStatus = (services: Services) => async (_input: unknown, _req: Request, res: Response) => {
  const status = await services.criticRetrainer.status();
  res.setHeader('Cache-Control', 'no-cache');
  res.json(status);
};

/** POST /api/admin/critic/retrain: trains a critic now (after any training under way) and answers with the attempt once it has finished. */
export const retrainCritic = (services: Services) => async (_input: unknown, _req: Request, res: Response) => {
  res.json(await services.criticRetrainer.retrain('admin', 'api'));
};

/** GET /api/critic/model.json: the newest critic as a tfjs LayersModel (tf.loadLayersModel('/api/critic/model.json')). */
export const getCriticModelJson = (services: Services) => async (_input: unknown, _req: Request, res: Response) => {
  const { id, modelJson } = await services.critics.tfjs();
  res.setHeader('Cache-Control', 'no-cache');
  res.setHeader('X-Critic-Id', String(id));
  res.type('application/json').send(modelJson);
};

/** GET /api/critic/weights.bin: its weights (the path model.json's weightsManifest names). */
export const getCriticWeights = (services: Services) => async (_input: unknown, _req: Request, res: Response) => {
  const { id, weights } = await services.critics.tfjs();
  res.setHeader('Cache-Control', 'no-cache');
  res.setHeader('X-Critic-Id', String(id));
  res.type('application/octet-stream').send(weights);
};
