import type { CriticStatus, CriticTraining } from '@crowdanim/core/schema';
import type { Logger } from 'pino';
import type { CriticMetrics } from '@crowdanim/core';
import type { ComputedCritic, CriticTrainingJob } from '../critic/train.js';
import { MIN_CRITIC_PAIR_VOTES, readTrainingJob, storeCritic } from '../critic/train.js';
import type { CriticComputer } from '../critic/thread-trainer.js';
import type { AdminVia } from '../repositories/admin-log.js';
import type { CriticRow, CriticTrainingRow, CriticTrainingTrigger, VoteWatermarks } from '../repositories/critics.js';
import type { Store } from '../repositories/store.js';
import { criticSummary } from './critics.js';

/**
 * A new critic replaces the current one only if its AUC is at most this much
 * below the current one's: on the labelled solutions the current one never
 * learned from when there are enough (computeCritic's comparison; a first
 * critic's own 5-fold AUC on 24 solutions, 0.688, kept every later critic
 * out of a loop of 96 when the 5-fold AUCs were compared, docs/crowd-loop.md),
 * else their own 5-fold AUCs. Fold-to-fold noise of the AUC on ~30-100
 * noisy labels is a few hundredths, so a stricter rule would keep an old
 * critic that learned from far fewer ratings; a looser one would let a bad
 * draw (a fold split that happens to be hard) replace a good critic.
 */
export const CRITIC_AUC_TOLERANCE = 0.05;

/**
 * The floor: a critic whose held-out AUC, or held-out pair accuracy, is
 * below 0.5 by more than this ranks the crowd's judgements backwards, and is
 * rejected whatever the current critic (also when there is none), once the
 * figure rests on enough evidence (FLOOR_MIN_PER_CLASS, FLOOR_MIN_PAIRS).
 * Early critics of a loop came out at 5-fold AUC 0.10-0.13 on 16-24
 * solutions (docs/crowd-loop.md) and, as a fitness term, steered the search
 * away from what the crowd calls natural. 0.1 below chance: a critic with
 * no signal lands there by bad luck only rarely (the AUC's standard error on
 * 8 + 8 solutions is about 0.15, the pair accuracy's on 20 pairs about 0.11),
 * and one that ranks the right way (AUC 0.7) almost never.
 */
export const CRITIC_FLOOR_MARGIN = 0.1;
/** The AUC floor applies with at least this many labelled solutions of each class (with fewer the AUC takes a handful of values). */
export const FLOOR_MIN_PER_CLASS = 5;
/** The pair-accuracy floor applies with at least this many held-out decisive pair votes. */
export const FLOOR_MIN_PAIRS = 20;

export interface CriticRetrainSettings {
  /** New ratings and pair votes (gold checks not counted) since the last attempt that start one; 0 turns automatic retraining off. */
  everyRatings: number;
  /** Labelled solutions a critic needs (at least MIN_CRITIC_SOLUTIONS). */
  minSolutions: number;
  /** Votes that make a solution labelled (as MIN_CRITIC_PAIR_VOTES pair votes do). */
  minVotes: number;
  /** Period of the background check for ratings written by other processes, in seconds (0: only after votes here). */
  checkSeconds: number;
  /**
   * Least time from the start of one training to the start of the next
   * automatic one, in seconds (0: none; default 60). Under a heavy crowd
   * `everyRatings` comes round every few seconds, and each training reads
   * the whole training set and stores the critic's view of every solution
   * on the main thread.
   */
  minIntervalSeconds?: number | undefined;
  /** Training epochs (default core's). */
  epochs?: number | undefined;
}

/** CriticRetrainSettings.minIntervalSeconds when not given. */
export const DEFAULT_MIN_INTERVAL_S = 60;

