import type { Request, Response } from 'express';
import { raterOf, viewerOf } from '../http/auth.js';
import type { leaderboardQuerySchema, raterUpdateSchema } from '../http/schemas.js';
import type { Input } from '../http/validate.js';
import type { Services } from '../services/index.js';

type UpdateInput = Input<{ body: typeof raterUpdateSchema }>;
type BoardInput = Input<{ query: typeof leaderboardQuerySchema }>;

export const createRater = (services: Services) => (input: { body: { simulated?: boolean } | undefined }, _req: Request, res: Response) => {
  res.status(201).json(services.raters.create({ simulated: input.body?.simulated ?? false }));
};

/** GET /api/raters/me: the rater's own page. */
export const getOwnProfile = (services: Services) => (_input: unknown, _req: Request, res: Response) => {
  res.setHeader('Cache-Control', 'no-store');
  res.json(services.raters.profile(raterOf(res)));
};

/** PATCH /api/raters/me: sets or removes the display name. */
export const updateOwnProfile = (services: Services) => (input: UpdateInput, _req: Request, res: Response) => {
  res.json(services.raters.setDisplayName(raterOf(res), input.body.displayName));
};

/** GET /api/leaderboards: top contributors and top raters. */
export const getLeaderboards = (services: Services) => (input: BoardInput, _req: Request, res: Response) => {
  res.json(services.leaderboards.get(input.query.limit, viewerOf(res)));
};
