import { z } from 'zod';
import type { SortKey } from '../repositories/solutions.js';

/**
 * Page cursors: base64url of the sort's key columns of the last row shown
 * (keyset pagination, stable while votes arrive). Opaque to clients.
 */
const cursorSchema = z.discriminatedUnion('sort', [
  z.object({ sort: z.literal('rating'), wilson: z.number().min(0).max(1), votes: z.int().nonnegative(), id: z.int().positive() }).strict(),
  z.object({ sort: z.literal('fitness'), fitness: z.number(), id: z.int().positive() }).strict(),
  z.object({ sort: z.literal('recent'), id: z.int().positive() }).strict(),
]);

export function encodeCursor(key: SortKey): string {
  return Buffer.from(JSON.stringify(key), 'utf8').toString('base64url');
}

export function decodeCursor(cursor: string): SortKey | undefined {
  if (!/^[A-Za-z0-9_-]{1,400}$/.test(cursor)) return undefined;
  try {
    const parsed = cursorSchema.safeParse(JSON.parse(Buffer.from(cursor, 'base64url').toString('utf8')));
    return parsed.success ? parsed.data : undefined;
  } catch {
    return undefined;
  }
}
