import type { Request, Response } from 'express';
import type { Db } from '../db/open.js';
import { SERVER_VERSION } from '../version.js';

export const getHealth = (db: Db) => {
  const ping = db.prepare('SELECT 1');
  return (_input: unknown, _req: Request, res: Response) => {
    ping.get();
    res.setHeader('Cache-Control', 'no-store');
    res.json({ ok: true, version: SERVER_VERSION });
  };
};
