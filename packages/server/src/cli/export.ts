import { createWriteStream } from 'node:fs';
import { rename, rm } from 'node:fs/promises';
import { finished } from 'node:stream/promises';
import type { Writable } from 'node:stream';
import { parseArgs } from 'node:util';
import type { Store } from '../repositories/store.js';
import { ExportService, GOLD_PAIR_VOTE_COLUMNS, GOLD_SOLUTION_COLUMNS, GOLD_VOTE_COLUMNS, type ExportFormat } from '../services/export.js';
import { writeExport } from '../services/export-stream.js';
import { openCommandStore, UsageError, userFile } from './database.js';

export const EXPORT_USAGE = `usage: pnpm crowd:export solutions|votes|pair-votes [--format json|csv] [--out FILE] [--db FILE|URL]
  solutions   every solution with its aggregates (plain, weighted, glitch flags), gold checks marked
  votes       every vote (pseudonymous rater, solution, value, time, simulated, glitch, gold)
  pair-votes  every pair vote (the same pseudonyms, left, right, choice, time, simulated, gold)
  --format    json (default) or csv, as GET /api/export/*
  --out FILE  write there (atomically: a temporary file renamed at the end); default stdout
  --db FILE|URL  the database: an SQLite file or a postgres:// URL (else CROWDANIM_DB, else the server's default)`;

/** `pnpm crowd:export`: the same streams as GET /api/export/*, from the database. Exit code 0, 2 bad arguments, 1 failure. */
export async function runExport(
  argv: readonly string[],
  stdout: Writable = process.stdout,
  err: (line: string) => void = console.error,
  env = process.env,
): Promise<number> {
  let store: Store | undefined;
  try {
    let parsed;
    try {
      parsed = parseArgs({
        args: [...argv],
        options: { format: { type: 'string', default: 'json' }, out: { type: 'string' }, db: { type: 'string' }, help: { type: 'boolean', short: 'h' } },
        allowPositionals: true,
        strict: true,
      });
    } catch (error) {
      throw new UsageError((error as Error).message);
    }
    const { values, positionals } = parsed;
    if (values.help) {
      stdout.write(`${EXPORT_USAGE}\n`);
      return 0;
    }
    const [what, ...rest] = positionals;
    if (what !== 'solutions' && what !== 'votes' && what !== 'pair-votes') throw new UsageError(`say what to export: solutions or votes (or pair-votes)\n${EXPORT_USAGE}`);
    if (rest.length > 0) throw new UsageError(`unexpected argument "${rest[0]}"\n${EXPORT_USAGE}`);
    if (values.format !== 'json' && values.format !== 'csv') throw new UsageError(`--format must be json or csv, not "${values.format}"`);
    const format: ExportFormat = values.format;
    store = await openCommandStore(values.db, env);
    const exports = new ExportService(store);
    // The operator's export: gold checks included and marked (the API's leaves them out).
    const scope = { gold: true };
    const { columns, chunk } = {
      solutions: { columns: GOLD_SOLUTION_COLUMNS, chunk: (after: number) => exports.solutionChunk(after, scope) },
      votes: { columns: GOLD_VOTE_COLUMNS, chunk: (after: number) => exports.voteChunk(after, scope) },
      'pair-votes': { columns: GOLD_PAIR_VOTE_COLUMNS, chunk: (after: number) => exports.pairVoteChunk(after, scope) },
    }[what];
    if (values.out === undefined) {
      await writeExport(stdout, format, columns, chunk);
      return 0;
    }
    const target = userFile(values.out, env);
    const partial = `${target}.partial-${process.pid}`;
    const file = createWriteStream(partial);
    try {
      await writeExport(file, format, columns, chunk);
      file.end();
      await finished(file);
      await rename(partial, target);
    } catch (error) {
      file.destroy();
      await rm(partial, { force: true });
      throw error;
    }
    err(`${what} exported to ${target}`);
    return 0;
  } catch (error) {
    err(`crowd:export: ${(error as Error).message}`);
    return error instanceof UsageError ? 2 : 1;
  } finally {
    await store?.close();
  }
}
