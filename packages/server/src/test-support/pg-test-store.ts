import type { Sql } from './harness.js';
import type { Store } from '../repositories/store.js';

/** A migrated PostgreSQL store on a schema of its own, or on `schema` (filled in with the PostgreSQL engine). */
export function openTestPgStore(schema?: string): Promise<{ store: Store; sql: Sql; schema: string }> {
  return Promise.reject(new Error(`the PostgreSQL engine is not built yet (${schema ?? 'new schema'})`));
}
