import type { Request, Response } from 'express';
import type { Store } from '../repositories/store.js';
import { SERVER_VERSION } from '../version.js';

/** 200 once the database answers (a load balancer's health check: an instance whose database is gone answers 500). */
export const getHealth = (store: Store) => async (_input: unknown, _req: Request, res: Response) => {
  await store.ping();
  res.setHeader('Cache-Control', 'no-store');
  res.json({ ok: true, version: SERVER_VERSION });
};
