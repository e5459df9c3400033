import type { CriticStatus, CriticTraining } from '@crowdanim/core/schema';
import type { Logger } from 'pino';
import type { ComputedCritic } from '../critic/train.js';
import { readTrainingJob, storeCritic } from '../critic/train.js';
import type { CriticComputer } from '../critic/thread-trainer.js';
import type { AdminVia } from '../repositories/admin-log.js';
import type { CriticRow, CriticTrainingRow, CriticTrainingTrigger } from '../repositories/critics.js';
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

export interface CriticRetrainSettings {
  /** New ratings (gold checks not counted) since the last attempt that start one; 0 turns automatic retraining off. */
  everyRatings: number;
  /** Labelled solutions a critic needs (at least MIN_CRITIC_SOLUTIONS). */
  minSolutions: number;
  /** Votes that make a solution labelled. */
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
    const [latest, lastTraining, labelled] = await Promise.all([critics.latest(), critics.latestTraining(), critics.labelledCount(this.settings.minVotes)]);
    const [sinceAttempt, sinceLast] = await Promise.all([
      critics.ratingsAfter(this.attemptWatermark(latest?.rating_watermark, lastTraining)),
      critics.ratingsAfter(latest?.rating_watermark ?? 0),
    ]);
    return {
      critic: latest ? criticSummary(latest) : null,
      retrain: {
        enabled: this.enabled,
        everyRatings: this.settings.everyRatings,
        minSolutions: this.settings.minSolutions,
        minVotes: this.settings.minVotes,
        labelledSolutions: labelled,
        ratingsSinceLast: sinceLast,
        solutionsNeeded: Math.max(0, this.settings.minSolutions - labelled),
        ratingsNeeded: this.enabled ? Math.max(0, this.settings.everyRatings - sinceAttempt) : 0,
        running: this.running,
      },
      lastTraining: lastTraining ? trainingReport(lastTraining) : null,
    };
  }

  /** Where the ratings counted towards the next automatic attempt start: the newest critic's or the last attempt's samples. */
  private attemptWatermark(criticWatermark: number | undefined, lastTraining: CriticTrainingRow | undefined): number {
    return Math.max(criticWatermark ?? 0, lastTraining?.outcome === 'running' ? 0 : (lastTraining?.rating_watermark ?? 0));
  }

  private async attempt(trigger: CriticTrainingTrigger, via: AdminVia): Promise<CriticTraining> {
    const { critics } = this.repos;
    const [latestCritic, latestTraining] = await Promise.all([critics.latest(), critics.latestTraining()]);
    const previousWatermark = this.attemptWatermark(latestCritic?.rating_watermark, latestTraining);
    const id = await critics.startTraining(trigger, this.now());
    const finish = async (outcome: 'accepted' | 'rejected' | 'failed', fields: { reason: string | null; criticId?: number; computed?: ComputedCritic; watermark: number }) => {
      const metrics = fields.computed?.metrics;
      await critics.finishTraining({
        id,
        finishedAt: this.now(),
        outcome,
        reason: fields.reason,
        criticId: fields.criticId ?? null,
        auc: metrics && Number.isFinite(metrics.auc) ? metrics.auc : null,
        accuracy: metrics?.accuracy ?? null,
        solutions: fields.computed?.solutions ?? 0,
        ratings: fields.computed?.ratings ?? 0,
        watermark: fields.watermark,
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
      const labelled = await critics.labelledCount(this.settings.minVotes);
      if (labelled < this.settings.minSolutions) {
        return finish('rejected', {
          reason: `a critic needs ${this.settings.minSolutions} labelled solutions (each with at least ${this.settings.minVotes} votes); there are ${labelled}`,
          watermark: previousWatermark,
        });
      }
      const { job, watermark } = await readTrainingJob(this.repos, { seed: id, minVotes: this.settings.minVotes, epochs: this.settings.epochs });
      let computed: ComputedCritic;
      try {
        computed = await this.computer.compute(job);
      } catch (error) {
        return finish('failed', { reason: (error as Error).message, watermark });
      }
      const current = await critics.latest();
      const auc = computed.metrics.auc;
      if (!Number.isFinite(auc)) {
        return finish('rejected', { reason: 'every labelled solution is in one class (all natural or all not): the AUC is undefined, and a critic cannot learn a boundary', computed, watermark });
      }
      const worse = current ? worseThanCurrent(current, computed) : null;
      if (worse !== null) return finish('rejected', { reason: worse, computed, watermark });
      const stored = await storeCritic(this.repos, computed, { now: this.now(), watermark });
      return finish('accepted', { reason: null, criticId: stored.id, computed, watermark });
    } catch (error) {
      this.logger?.error({ err: error }, 'critic retraining failed');
      return finish('failed', { reason: (error as Error).message, watermark: previousWatermark });
    }
  }
}

/**
 * Why a computed critic must not replace `current`, or null. On the labelled
 * solutions `current` never learned from, when the training compared them
 * there (and `current` is still the critic it compared with); else on the
 * two critics' own 5-fold AUCs.
 */
function worseThanCurrent(current: CriticRow, computed: ComputedCritic): string | null {
  const { comparison } = computed;
  if (comparison !== null && comparison.incumbentId === current.id) {
    if (comparison.auc >= comparison.incumbentAuc - CRITIC_AUC_TOLERANCE) return null;
    return (
      `on the ${comparison.solutions} labelled solutions critic ${current.id} never learned from, its out-of-fold AUC ${comparison.auc.toFixed(3)} ` +
      `is worse than critic ${current.id}'s ${comparison.incumbentAuc.toFixed(3)} by more than ${CRITIC_AUC_TOLERANCE}`
    );
  }
  const currentAuc = (JSON.parse(current.metrics) as { auc: number | null }).auc;
  const auc = computed.metrics.auc;
  if (currentAuc === null || !Number.isFinite(currentAuc) || auc >= currentAuc - CRITIC_AUC_TOLERANCE) return null;
  return `its AUC ${auc.toFixed(3)} is worse than critic ${current.id}'s ${currentAuc.toFixed(3)} by more than ${CRITIC_AUC_TOLERANCE}`;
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