/**
 * Retrains the naturalness critic by itself: after every
 * `everyRatings` new ratings once enough solutions are labelled, or when
 * the admin asks. The training runs on a worker thread (the computer);
 * only the database reads and the final write run here. A new critic
 * replaces the newest only if its AUC is not worse by more than
 * CRITIC_AUC_TOLERANCE; every attempt is kept in critic_trainings with its
 * outcome and reason. Attempts run one at a time here, and automatic ones
 * on one instance at a time (Store.exclusive: with several instances on one
 * PostgreSQL database, the one that holds the lock trains; the others find
 * the retraining done when they look next).
 */
export class CriticRetrainer {
  private queue: Promise<unknown> = Promise.resolve();
  /** Attempts queued or under way. */
  private pending = 0;
  /** Votes seen here since the last look at the database, and how many make the next look worth it. */
  private votesSinceLook = 0;
  private votesBeforeLook = 0;
  private lookScheduled = false;
  private finishedWaiters: ((training: CriticTraining) => void)[] = [];
  private timer: NodeJS.Timeout | undefined;
  /** A retraining due but too soon after the last one waits for this timer; votes do not look meanwhile. */
  private deferred: NodeJS.Timeout | undefined;
  private stopped = false;

  constructor(
    private readonly repos: Store,
    private readonly computer: CriticComputer,
    readonly settings: CriticRetrainSettings,
    private readonly now: () => number,
    private readonly logger?: Logger,
  ) {}

  get running(): boolean {
    return this.pending > 0;
  }

  get enabled(): boolean {
    return this.settings.everyRatings > 0;
  }

  /** Marks attempts a previous process left running as failed, then looks at the database now and every checkSeconds. */
  async start(): Promise<void> {
    // Under the job's lock: an attempt still running is another instance's, not a dead one's.
    await this.repos.exclusive(RETRAIN_JOB, () => this.repos.critics.abandonRunning(this.now(), 'the server stopped during the training'));
    if (!this.enabled || this.stopped) return;
    this.look();
    if (this.settings.checkSeconds > 0) {
      this.timer = setInterval(() => this.look(), this.settings.checkSeconds * 1000);
      this.timer.unref();
    }
  }

  /** A look at the database in the background; its failure is logged, and the next look tries again. */
  private look(): void {
    this.maybeRetrain().catch((error: unknown) => this.logger?.error({ err: error }, 'critic retraining check failed'));
  }

  /**
   * Called for each vote, inside its write transaction: only counts, until
   * enough votes have arrived to make a retraining possibly due; the look
   * at the database happens after the commit.
   */
  noteVotes(count: number): void {
    if (!this.enabled || this.stopped || this.deferred) return;
    this.votesSinceLook += count;
    if (this.votesSinceLook >= this.votesBeforeLook && !this.lookScheduled) {
      this.lookScheduled = true;
      setImmediate(() => {
        this.lookScheduled = false;
        this.look();
      });
    }
  }

  /** Starts an automatic retraining if one is due and none is running; resolves with it, or undefined. */
  async maybeRetrain(): Promise<CriticTraining | undefined> {
    if (!this.enabled || this.running || this.stopped) return undefined;
    this.votesSinceLook = 0;
    return this.repos.exclusive(RETRAIN_JOB, async () => {
      const { retrain, lastTraining } = await this.status();
      if (retrain.solutionsNeeded > 0 || retrain.ratingsNeeded > 0) {
        // Each vote adds one rating and labels at most one more solution.
        this.votesBeforeLook = Math.max(1, retrain.ratingsNeeded, retrain.solutionsNeeded);
        return undefined;
      }
      const wait = this.tooSoonBy(lastTraining);
      // stop() may have run during the awaits: arm nothing and train nothing after it.
      if (this.stopped) return undefined;
      if (wait > 0) {
        this.deferred ??= setTimeout(() => {
          this.deferred = undefined;
          this.look();
        }, wait).unref();
        return undefined;
      }
      return this.retrain('ratings', 'api');
    });
  }

