import { PgStore } from '../../repositories/pg/store.js';
import { SqliteStore } from '../../repositories/sqlite-store.js';
import type { Store } from '../../repositories/store.js';
import type { RatingLoop, RatingLoopSettings } from './contract.js';
import { PgRatingLoop } from './postgres.js';
import { SqliteRatingLoop } from './sqlite.js';

/** The rating loop of the store's engine; `onVote` runs once per recorded vote. */
export function createRatingLoop(store: Store, settings: RatingLoopSettings, now: () => number, onVote: () => void): RatingLoop {
  if (store instanceof SqliteStore) return new SqliteRatingLoop(store.db, settings, now, onVote);
  if (store instanceof PgStore) return new PgRatingLoop(store.pool, settings, now, onVote);
  throw new Error(`no rating loop for the ${store.engine} engine`);
}
