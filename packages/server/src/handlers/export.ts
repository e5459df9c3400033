import { once } from 'node:events';
import type { Request, Response } from 'express';
import type { Input } from '../http/validate.js';
import type { exportQuerySchema } from '../http/schemas.js';
import { csvLine, SOLUTION_COLUMNS, VOTE_COLUMNS, type ExportRecord } from '../services/export.js';
import type { Services } from '../services/index.js';

type ExportInput = Input<{ query: typeof exportQuerySchema }>;
type Chunk = (afterId: number) => { records: ExportRecord[]; lastId: number };

/**
 * Streams every row: a chunk of rows is read from the prepared statement's
 * iterator synchronously (so the connection is never held across ticks),
 * written, and the next chunk waits for the socket to drain.
 */
async function stream(res: Response, format: 'csv' | 'json', name: string, columns: readonly string[], chunk: Chunk): Promise<void> {
  res.status(200);
  res.setHeader('Content-Type', format === 'csv' ? 'text/csv; charset=utf-8' : 'application/json; charset=utf-8');
  res.setHeader('Content-Disposition', `attachment; filename="crowdanim-${name}.${format}"`);
  res.setHeader('Cache-Control', 'no-store');
  res.write(format === 'csv' ? csvLine(columns, undefined) : '[');
  let afterId = 0;
  let first = true;
  for (;;) {
    const { records, lastId } = chunk(afterId);
    if (records.length === 0) break;
    afterId = lastId;
    let text = '';
    for (const record of records) {
      if (format === 'csv') text += csvLine(columns, record);
      else {
        text += `${first ? '\n' : ',\n'}${JSON.stringify(record)}`;
        first = false;
      }
    }
    if (!res.write(text)) {
      await Promise.race([once(res, 'drain'), once(res, 'close')]);
      if (res.destroyed) return;
    }
  }
  res.end(format === 'csv' ? '' : first ? ']\n' : '\n]\n');
}

export const exportSolutions = (services: Services) => (input: ExportInput, _req: Request, res: Response) =>
  stream(res, input.query.format, 'solutions', SOLUTION_COLUMNS, (after) => services.exports.solutionChunk(after));

export const exportVotes = (services: Services) => (input: ExportInput, _req: Request, res: Response) =>
  stream(res, input.query.format, 'votes', VOTE_COLUMNS, (after) => services.exports.voteChunk(after));