  /** How long (ms) after the last training's start the next automatic one may start: 0 when it may now. */
  private tooSoonBy(last: CriticTraining | null): number {
    const interval = (this.settings.minIntervalSeconds ?? DEFAULT_MIN_INTERVAL_S) * 1000;
    if (interval <= 0 || !last) return 0;
    return Math.max(0, Date.parse(last.startedAt) + interval - this.now());
  }

  /** Queues a retraining (after any under way) and resolves with its record once it has finished. */
  retrain(trigger: CriticTrainingTrigger, via: AdminVia): Promise<CriticTraining> {
    this.pending++;
    const attempt = this.queue.then(() => this.attempt(trigger, via)).finally(() => this.pending--);
    this.queue = attempt.catch(() => undefined);
    return attempt;
  }

  /** Resolves with the next attempt to finish (automatic or not). */
  nextTraining(): Promise<CriticTraining> {
    return new Promise((resolve) => this.finishedWaiters.push(resolve));
  }

  /** Resolves once every queued retraining has finished. */
  async idle(): Promise<void> {
    await this.queue;
  }

  async stop(): Promise<void> {
    this.stopped = true;
    if (this.timer) clearInterval(this.timer);
    if (this.deferred) clearTimeout(this.deferred);
    await this.computer.close();
    await this.queue;
  }

  async status(): Promise<CriticStatus> {
    const { critics } = this.repos;
    const [latest, lastTraining, labelled] = await Promise.all([critics.latest(), critics.latestTraining(), critics.labelledCount(this.settings.minVotes, MIN_CRITIC_PAIR_VOTES)]);
    // Pair votes are ratings here: each is one rater's judgement a retraining learns from.
    const votesAfter = async (marks: VoteWatermarks) => (await critics.ratingsAfter(marks.ratings)) + (await critics.pairVotesAfter(marks.pairs));
    const [sinceAttempt, sinceLast] = await Promise.all([
      votesAfter(this.attemptWatermark(latest, lastTraining)),
      votesAfter({ ratings: latest?.rating_watermark ?? 0, pairs: latest?.pair_watermark ?? 0 }),
    ]);
    return {
      critic: latest ? criticSummary(latest) : null,
      retrain: {
        enabled: this.enabled,
        everyRatings: this.settings.everyRatings,
        minSolutions: this.settings.minSolutions,
        minVotes: this.settings.minVotes,
        minPairVotes: MIN_CRITIC_PAIR_VOTES,
        labelledSolutions: labelled,
        ratingsSinceLast: sinceLast,
        solutionsNeeded: Math.max(0, this.settings.minSolutions - labelled),
        ratingsNeeded: this.enabled ? Math.max(0, this.settings.everyRatings - sinceAttempt) : 0,
        running: this.running,
      },
      lastTraining: lastTraining ? trainingReport(lastTraining) : null,
    };
  }

  /** Where the ratings and pair votes counted towards the next automatic attempt start: the newest critic's or the last attempt's samples. */
  private attemptWatermark(critic: CriticRow | undefined, lastTraining: CriticTrainingRow | undefined): VoteWatermarks {
    const last = lastTraining?.outcome === 'running' ? undefined : lastTraining;
    return {
      ratings: Math.max(critic?.rating_watermark ?? 0, last?.rating_watermark ?? 0),
      pairs: Math.max(critic?.pair_watermark ?? 0, last?.pair_watermark ?? 0),
    };
  }

