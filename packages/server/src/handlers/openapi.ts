import type { Request, Response } from 'express';
import { openApiDocument } from '../openapi/document.js';

export const getOpenApi = () => {
  const body = JSON.stringify(openApiDocument());
  return (_input: unknown, _req: Request, res: Response) => {
    res.type('application/json').send(body);
  };
};
