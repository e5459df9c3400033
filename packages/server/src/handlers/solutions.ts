import type { Request, Response } from 'express';
import { raterOf } from '../http/auth.js';
import type { Input } from '../http/validate.js';
import type { animationParams, animationQuerySchema, listQuerySchema, solutionIdParams, uploadBodySchema } from '@crowdanim/core/api';
import type { Services } from '../services/index.js';

type UploadInput = Input<{ body: typeof uploadBodySchema }>;
type IdInput = Input<{ params: typeof solutionIdParams }>;
type ListInput = Input<{ query: typeof listQuerySchema }>;

export const uploadSolution = (services: Services) => async (input: UploadInput, _req: Request, res: Response) => {
  const result = await services.solutions.upload(raterOf(res), input.body);
  res.status(201).location(`/api/solutions/${result.id}`).json(result);
};

export const listSolutions = (services: Services) => async (input: ListInput, _req: Request, res: Response) => {
  res.json(await services.solutions.list({ ...input.query, flagged: input.query.flagged === 'include' }));
};

export const getSolution = (services: Services) => async (input: IdInput, _req: Request, res: Response) => {
  res.json(await services.solutions.get(input.params.id));
};

/** Solutions never change, so their binaries may be cached for good. */
const IMMUTABLE = 'public, max-age=31536000, immutable';
/** What core computes from a stored clip (the gait cycle) may change with core's version (CYCLE_VERSION), so it is cached for an hour. */
const DERIVED = 'public, max-age=3600';

export const getClip = (services: Services) => async (input: IdInput, _req: Request, res: Response) => {
  const clip = await services.solutions.clip(input.params.id);
  res.setHeader('Cache-Control', IMMUTABLE);
  res.type('application/octet-stream').send(clip);
};

export const getGenome = (services: Services) => async (input: IdInput, _req: Request, res: Response) => {
  const genome = await services.solutions.genome(input.params.id);
  res.setHeader('Cache-Control', IMMUTABLE);
  res.type('application/octet-stream').send(genome);
};

type AnimationInput = Input<{ params: typeof animationParams; query: typeof animationQuerySchema }>;

/**
 * GET /api/solutions/:id/animation.gltf | .bvh | .dragonbones[?cycle=whole|root|inplace]: the stored clip, or its gait
 * cycle, as an animation file. The whole clip's BVH never changes; glTF and DragonBones hold the cycle that core's
 * findCycle finds, which may change with it. DragonBones JSON is a download (crowdanim-<id>_ske.json).
 */
export const getAnimation = (services: Services) => async (input: AnimationInput, _req: Request, res: Response) => {
  const { body, contentType, filename, disposition } = await services.animations.export(input.params.id, input.params.format, input.query.cycle);
  res.setHeader('Cache-Control', input.params.format === 'bvh' && input.query.cycle === 'whole' ? IMMUTABLE : DERIVED);
  res.setHeader('Content-Disposition', `${disposition}; filename="${filename}"`);
  res.type(contentType).send(body);
};

/** GET /api/solutions/:id/cycle: the gait cycle of the stored clip, or why it has none. */
export const getCycle = (services: Services) => async (input: IdInput, _req: Request, res: Response) => {
  const cycle = await services.animations.cycle(input.params.id);
  res.setHeader('Cache-Control', DERIVED);
  res.json(cycle);
};

/** GET /api/solutions/:id/poster.png: one frame of the motion (1200 × 630), for link previews; never changes. */
export const getPoster = (services: Services) => async (input: IdInput, _req: Request, res: Response) => {
  const png = await services.posters.png(input.params.id);
  res.setHeader('Cache-Control', IMMUTABLE);
  res.type('image/png').send(png);
};