  private async attempt(trigger: CriticTrainingTrigger, via: AdminVia): Promise<CriticTraining> {
    const { critics } = this.repos;
    const [latestCritic, latestTraining] = await Promise.all([critics.latest(), critics.latestTraining()]);
    const previous = this.attemptWatermark(latestCritic, latestTraining);
    const id = await critics.startTraining(trigger, this.now());
    const finish = async (outcome: 'accepted' | 'rejected' | 'failed', fields: { reason: string | null; criticId?: number; computed?: ComputedCritic; marks: VoteWatermarks }) => {
      const metrics = fields.computed?.metrics;
      await critics.finishTraining({
        id,
        finishedAt: this.now(),
        outcome,
        reason: fields.reason,
        criticId: fields.criticId ?? null,
        auc: metrics && metrics.auc !== null && Number.isFinite(metrics.auc) ? metrics.auc : null,
        accuracy: metrics?.accuracy ?? null,
        solutions: fields.computed?.solutions ?? 0,
        ratings: fields.computed?.ratings ?? 0,
        watermark: fields.marks.ratings,
        pairWatermark: fields.marks.pairs,
      });
      const training = trainingReport((await critics.training(id))!);
      const log = { criticTraining: { ...training, via } };
      if (outcome === 'accepted') this.logger?.info(log, `critic ${training.criticId} trained (${trigger})`);
      else this.logger?.warn(log, `critic retraining ${outcome}: ${fields.reason}`);
      if (trigger === 'admin') await this.repos.adminLog.insert(this.now(), via, 'critic_retrain', `training:${id}`, { outcome, criticId: training.criticId });
      const waiters = this.finishedWaiters;
      this.finishedWaiters = [];
      for (const resolve of waiters) resolve(training);
      return training;
    };
    try {
      const labelled = await critics.labelledCount(this.settings.minVotes, MIN_CRITIC_PAIR_VOTES);
      if (labelled < this.settings.minSolutions) {
        return finish('rejected', {
          reason: `a critic needs ${this.settings.minSolutions} labelled solutions (each with at least ${this.settings.minVotes} votes); there are ${labelled}`,
          marks: previous,
        });
      }
      const { job, watermark, pairWatermark } = await readTrainingJob(this.repos, { seed: id, minVotes: this.settings.minVotes, epochs: this.settings.epochs });
      const marks = { ratings: watermark, pairs: pairWatermark };
      let computed: ComputedCritic;
      try {
        computed = await this.computer.compute(job);
      } catch (error) {
        return finish('failed', { reason: (error as Error).message, marks });
      }
      const current = await critics.latest();
      const unjudged = withoutEvidence(computed.metrics);
      if (unjudged !== null) return finish('rejected', { reason: unjudged, computed, marks });
      const floor = belowFloor(computed.metrics, job);
      if (floor !== null) return finish('rejected', { reason: floor, computed, marks });
      const worse = current ? worseThanCurrent(current, computed) : null;
      if (worse !== null) return finish('rejected', { reason: worse, computed, marks });
      const stored = await storeCritic(this.repos, computed, { now: this.now(), watermark, pairWatermark });
      return finish('accepted', { reason: null, criticId: stored.id, computed, marks });
    } catch (error) {
      this.logger?.error({ err: error }, 'critic retraining failed');
      return finish('failed', { reason: (error as Error).message, marks: previous });
    }
  }
}

/**
 * Why a computed critic cannot be judged at all, or null: its held-out
 * metrics need binary labels of both classes (AUC) or held-out pair votes
 * (pair accuracy).
 */
function withoutEvidence(metrics: CriticMetrics): string | null {
  if ((metrics.auc !== null && Number.isFinite(metrics.auc)) || metrics.pairAccuracy !== null) return null;
  if (metrics.trainPairs === 0) return 'every labelled solution is in one class (all natural or all not): the AUC is undefined, and a critic cannot learn a boundary';
  return (
    `every labelled solution with binary votes is in one class (or there are none), and none of the ${metrics.trainPairs} pair votes ` +
    'had both of its solutions in one fold (or all were ties): nothing held out to judge the critic by'
  );
}

