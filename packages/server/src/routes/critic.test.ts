import { CriticScorer, parseExperimentConfig, rocAuc, type CriticModel, type CriticReport, type CriticStatus, type CriticTraining } from '@crowdanim/core';
import { clipFeatures, storedConfig } from '../critic/margin.js';
import request from 'supertest';
import { describe, expect, it } from 'vitest';
import { computeCritic, readTrainingJob, type CriticComparison } from '../critic/train.js';
import type { CriticComputer } from '../critic/thread-trainer.js';
import type { AppOptions } from '../http/app.js';
import { insertEpisodeSolutions } from '../test-support/episode-solutions.js';
import { errorCode, makeApp, newRater, snapshot, type Harness, forEachEngine } from '../test-support/harness.js';

const ADMIN = 'test-admin-token-0123456789';
const adminAuth = `Bearer ${ADMIN}`;

/**
 * A crowd of `raters` raters, each rating every solution once through the
 * API: "natural" when the solution walked at least the median distance, so
 * that both classes exist and a critic can learn them (distance is among
 * its features) whatever order the tasks come in.
 */
async function crowdRates(h: Harness, solutions: { id: number; distance: number }[], raters: number): Promise<number> {
  const median = [...solutions.map((s) => s.distance)].sort((a, b) => a - b)[Math.floor(solutions.length / 2)]!;
  const distance = new Map(solutions.map((s) => [s.id, s.distance]));
  let votes = 0;
  for (let r = 0; r < raters; r++) {
    const { auth } = await newRater(h.app);
    for (let i = 0; i < solutions.length; i++) {
      const task = (await request(h.app).post('/api/tasks').set('Authorization', auth).expect(201)).body as { taskId: number; solutionId: number };
      const value = distance.get(task.solutionId)! >= median;
      await request(h.app).post(`/api/tasks/${task.taskId}/rating`).set('Authorization', auth).send({ value: value ? 1 : 0 }).expect(201);
      votes++;
    }
  }
  return votes;
}

function crowdApp(options: Partial<AppOptions> = {}, on?: Harness): Promise<Harness> {
  return (on ? on.another.bind(on) : makeApp)({
    goldRate: 0,
    targetVotes: 5,
    adminToken: ADMIN,
    // No least interval between automatic retrainings (the default's 60 s): the tests retrain in quick succession on a manual clock.
    criticRetrain: { everyRatings: 24, minSolutions: 10, minVotes: 2, checkSeconds: 0, epochs: 20, minIntervalSeconds: 0 },
    ...options,
  });
}

const status = async (h: Harness) => (await request(h.app).get('/api/critic/status').expect(200)).body as CriticStatus;

/**
 * A computer that trains as the server does, then reports the AUCs it is
 * given (to exercise the replacement rule): the new critic's 5-fold AUC, and
 * optionally the two critics' AUCs on the solutions the current one never
 * learned from (without: no such comparison, so the rule compares the
 * 5-fold AUCs).
 */
function computerWithAuc(auc: number, unseen?: { auc: number; incumbentAuc: number }): CriticComputer {
  return {
    compute: async (job) => {
      const computed = await computeCritic(job);
      const comparison = unseen && job.incumbent ? { incumbentId: job.incumbent.id, solutions: 12, ...unseen } : null;
      return { ...computed, metrics: { ...computed.metrics, auc }, comparison };
    },
    close: () => Promise.resolve(),
  };
}

