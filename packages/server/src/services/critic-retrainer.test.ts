import { CriticScorer, type CriticMetricsReport, type CriticModel, type CriticReport, type CriticStatus, type CriticTraining } from '@crowdanim/core';
import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { clipFeatures, storedConfig } from '../critic/margin.js';
import type { CriticComputer } from '../critic/thread-trainer.js';
import { computeCritic, MIN_CRITIC_PAIR_VOTES, pairAccuracy, readTrainingJob, type ComputedCritic, type CriticPairComparison } from '../critic/train.js';
import type { AppOptions } from '../http/app.js';
import { insertEpisodeSolutions } from '../test-support/episode-solutions.js';
import { forEachEngine, makeApp, newRater, type Harness } from '../test-support/harness.js';
import { belowFloor, FLOOR_MIN_PAIRS, FLOOR_MIN_PER_CLASS } from './critic-retrainer.js';

const ADMIN = 'test-admin-token-0123456789';
const adminAuth = `Bearer ${ADMIN}`;

function pairApp(options: Partial<AppOptions> = {}, on?: Harness): Promise<Harness> {
  return (on ? on.another.bind(on) : makeApp)({
    goldRate: 0,
    adminToken: ADMIN,
    criticRetrain: { everyRatings: 24, minSolutions: 10, minVotes: 2, checkSeconds: 0, epochs: 20, minIntervalSeconds: 0 },
    ...options,
  });
}

type Choice = 'left' | 'right' | 'tie';

/** A pair vote stored as the rating loop stores one: a used pair task, then the vote on it. */
async function pairVote(h: Harness, raterId: string, left: number, right: number, choice: Choice, gold = 0): Promise<void> {
  const at = h.clock.now();
  const taskId = await h.value<number>(
    'INSERT INTO tasks (rater_id, solution_id, other_solution_id, issued_at, expires_at, used) VALUES (?, ?, ?, ?, ?, 1) RETURNING id',
    raterId,
    left,
    right,
    at,
    at + 60_000,
  );
  await h.run('INSERT INTO pair_votes (rater_id, task_id, left_id, right_id, choice, created_at, gold) VALUES (?, ?, ?, ?, ?, ?, ?)', raterId, taskId, left, right, choice, at, gold);
}

/** The crowd's answer: the one that walked further looks more natural (distance is among the critic's features). */
const judge = (a: { distance: number }, b: { distance: number }): Choice => (a.distance > b.distance ? 'left' : a.distance < b.distance ? 'right' : 'tie');

/** One pair vote for every pair of `solutions` (each solution in n - 1 of them); returns how many. */
async function roundRobin(h: Harness, solutions: { id: number; distance: number }[], raterId: string): Promise<number> {
  let votes = 0;
  for (let i = 0; i < solutions.length; i++) {
    for (let j = i + 1; j < solutions.length; j++) {
      await pairVote(h, raterId, solutions[i]!.id, solutions[j]!.id, judge(solutions[i]!, solutions[j]!));
      votes++;
    }
  }
  return votes;
}

const status = async (h: Harness) => (await request(h.app).get('/api/critic/status').expect(200)).body as CriticStatus;
const retrain = async (h: Harness) => (await request(h.app).post('/api/admin/critic/retrain').set('Authorization', adminAuth).expect(200)).body as CriticTraining;

/** A computer that trains as the server does, then changes what the retrainer is told. */
function computerWith(change: (computed: ComputedCritic) => ComputedCritic): CriticComputer {
  return { compute: async (job) => change(await computeCritic(job)), close: () => Promise.resolve() };
}

