import type { Request, Response } from 'express';
import type { Input } from '../http/validate.js';
import type { exportQuerySchema } from '@crowdanim/core/api';
import { PAIR_VOTE_COLUMNS, SOLUTION_COLUMNS, VOTE_COLUMNS } from '../services/export.js';
import { writeExport, type ExportChunk } from '../services/export-stream.js';
import type { Services } from '../services/index.js';

type ExportInput = Input<{ query: typeof exportQuerySchema }>;

async function stream(res: Response, format: 'csv' | 'json', name: string, columns: readonly string[], chunk: ExportChunk): Promise<void> {
  res.status(200);
  res.setHeader('Content-Type', format === 'csv' ? 'text/csv; charset=utf-8' : 'application/json; charset=utf-8');
  res.setHeader('Content-Disposition', `attachment; filename="crowdanim-${name}.${format}"`);
  res.setHeader('Cache-Control', 'no-store');
  if (await writeExport(res, format, columns, chunk)) res.end();
}

export const exportSolutions = (services: Services) => (input: ExportInput, _req: Request, res: Response) =>
  stream(res, input.query.format, 'solutions', SOLUTION_COLUMNS, (after) => services.exports.solutionChunk(after));

export const exportVotes = (services: Services) => (input: ExportInput, _req: Request, res: Response) =>
  stream(res, input.query.format, 'votes', VOTE_COLUMNS, (after) => services.exports.voteChunk(after));

export const exportPairVotes = (services: Services) => (input: ExportInput, _req: Request, res: Response) =>
  stream(res, input.query.format, 'pair-votes', PAIR_VOTE_COLUMNS, (after) => services.exports.pairVoteChunk(after));