forEachEngine(() => {
  describe('the critic retrains by itself', () => {
    it('after enough new ratings once enough solutions are labelled, on a worker thread; every critic stays served by id', async () => {
      const h = await crowdApp();
      const solutions = await insertEpisodeSolutions(h.app, 12, 7);
      const before = await status(h);
      expect(before.critic).toBeNull();
      expect(before.retrain).toMatchObject({ enabled: true, everyRatings: 24, minSolutions: 10, minVotes: 2, labelledSolutions: 0, solutionsNeeded: 10, ratingsNeeded: 24, running: false });
      const missing = await request(h.app).get('/api/critic').expect(404);
      expect(errorCode(missing)).toBe('not_found');
      expect((missing.body as { error: { message: string } }).error.message).toMatch(/10 more solutions need 2 votes each, and it trains by itself after 24 more ratings/);

      // One rater: 12 ratings, nothing labelled yet (2 votes each needed), nothing due.
      await crowdRates(h, solutions, 1);
      expect((await status(h)).retrain).toMatchObject({ labelledSolutions: 0, ratingsSinceLast: 12, ratingsNeeded: 12, solutionsNeeded: 10 });

      const trained = h.app.locals.services.criticRetrainer.nextTraining();
      await crowdRates(h, solutions, 1);
      const training = await trained;
      expect(training).toMatchObject({ trigger: 'ratings', outcome: 'accepted', criticId: 1, solutions: 12, ratings: 24, reason: null });
      expect(training.auc).toBeGreaterThan(0.5);

      const after = await status(h);
      expect(after.critic).toMatchObject({ id: 1, solutions: 12, ratings: 24 });
      expect(after.retrain).toMatchObject({ labelledSolutions: 12, ratingsSinceLast: 0, ratingsNeeded: 24, running: false });
      expect(after.lastTraining).toEqual(training);

      const newest = (await request(h.app).get('/api/critic').expect(200)).body as CriticReport & { model: { id: string } };
      expect(newest.model.id).toBe('critic-1');
      expect(newest.metrics.folds).toBe(5);
      // The served model is what a config's fitness.critic takes.
      expect(() => parseExperimentConfig({ fitness: { weights: { naturalness: 0.5 }, critic: newest.model } })).not.toThrow();
      const byId = await request(h.app).get('/api/critic/1').expect(200);
      expect(byId.body).toEqual(newest);
      expect(byId.headers['cache-control']).toMatch(/immutable/);

      // Every solution carries the newest critic's prediction.
      for (const { id } of solutions) {
        const detail = (await request(h.app).get(`/api/solutions/${id}`).expect(200)).body as { critic: { criticId: number; score: number } };
        expect(detail.critic.criticId).toBe(1);
        expect(detail.critic.score).toBeGreaterThanOrEqual(0);
        expect(detail.critic.score).toBeLessThanOrEqual(1);
      }

      // Another round of ratings trains critic 2; critic 1 stays served, and a config naming it re-simulates against it.
      const again = h.app.locals.services.criticRetrainer.nextTraining();
      await crowdRates(h, solutions, 2);
      const second = await again;
      expect(second.outcome).toBe('accepted');
      expect(second.criticId).toBe(2);
      expect(((await request(h.app).get('/api/critic').expect(200)).body as CriticReport).id).toBe(2);
      expect((await request(h.app).get('/api/critic/1').expect(200)).body).toEqual(newest);
      const scored = (await request(h.app).get(`/api/solutions/${solutions[0]!.id}`).expect(200)).body as { critic: { criticId: number } };
      expect(scored.critic.criticId).toBe(2);
      await h.app.locals.services.criticRetrainer.stop();
    });

    it('starts an automatic retraining no sooner than minIntervalSeconds after the last one', async () => {
      const h = await crowdApp({ criticRetrain: { everyRatings: 24, minSolutions: 10, minVotes: 2, checkSeconds: 0, epochs: 20, minIntervalSeconds: 120 } });
      const retrainer = h.app.locals.services.criticRetrainer;
      const solutions = await insertEpisodeSolutions(h.app, 12, 7);
      const first = retrainer.nextTraining();
      await crowdRates(h, solutions, 2);
      expect((await first).outcome).toBe('accepted');
      // Another 24 ratings: due by count, but only a minute of the two has passed.
      await crowdRates(h, solutions, 2);
      h.clock.advance(60_000);
      expect((await status(h)).retrain).toMatchObject({ ratingsNeeded: 0, solutionsNeeded: 0, running: false });
      expect(await retrainer.maybeRetrain()).toBeUndefined();
      expect((await status(h)).lastTraining).toMatchObject({ id: 1 });
      h.clock.advance(60_000);
      const second = await retrainer.maybeRetrain();
      expect(second).toMatchObject({ trigger: 'ratings', outcome: 'accepted', criticId: 2 });
      await retrainer.stop();
    });

    it('keeps the current critic when a new one is worse by more than the tolerance, and says why', async () => {
      const h = await crowdApp({ criticComputer: computerWithAuc(0.9) });
      const solutions = await insertEpisodeSolutions(h.app, 12, 7);
      let next = h.app.locals.services.criticRetrainer.nextTraining();
      await crowdRates(h, solutions, 2);
      expect(await next).toMatchObject({ outcome: 'accepted', criticId: 1, auc: 0.9 });

      const worse = await crowdApp({ criticComputer: computerWithAuc(0.8) }, h);
      next = worse.app.locals.services.criticRetrainer.nextTraining();
      const training = (await request(worse.app).post('/api/admin/critic/retrain').set('Authorization', adminAuth).expect(200)).body as CriticTraining;
      expect(await next).toEqual(training);
      expect(training).toMatchObject({ trigger: 'admin', outcome: 'rejected', criticId: null, auc: 0.8 });
      expect(training.reason).toMatch(/AUC 0.800 is worse than critic 1's 0.900 by more than 0.05/);
      expect(((await request(worse.app).get('/api/critic').expect(200)).body as CriticReport).id).toBe(1);
      expect((await status(worse)).lastTraining).toEqual(training);

      // Within the tolerance it replaces the critic.
      const close = await crowdApp({ criticComputer: computerWithAuc(0.86) }, h);
      const accepted = (await request(close.app).post('/api/admin/critic/retrain').set('Authorization', adminAuth).expect(200)).body as CriticTraining;
      expect(accepted).toMatchObject({ outcome: 'accepted', criticId: 2 });
    });

    it('compares a new critic with the current one on the solutions the current one never learned from, when there are such', async () => {
      const h = await crowdApp({ criticComputer: computerWithAuc(0.9) });
      const solutions = await insertEpisodeSolutions(h.app, 12, 7);
      const next = h.app.locals.services.criticRetrainer.nextTraining();
      await crowdRates(h, solutions, 2);
      expect(await next).toMatchObject({ outcome: 'accepted', criticId: 1, auc: 0.9 });

      // Critic 1 scores 0.70 on the solutions new to it: 0.80 replaces it, though below its own 5-fold 0.90.
      const better = await crowdApp({ criticComputer: computerWithAuc(0.8, { auc: 0.8, incumbentAuc: 0.7 }) }, h);
      const accepted = (await request(better.app).post('/api/admin/critic/retrain').set('Authorization', adminAuth).expect(200)).body as CriticTraining;
      expect(accepted).toMatchObject({ outcome: 'accepted', criticId: 2, auc: 0.8, reason: null });

      // Critic 2 scores 0.95 on them and the new one 0.85: no replacement, and the reason says on what they were compared.
      const worse = await crowdApp({ criticComputer: computerWithAuc(0.99, { auc: 0.85, incumbentAuc: 0.95 }) }, h);
      const rejected = (await request(worse.app).post('/api/admin/critic/retrain').set('Authorization', adminAuth).expect(200)).body as CriticTraining;
      expect(rejected).toMatchObject({ outcome: 'rejected', criticId: null });
      expect(rejected.reason).toBe("on the 12 labelled solutions critic 2 never learned from, its out-of-fold AUC 0.850 is worse than critic 2's 0.950 by more than 0.05");
    });

    it('scores the current critic, in the training itself, on the labelled solutions it never learned from', async () => {
      const h = await crowdApp({ criticRetrain: { everyRatings: 0, minSolutions: 10, minVotes: 2, checkSeconds: 0, epochs: 20 } });
      const repos = h.app.locals.repos;
      const first = await insertEpisodeSolutions(h.app, 12, 7);
      await crowdRates(h, first, 2);
      const { job: initial } = await readTrainingJob(repos, { seed: 1, minVotes: 2, epochs: 20 });
      expect(initial.incumbent).toBeUndefined();
      expect((await computeCritic(initial)).comparison).toBeNull();
      expect((await request(h.app).post('/api/admin/critic/retrain').set('Authorization', adminAuth).expect(200)).body).toMatchObject({ outcome: 'accepted', criticId: 1 });

      // More votes on the same solutions: nothing critic 1 did not learn from.
      await crowdRates(h, first, 1);
      const { job: same } = await readTrainingJob(repos, { seed: 2, minVotes: 2, epochs: 20 });
      expect(same.incumbent).toMatchObject({ id: 1, learnedFrom: first.map((s) => s.id) });
      expect((await computeCritic(same)).comparison).toBeNull();

      // Twelve new solutions, labelled after critic 1 (the fewest-votes-first queue gives them out first; half of them good).
      const second = await insertEpisodeSolutions(h.app, 12, 8);
      await crowdRates(h, second, 2);
      const { job } = await readTrainingJob(repos, { seed: 3, minVotes: 2, epochs: 20 });
      expect(job.incumbent?.learnedFrom).toEqual(first.map((s) => s.id));
      const comparison = (await computeCritic(job)).comparison as CriticComparison | null;
      expect(comparison).toMatchObject({ incumbentId: 1, solutions: 12 });
      // Critic 1's score of the twelve new ones, against their classes.
      const critic1 = new CriticScorer(((await request(h.app).get('/api/critic/1').expect(200)).body as { model: CriticModel }).model);
      const unseen = job.rated.filter((row) => !job.incumbent!.learnedFrom.includes(row.id));
      expect(unseen.map((row) => row.id)).toEqual(second.map((s) => s.id));
      const labels = unseen.map((row) => row.voteSum / row.voteCount >= 0.5);
      expect(comparison!.incumbentAuc).toBe(rocAuc(unseen.map((row) => critic1.score(clipFeatures(storedConfig(row.config), row.clip))), labels));
      expect(comparison!.auc).toBeGreaterThanOrEqual(0);
      expect(comparison!.auc).toBeLessThanOrEqual(1);
    });

    it('rejects, with the reason, a critic whose labelled solutions are all in one class (its AUC is undefined)', async () => {
      const h = await crowdApp({ criticRetrain: { everyRatings: 0, minSolutions: 10, minVotes: 2, checkSeconds: 0, epochs: 20 } });
      await insertEpisodeSolutions(h.app, 12, 7);
      for (let r = 0; r < 2; r++) {
        const { auth } = await newRater(h.app);
        for (let i = 0; i < 12; i++) {
          const task = (await request(h.app).post('/api/tasks').set('Authorization', auth).expect(201)).body as { taskId: number };
          await request(h.app).post(`/api/tasks/${task.taskId}/rating`).set('Authorization', auth).send({ value: 1 }).expect(201);
        }
      }
      // Trained on the worker thread, whose answer carries the NaN AUC back.
      const training = (await request(h.app).post('/api/admin/critic/retrain').set('Authorization', adminAuth).expect(200)).body as CriticTraining;
      expect(training).toMatchObject({ outcome: 'rejected', criticId: null, auc: null });
      expect(training.reason).toMatch(/every labelled solution is in one class/);
      expect((await status(h)).critic).toBeNull();
    });

    it('records a training that fails, and keeps the critic', async () => {
      const failing: CriticComputer = { compute: () => Promise.reject(new Error('out of memory in the training thread')), close: () => Promise.resolve() };
      const h = await crowdApp({ criticComputer: failing });
      const solutions = await insertEpisodeSolutions(h.app, 12, 7);
      const next = h.app.locals.services.criticRetrainer.nextTraining();
      await crowdRates(h, solutions, 2);
      expect(await next).toMatchObject({ trigger: 'ratings', outcome: 'failed', reason: 'out of memory in the training thread', criticId: null });
      expect((await status(h)).critic).toBeNull();
      // A failed attempt counts as an attempt: the next automatic one waits for new ratings.
      expect((await status(h)).retrain.ratingsNeeded).toBe(24);
    });

    it('on the admin action, after too few labelled solutions a rejection that says how many; recorded in the admin log', async () => {
      const h = await crowdApp();
      await insertEpisodeSolutions(h.app, 12, 7);
      expect((await request(h.app).post('/api/admin/critic/retrain').expect(401)).status).toBe(401);
      const rater = await newRater(h.app);
      expect(errorCode(await request(h.app).post('/api/admin/critic/retrain').set('Authorization', rater.auth).expect(403))).toBe('forbidden');

      const early = (await request(h.app).post('/api/admin/critic/retrain').set('Authorization', adminAuth).expect(200)).body as CriticTraining;
      expect(early).toMatchObject({ trigger: 'admin', outcome: 'rejected', criticId: null });
      expect(early.reason).toBe('a critic needs 10 labelled solutions (each with at least 2 votes); there are 0');

      const log = (await request(h.app).get('/api/admin/log').set('Authorization', adminAuth).expect(200)).body as { items: { action: string; target: string; via: string }[] };
      expect(log.items[0]).toMatchObject({ action: 'critic_retrain', target: `training:${early.id}`, via: 'api' });
    });

    it('is off with CROWDANIM_CRITIC_RETRAIN_RATINGS=0; the admin action still trains', async () => {
      const h = await crowdApp({ criticRetrain: { everyRatings: 0, minSolutions: 10, minVotes: 2, checkSeconds: 0, epochs: 20 } });
      const solutions = await insertEpisodeSolutions(h.app, 12, 7);
      await crowdRates(h, solutions, 3);
      const off = await status(h);
      expect(off.retrain).toMatchObject({ enabled: false, labelledSolutions: 12, ratingsNeeded: 0, running: false });
      expect(off.lastTraining).toBeNull();
      expect((await request(h.app).get('/api/critic').expect(404)).body.error.message).toMatch(/automatic retraining is off/);
      const training = (await request(h.app).post('/api/admin/critic/retrain').set('Authorization', adminAuth).expect(200)).body as CriticTraining;
      expect(training).toMatchObject({ outcome: 'accepted', criticId: 1, ratings: 36 });
    });

    it('answers 404 for a critic id that does not exist or is not an id, changing nothing', async () => {
      const h = await crowdApp();
      const before = await snapshot(h);
      for (const path of ['/api/critic/1', '/api/critic/0', '/api/critic/abc', '/api/critic/1.5', '/api/critic/-1']) {
        const res = await request(h.app).get(path).expect(404);
        expect(errorCode(res)).toBe('not_found');
      }
      expect(await snapshot(h)).toEqual(before);
    });
  });
});
