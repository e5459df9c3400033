import type pg from 'pg';
import { inTransaction } from '../../db/pg/pool.js';
import { GOLD_PAIR_ANSWERS_SQL, GOLD_PAIR_COUNTS_SQL, type ExportPairVoteRow, type FitPairVote, type GoldPairAnswer } from '../pair-votes.js';
import type { PairVotesStore } from '../store.js';
import { first, rows, scalar } from './query.js';

/** The `pair_votes` table outside the rating loop, and the fitted scores. */
export function pgPairVotesStore(pool: pg.Pool): PairVotesStore {
  return {
    exportChunk: (afterId, limit) =>
      rows<ExportPairVoteRow>(pool, 'SELECT id, rater_id, left_id, right_id, choice, created_at, simulated, gold FROM pair_votes WHERE id > ? ORDER BY id LIMIT ?', [
        afterId,
        limit,
      ]),
    allForFit: () =>
      rows<FitPairVote>(pool, 'SELECT s.skeleton, p.left_id, p.right_id, p.choice FROM pair_votes p JOIN solutions s ON s.id = p.left_id WHERE p.gold = 0 ORDER BY p.id'),
    watermark: async () => Number(await scalar<number>(pool, 'SELECT coalesce(max(id), 0) FROM pair_votes')),
    count: async () => Number(await scalar<number>(pool, 'SELECT count(*) FROM pair_votes WHERE gold = 0')),
    goldAnswers: async () => (await rows<{ rater_id: string; correct: number }>(pool, GOLD_PAIR_ANSWERS_SQL)).map((r): GoldPairAnswer => [r.rater_id, r.correct === 1 ? 1 : 0]),
    goldCountsForRater: async (raterId) => {
      const row = await first<{ goldVotes: number; goldCorrect: number }>(pool, GOLD_PAIR_COUNTS_SQL, [raterId]);
      return { goldVotes: Number(row?.goldVotes ?? 0), goldCorrect: Number(row?.goldCorrect ?? 0) };
    },
    storeScores: (scores) =>
      inTransaction(pool, async (client) => {
        if (scores.length === 0) return;
        // One statement: the scores as three arrays, unnested.
        await client.query(
          `UPDATE solutions s SET bt_score = u.score, bt_sd = u.sd
           FROM unnest($1::bigint[], $2::float8[], $3::float8[]) AS u (id, score, sd) WHERE s.id = u.id`,
          [scores.map((r) => r[0]), scores.map((r) => r[1]), scores.map((r) => r[2])],
        );
      }),
  };
}