forEachEngine(() => {
  describe('the critic learns from pair votes', () => {
    it('labels a solution by its pair votes, leaves gold pairs out, and trains a critic from pairs alone', async () => {
      const h = await pairApp({ criticRetrain: { everyRatings: 0, minSolutions: 10, minVotes: 2, checkSeconds: 0, epochs: 20 } });
      const solutions = await insertEpisodeSolutions(h.app, 12, 7);
      const [goldOnly] = await insertEpisodeSolutions(h.app, 1, 9);
      const { raterId } = await newRater(h.app);
      // A solution in gold pairs only is not labelled, however many: gold pairs score raters, not solutions.
      for (let k = 0; k < MIN_CRITIC_PAIR_VOTES + 1; k++) await pairVote(h, raterId, goldOnly!.id, solutions[k]!.id, 'right', 1);
      // Two pair votes do not label a solution; three do.
      await pairVote(h, raterId, solutions[0]!.id, solutions[1]!.id, judge(solutions[0]!, solutions[1]!));
      await pairVote(h, raterId, solutions[0]!.id, solutions[2]!.id, judge(solutions[0]!, solutions[2]!));
      expect((await status(h)).retrain).toMatchObject({ labelledSolutions: 0, minPairVotes: MIN_CRITIC_PAIR_VOTES, ratingsSinceLast: 2 });
      await pairVote(h, raterId, solutions[0]!.id, solutions[3]!.id, judge(solutions[0]!, solutions[3]!));
      expect((await status(h)).retrain).toMatchObject({ labelledSolutions: 1, ratingsSinceLast: 3 });
      await h.run('DELETE FROM pair_votes WHERE gold = 0');

      const votes = await roundRobin(h, solutions, raterId);
      expect(votes).toBe(66);
      expect((await status(h)).retrain).toMatchObject({ labelledSolutions: 12, ratingsSinceLast: 66, solutionsNeeded: 0 });

      const { job } = await readTrainingJob(h.app.locals.repos, { seed: 1, minVotes: 2, epochs: 20 });
      expect(job.rated.map((row) => row.id)).toEqual(solutions.map((s) => s.id));
      // Labelled by pairs only: no binary label.
      expect(job.rated.every((row) => row.voteCount === 0 && row.voteSum === 0)).toBe(true);
      expect(job.pairs).toHaveLength(66);
      expect(job.pairs.some((pair) => pair.left === goldOnly!.id || pair.right === goldOnly!.id)).toBe(false);

      const training = await retrain(h);
      expect(training).toMatchObject({ outcome: 'accepted', criticId: 1, solutions: 12, ratings: 66, auc: null, reason: null });
      const critic = (await request(h.app).get('/api/critic').expect(200)).body as CriticReport & { metrics: CriticMetricsReport };
      expect(critic.metrics).toMatchObject({ auc: null, binarySamples: 0, trainPairs: 66 });
      expect(critic.metrics.heldOutPairs).toBeGreaterThan(0);
      expect(critic.metrics.pairAccuracy).toBeGreaterThanOrEqual(0.5);
      // It ranks by the crowd's rule: the pair votes it learned from, mostly the right way round.
      const scorer = new CriticScorer(critic.model as CriticModel);
      const rows = await h.all<{ id: number; config: string; clip: Uint8Array }>('SELECT solution_id AS id, config, clip FROM solution_payloads');
      const score = new Map(rows.map((row) => [Number(row.id), scorer.score(clipFeatures(storedConfig(row.config), new Uint8Array(row.clip)))]));
      const index = new Map(solutions.map((s, i) => [s.id, i]));
      const corePairs = job.pairs.filter((p) => p.choice !== 'tie').map((p) => ({ a: index.get(p.left)!, b: index.get(p.right)!, outcome: p.choice === 'left' ? 1 : 0 }));
      expect(pairAccuracy(corePairs, (i) => score.get(solutions[i]!.id)!)).toBeGreaterThan(0.75);

      // Pair votes after the critic count towards the next one; gold ones do not.
      expect((await status(h)).retrain).toMatchObject({ ratingsSinceLast: 0 });
      await pairVote(h, raterId, solutions[4]!.id, solutions[5]!.id, 'left');
      await pairVote(h, raterId, solutions[6]!.id, solutions[7]!.id, 'tie');
      await pairVote(h, raterId, goldOnly!.id, solutions[8]!.id, 'right', 1);
      expect((await status(h)).retrain).toMatchObject({ ratingsSinceLast: 2 });
      // What critic 1 learned from is told from its watermarks: the twelve, even now that there are more pair votes.
      const { job: next } = await readTrainingJob(h.app.locals.repos, { seed: 2, minVotes: 2, epochs: 20 });
      expect(next.incumbent).toMatchObject({ id: 1, learnedFrom: solutions.map((s) => s.id) });
      expect(next.pairs).toHaveLength(68);
    });

    it('retrains by itself after enough new ratings and pair votes together', async () => {
      const h = await pairApp();
      const retrainer = h.app.locals.services.criticRetrainer;
      const solutions = await insertEpisodeSolutions(h.app, 12, 7);
      const { raterId } = await newRater(h.app);
      // 20 pair votes (each of the first 8 solutions in 5 of them, the last 4 in none): 8 labelled, 10 needed.
      for (let i = 0; i < 8; i++) {
        for (let j = i + 1; j < 8; j++) if ((i + j) % 3 !== 0) await pairVote(h, raterId, solutions[i]!.id, solutions[j]!.id, judge(solutions[i]!, solutions[j]!));
      }
      const early = (await status(h)).retrain;
      expect(early.ratingsSinceLast).toBe(await h.value<number>('SELECT count(*) FROM pair_votes'));
      expect(await retrainer.maybeRetrain()).toBeUndefined();
      await roundRobin(h, solutions.slice(6), raterId);
      expect((await status(h)).retrain).toMatchObject({ labelledSolutions: 12, ratingsNeeded: 0 });
      const first = await retrainer.maybeRetrain();
      expect(first).toMatchObject({ trigger: 'ratings', outcome: 'accepted', criticId: 1 });
      expect((await status(h)).retrain).toMatchObject({ ratingsSinceLast: 0, ratingsNeeded: 24 });

      // 10 binary ratings (SQL, as the rating loop stores them) and 14 pair votes make the next 24.
      const rater = await newRater(h.app);
      for (let k = 0; k < 10; k++) {
        const at = h.clock.now();
        const taskId = await h.value<number>('INSERT INTO tasks (rater_id, solution_id, issued_at, expires_at, used) VALUES (?, ?, ?, ?, 1) RETURNING id', rater.raterId, solutions[k]!.id, at, at + 60_000);
        await h.run('INSERT INTO ratings (rater_id, solution_id, task_id, value, created_at) VALUES (?, ?, ?, ?, ?)', rater.raterId, solutions[k]!.id, taskId, k % 2, at);
      }
      for (let k = 0; k < 13; k++) await pairVote(h, raterId, solutions[k % 12]!.id, solutions[(k + 5) % 12]!.id, 'left');
      expect((await status(h)).retrain).toMatchObject({ ratingsSinceLast: 23, ratingsNeeded: 1 });
      expect(await retrainer.maybeRetrain()).toBeUndefined();
      await pairVote(h, raterId, solutions[1]!.id, solutions[2]!.id, 'tie');
      // The second attempt (kept or not: the 14 pair votes are arbitrary).
      expect(await retrainer.maybeRetrain()).toMatchObject({ id: 2, trigger: 'ratings' });
      await retrainer.stop();
    });

    it('trains when every binary label is in one class, judged by its pairs (and without pairs still rejects it)', async () => {
      const h = await pairApp({ criticRetrain: { everyRatings: 0, minSolutions: 10, minVotes: 2, checkSeconds: 0, epochs: 20 } });
      const solutions = await insertEpisodeSolutions(h.app, 12, 7);
      // Every solution "natural" by its binary votes.
      await h.run('UPDATE solutions SET vote_sum = 8, vote_count = 10, load = 10');
      const alone = await retrain(h);
      expect(alone).toMatchObject({ outcome: 'rejected', auc: null });
      expect(alone.reason).toMatch(/every labelled solution is in one class/);

      const { raterId } = await newRater(h.app);
      await roundRobin(h, solutions, raterId);
      const training = await retrain(h);
      expect(training).toMatchObject({ outcome: 'accepted', criticId: 1, auc: null, ratings: 120 + 66, reason: null });
      const critic = (await request(h.app).get('/api/critic').expect(200)).body as { metrics: CriticMetricsReport };
      expect(critic.metrics).toMatchObject({ auc: null, binarySamples: 12, trainPairs: 66 });
      expect(critic.metrics.pairAccuracy).not.toBeNull();
    });

    it('rejects a critic that ranks backwards once there are enough pairs or enough of each class, with the reason; the first one too', async () => {
      const h = await pairApp({ criticComputer: computerWith((c) => ({ ...c, metrics: { ...c.metrics, pairAccuracy: 0.3, heldOutPairs: FLOOR_MIN_PAIRS } })) });
      const solutions = await insertEpisodeSolutions(h.app, 12, 7);
      const { raterId } = await newRater(h.app);
      await roundRobin(h, solutions, raterId);
      const rejected = await retrain(h);
      expect(rejected).toMatchObject({ outcome: 'rejected', criticId: null });
      expect(rejected.reason).toBe(`its held-out pair accuracy 0.300 on ${FLOOR_MIN_PAIRS} pair votes is below the floor of 0.40: it orders the crowd's pairs backwards`);
      expect((await status(h)).critic).toBeNull();

      // On fewer held-out pairs the same accuracy is no evidence: kept.
      const few = await pairApp({ criticComputer: computerWith((c) => ({ ...c, metrics: { ...c.metrics, pairAccuracy: 0.3, heldOutPairs: FLOOR_MIN_PAIRS - 1 } })) }, h);
      expect(await retrain(few)).toMatchObject({ outcome: 'accepted', criticId: 1 });

      // An AUC of 0.12 on 6 natural and 6 not (as the early critics had) is rejected too, though critic 1 has none to compare it with.
      await h.run('UPDATE solutions SET vote_sum = CASE WHEN id % 2 = 0 THEN 9 ELSE 1 END, vote_count = 10, load = 10');
      const backwards = await pairApp({ criticComputer: computerWith((c) => ({ ...c, metrics: { ...c.metrics, auc: 0.12 } })) }, h);
      const byAuc = await retrain(backwards);
      expect(byAuc).toMatchObject({ outcome: 'rejected', auc: 0.12 });
      expect(byAuc.reason).toBe("its out-of-fold AUC 0.120 on 6 natural and 6 not natural solutions is below the floor of 0.40: it ranks the crowd's classes backwards");
    });

    it('compares a new critic with the current one on the pair votes between solutions the current one never learned from', async () => {
      const h = await pairApp({ criticRetrain: { everyRatings: 0, minSolutions: 10, minVotes: 2, checkSeconds: 0, epochs: 20 } });
      const first = await insertEpisodeSolutions(h.app, 12, 7);
      const { raterId } = await newRater(h.app);
      await roundRobin(h, first, raterId);
      expect(await retrain(h)).toMatchObject({ outcome: 'accepted', criticId: 1 });

      const second = await insertEpisodeSolutions(h.app, 12, 8);
      await roundRobin(h, second, raterId);
      const { job } = await readTrainingJob(h.app.locals.repos, { seed: 3, minVotes: 2, epochs: 20 });
      expect(job.incumbent?.learnedFrom).toEqual(first.map((s) => s.id));
      const comparison = (await computeCritic(job)).comparison as CriticPairComparison;
      // No binary label anywhere: compared on the 66 pair votes among the twelve new ones (fewer if some are ties).
      const decisive = second.flatMap((a, i) => second.slice(i + 1).filter((b) => judge(a, b) !== 'tie')).length;
      expect(comparison).toMatchObject({ incumbentId: 1, solutions: 12, pairs: decisive });
      // Critic 1's pair accuracy there, recomputed from its scores.
      const critic1 = new CriticScorer(((await request(h.app).get('/api/critic/1').expect(200)).body as { model: CriticModel }).model);
      const index = new Map(job.rated.map((row, i) => [row.id, i]));
      const scores = job.rated.map((row) => critic1.score(clipFeatures(storedConfig(row.config), row.clip)));
      const unseenPairs = job.pairs
        .filter((p) => p.choice !== 'tie' && !job.incumbent!.learnedFrom.includes(p.left) && !job.incumbent!.learnedFrom.includes(p.right))
        .map((p) => ({ a: index.get(p.left)!, b: index.get(p.right)!, outcome: p.choice === 'left' ? 1 : 0 }));
      expect(comparison.incumbentPairAccuracy).toBe(pairAccuracy(unseenPairs, (i) => scores[i]!));

      // The rule: worse there by more than the tolerance, rejected with the reason; within it, accepted.
      const worse = await pairApp({ criticComputer: computerWith((c) => ({ ...c, comparison: { ...comparison, pairAccuracy: 0.7, incumbentPairAccuracy: 0.8 } })) }, h);
      const rejected = await retrain(worse);
      expect(rejected).toMatchObject({ outcome: 'rejected' });
      expect(rejected.reason).toBe(
        `on the ${decisive} pair votes between the 12 labelled solutions critic 1 never learned from, its out-of-fold pair accuracy 0.700 is worse than critic 1's 0.800 by more than 0.05`,
      );
      const close = await pairApp({ criticComputer: computerWith((c) => ({ ...c, comparison: { ...comparison, pairAccuracy: 0.76, incumbentPairAccuracy: 0.8 } })) }, h);
      expect(await retrain(close)).toMatchObject({ outcome: 'accepted', criticId: 2 });
    });
  });
});

