import type { Request, Response } from 'express';
import { raterOf, viewerOf } from '../http/auth.js';
import type { leaderboardQuerySchema, raterUpdateSchema } from '@crowdanim/core/api';
import type { Input } from '../http/validate.js';
import type { Services } from '../services/index.js';

type UpdateInput = Input<{ body: typeof raterUpdateSchema }>;
type BoardInput = Input<{ query: typeof leaderboardQuerySchema }>;

export const createRater = (services: Services) => async (input: { body: { simulated?: boolean } | undefined }, _req: Request, res: Response) => {
  res.status(201).json(await services.raters.create({ simulated: input.body?.simulated ?? false }));
};

/** GET /api/raters/me: the rater's own page. */
export const getOwnProfile = (services: Services) => async (_input: unknown, _req: Request, res: Response) => {
  const profile = await services.raters.profile(raterOf(res));
  res.setHeader('Cache-Control', 'no-store');
  res.json(profile);
};

/** PATCH /api/raters/me: sets or removes the display name. */
export const updateOwnProfile = (services: Services) => async (input: UpdateInput, _req: Request, res: Response) => {
  res.json(await services.raters.setDisplayName(raterOf(res), input.body.displayName));
};

/**
 * GET /api/leaderboards: top contributors and top raters. The boards are
 * this instance's cache: `Age` (whole seconds) and `X-Computed-At` (ISO
 * time) say when they were computed.
 */
export const getLeaderboards = (services: Services) => async (input: BoardInput, _req: Request, res: Response) => {
  const { boards, computedAt } = await services.leaderboards.get(input.query.limit, viewerOf(res));
  res.setHeader('Age', String(Math.max(0, Math.floor((services.now() - computedAt) / 1000))));
  res.setHeader('X-Computed-At', new Date(computedAt).toISOString());
  res.json(boards);
};
