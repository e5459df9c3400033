import { once } from 'node:events';
import type { Writable } from 'node:stream';
import { csvLine, type ExportFormat, type ExportRecord } from './export.js';

/** Reads the rows after `afterId`: the records to write and the last id read (afterId itself at the end). */
export type ExportChunk = (afterId: number) => Promise<{ records: ExportRecord[]; lastId: number }>;

/**
 * Writes every record as CSV (with a header row) or a JSON array: a chunk
 * of rows is read by one query (so no read stays open across chunks),
 * written, and the next chunk waits for the sink to drain. Returns false when the sink closed early.
 * The caller ends the sink.
 */
export async function writeExport(out: Writable, format: ExportFormat, columns: readonly string[], chunk: ExportChunk): Promise<boolean> {
  out.write(format === 'csv' ? csvLine(columns, undefined) : '[');
  let afterId = 0;
  let first = true;
  for (;;) {
    const { records, lastId } = await chunk(afterId);
    // A chunk may hold no records (rows it leaves out) and still not be the end: the end is no row read.
    if (lastId === afterId) break;
    afterId = lastId;
    let text = '';
    for (const record of records) {
      if (format === 'csv') text += csvLine(columns, record);
      else {
        text += `${first ? '\n' : ',\n'}${JSON.stringify(record)}`;
        first = false;
      }
    }
    if (!out.write(text)) {
      await Promise.race([once(out, 'drain'), once(out, 'close')]);
      if (out.destroyed) return false;
    }
  }
  out.write(format === 'csv' ? '' : first ? ']\n' : '\n]\n');
  return true;
}