/** Why a computed critic ranks the crowd backwards (below the floor, CRITIC_FLOOR_MARGIN), or null. */
export function belowFloor(metrics: CriticMetrics, job: Pick<CriticTrainingJob, 'rated'>): string | null {
  const floor = 0.5 - CRITIC_FLOOR_MARGIN;
  const binary = job.rated.filter((row) => row.voteCount > 0);
  const good = binary.filter((row) => row.voteSum / row.voteCount >= 0.5).length;
  const poor = binary.length - good;
  if (metrics.auc !== null && Math.min(good, poor) >= FLOOR_MIN_PER_CLASS && metrics.auc < floor) {
    return `its out-of-fold AUC ${metrics.auc.toFixed(3)} on ${good} natural and ${poor} not natural solutions is below the floor of ${floor.toFixed(2)}: it ranks the crowd's classes backwards`;
  }
  if (metrics.pairAccuracy !== null && metrics.heldOutPairs >= FLOOR_MIN_PAIRS && metrics.pairAccuracy < floor) {
    return `its held-out pair accuracy ${metrics.pairAccuracy.toFixed(3)} on ${metrics.heldOutPairs} pair votes is below the floor of ${floor.toFixed(2)}: it orders the crowd's pairs backwards`;
  }
  return null;
}

/**
 * Why a computed critic must not replace `current`, or null. On the labelled
 * solutions `current` never learned from, when the training compared them
 * there (and `current` is still the critic it compared with): by AUC on
 * their binary labels, or by pair accuracy on the pair votes between them
 * when their labels were too few or of one class. Else on the two critics'
 * own 5-fold AUCs, or their held-out pair accuracies when either has no
 * AUC; with neither in common the new critic (trained on more votes) is kept.
 */
function worseThanCurrent(current: CriticRow, computed: ComputedCritic): string | null {
  const { comparison } = computed;
  const tolerance = CRITIC_AUC_TOLERANCE;
  if (comparison !== null && comparison.incumbentId === current.id) {
    if ('pairs' in comparison) {
      if (comparison.pairAccuracy >= comparison.incumbentPairAccuracy - tolerance) return null;
      return (
        `on the ${comparison.pairs} pair votes between the ${comparison.solutions} labelled solutions critic ${current.id} never learned from, ` +
        `its out-of-fold pair accuracy ${comparison.pairAccuracy.toFixed(3)} is worse than critic ${current.id}'s ${comparison.incumbentPairAccuracy.toFixed(3)} by more than ${tolerance}`
      );
    }
    if (comparison.auc >= comparison.incumbentAuc - tolerance) return null;
    return (
      `on the ${comparison.solutions} labelled solutions critic ${current.id} never learned from, its out-of-fold AUC ${comparison.auc.toFixed(3)} ` +
      `is worse than critic ${current.id}'s ${comparison.incumbentAuc.toFixed(3)} by more than ${tolerance}`
    );
  }
  const stored = JSON.parse(current.metrics) as { auc?: number | null; pairAccuracy?: number | null };
  const { auc, pairAccuracy } = computed.metrics;
  const currentAuc = stored.auc;
  if (typeof currentAuc === 'number' && Number.isFinite(currentAuc) && auc !== null && Number.isFinite(auc)) {
    if (auc >= currentAuc - tolerance) return null;
    return `its AUC ${auc.toFixed(3)} is worse than critic ${current.id}'s ${currentAuc.toFixed(3)} by more than ${tolerance}`;
  }
  const currentPairs = stored.pairAccuracy;
  if (typeof currentPairs === 'number' && pairAccuracy !== null && pairAccuracy < currentPairs - tolerance) {
    return `its held-out pair accuracy ${pairAccuracy.toFixed(3)} is worse than critic ${current.id}'s ${currentPairs.toFixed(3)} by more than ${tolerance}`;
  }
  return null;
}

/** The lock name of automatic retraining (Store.exclusive). */
const RETRAIN_JOB = 'critic-retrain';

export function trainingReport(row: CriticTrainingRow): CriticTraining {
  return {
    id: row.id,
    trigger: row.trigger,
    startedAt: new Date(row.started_at).toISOString(),
    finishedAt: row.finished_at === null ? null : new Date(row.finished_at).toISOString(),
    outcome: row.outcome,
    reason: row.reason,
    criticId: row.critic_id,
    auc: row.auc,
    accuracy: row.accuracy,
    solutions: row.solutions,
    ratings: row.ratings,
  };
}
