import type pg from 'pg';
import type { MetaStore } from '../store.js';
import { first } from './query.js';

/** The `meta` table: settings and markers by key. */
export function pgMetaStore(pool: pg.Pool): MetaStore {
  const store: MetaStore = {
    get: async (key) => (await first<{ value: string }>(pool, 'SELECT value FROM meta WHERE key = ?', [key]))?.value,
    set: async (key, value) => {
      await pool.query('INSERT INTO meta (key, value) VALUES ($1, $2) ON CONFLICT (key) DO UPDATE SET value = excluded.value', [key, value]);
    },
    getOrInsert: async (key, value) => {
      await pool.query('INSERT INTO meta (key, value) VALUES ($1, $2) ON CONFLICT (key) DO NOTHING', [key, value]);
      return (await store.get(key))!;
    },
  };
  return store;
}