describe('the floor', () => {
  const metrics = { auc: 0.2, accuracy: 0.3, trainSamples: 20, heldOutSamples: 20, folds: 5, binarySamples: 20, pairAccuracy: null, trainPairs: 0, heldOutPairs: 0 };
  const job = (good: number, poor: number) => ({
    rated: [...Array.from({ length: good }, () => ({ voteSum: 3, voteCount: 3 })), ...Array.from({ length: poor }, () => ({ voteSum: 0, voteCount: 3 }))].map((row, i) => ({
      id: i + 1,
      config: '{}',
      clip: new Uint8Array(),
      ...row,
    })),
  });

  it(`applies to the AUC with at least ${FLOOR_MIN_PER_CLASS} solutions of each class, and only below 0.4`, () => {
    expect(belowFloor(metrics, job(FLOOR_MIN_PER_CLASS, FLOOR_MIN_PER_CLASS))).toMatch(/AUC 0.200 on 5 natural and 5 not natural solutions is below the floor of 0.40/);
    expect(belowFloor(metrics, job(15, FLOOR_MIN_PER_CLASS - 1))).toBeNull();
    expect(belowFloor({ ...metrics, auc: 0.41 }, job(10, 10))).toBeNull();
    expect(belowFloor({ ...metrics, auc: null }, job(10, 10))).toBeNull();
  });

  it(`applies to the pair accuracy with at least ${FLOOR_MIN_PAIRS} held-out pair votes`, () => {
    const pairs = { ...metrics, auc: null, pairAccuracy: 0.35, heldOutPairs: FLOOR_MIN_PAIRS };
    expect(belowFloor(pairs, job(0, 0))).toMatch(/pair accuracy 0.350 on 20 pair votes is below the floor of 0.40/);
    expect(belowFloor({ ...pairs, heldOutPairs: FLOOR_MIN_PAIRS - 1 }, job(0, 0))).toBeNull();
    expect(belowFloor({ ...pairs, pairAccuracy: 0.45 }, job(0, 0))).toBeNull();
  });
});
