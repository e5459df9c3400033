import type { Logger } from 'pino';
import { GroupCommit, type GroupCommitStats } from '../db/group-commit.js';
import { PgRatingLoop } from '../repositories/pg/rating-loop.js';
import { PgStore } from '../repositories/pg/store.js';
import { SqliteStore } from '../repositories/sqlite-store.js';
import type { Store } from '../repositories/store.js';
import { AdminService } from './admin.js';
import { AnimationExportService } from './animation-export.js';
import { PosterService } from './poster.js';
import type { AssignmentPolicyId } from './assignment.js';
import { LeaderboardService } from './leaderboards.js';
import { ReliabilityService } from './reliability.js';
import type { CriticComputer } from '../critic/thread-trainer.js';
import { CriticRetrainer, type CriticRetrainSettings } from './critic-retrainer.js';
import { CriticService } from './critics.js';
import { ExportService } from './export.js';
import { RaterService } from './raters.js';
import { RatingService, type VoteResult } from './ratings.js';
import { SolutionService, type Resimulator } from './solutions.js';
import { StatsService } from './stats.js';
import { TaskService, type Task } from './tasks.js';

export interface ServiceSettings {
  targetVotes: number;
  leaseSeconds: number;
  assignment: AssignmentPolicyId;
  /** Only simulated raters (and so votes) on this server. */
  simulation: boolean;
  /** Share of tasks that are gold checks (0..1). */
  goldRate: number;
  /** Glitch flags that take a solution out of the gallery's default views. */
  glitchThreshold: number;
  /** Gold accuracy or reliability below which a rater is down-weighted. */
  reliabilityThreshold: number;
  /** Background refit period of the weighted estimates, in seconds (0: on demand only). */
  refitSeconds: number;
  /** When and how the critic retrains by itself. */
  criticRetrain: CriticRetrainSettings;
}

/**
 * Leases a task, or undefined when nothing is left for the rater: one
 * transaction. Plain: the rater's oldest open task, or a new one. `ahead`:
 * the task after it, the rater's second open task on another solution,
 * created when there is none (a rater holds at most two open tasks), so a
 * client can fetch the next clip while the current one is answered.
 */
export interface TaskAssigner {
  assign(raterId: string, ahead?: boolean): Promise<Task | undefined>;
  /**
   * Hands an unrated task back (the rater left): its lease slot is free at
   * once instead of at expiry. 404 unknown, 403 another rater's, 409
   * task_used once rated; released or expired already: nothing to do.
   */
  release(raterId: string, taskId: number): Promise<void>;
}

/** Records a vote with its counters: one transaction. */
export interface VoteRecorder {
  vote(raterId: string, taskId: number, value: 0 | 1, glitch?: boolean): Promise<VoteResult>;
}

/** The rating loop's writes: whether any is still under way, and how many commits they took. */
export interface LoopWrites {
  idle(): Promise<void>;
  readonly stats: GroupCommitStats;
}

export interface Services {
  /** The storage both engines implement. */
  store: Store;
  raters: RaterService;
  solutions: SolutionService;
  tasks: TaskAssigner;
  ratings: VoteRecorder;
  stats: StatsService;
  exports: ExportService;
  critics: CriticService;
  animations: AnimationExportService;
  posters: PosterService;
  criticRetrainer: CriticRetrainer;
  reliability: ReliabilityService;
  admin: AdminService;
  leaderboards: LeaderboardService;
  /** The rating loop's writes (SQLite: the group commit they share). */
  writes: LoopWrites;
  /** Starts the background work (refit, ban refresh, critic retraining); resolves as ready() does. */
  start(): Promise<void>;
  /** Resolves once start() has read what it reads at start (bans, abandoned trainings). */
  ready(): Promise<void>;
  /** The server's clock (ms since the epoch). */
  now: () => number;
}

/** The PostgreSQL rating loop: each lease and vote its own transaction with row locks (repositories/pg/rating-loop.ts). */
function pgLoop(store: Store, settings: ServiceSettings, now: () => number, onVote: () => void): { tasks: TaskAssigner; ratings: VoteRecorder; writes: LoopWrites } {
  if (!(store instanceof PgStore)) throw new Error(`no rating loop for the ${store.engine} engine`);
  const loop = new PgRatingLoop(
    store.pool,
    { targetVotes: settings.targetVotes, leaseMs: settings.leaseSeconds * 1000, assignment: settings.assignment, goldRate: settings.goldRate, simulation: settings.simulation },
    now,
    onVote,
  );
  return { tasks: loop, ratings: loop, writes: loop };
}

/** The SQLite rating loop: the synchronous repositories, every lease and vote a unit of one group commit. */
function sqliteLoop(store: SqliteStore, settings: ServiceSettings, now: () => number, onVote: () => void): { tasks: TaskAssigner; ratings: VoteRecorder; writes: LoopWrites } {
  // The rating loop's writes (task leases and votes) share commits.
  const writes = new GroupCommit(store.db);
  return {
    tasks: new TaskService(
      store.repos,
      { targetVotes: settings.targetVotes, leaseMs: settings.leaseSeconds * 1000, assignment: settings.assignment, goldRate: settings.goldRate },
      now,
      writes,
    ),
    ratings: new RatingService(store.repos, now, writes, settings.simulation, onVote),
    writes,
  };
}

export function createServices(
  repos: Store,
  resim: Resimulator,
  criticComputer: CriticComputer,
  settings: ServiceSettings,
  now: () => number,
  logger?: Logger,
): Services {
  const leaderboards = new LeaderboardService(repos, now);
  const raters = new RaterService(repos, now, settings.simulation, () => leaderboards.invalidate());
  const reliability = new ReliabilityService(repos, { threshold: settings.reliabilityThreshold, refitMs: settings.refitSeconds * 1000 }, logger);
  const criticRetrainer = new CriticRetrainer(repos, criticComputer, settings.criticRetrain, now, logger);
  const solutions = new SolutionService(repos, resim, now, settings.glitchThreshold);
  let started: Promise<void> | undefined;
  const onVote = () => criticRetrainer.noteVotes(1);
  const loop = repos instanceof SqliteStore ? sqliteLoop(repos, settings, now, onVote) : pgLoop(repos, settings, now, onVote);
  return {
    store: repos,
    raters,
    solutions,
    animations: new AnimationExportService(solutions),
    posters: new PosterService(solutions),
    tasks: loop.tasks,
    ratings: loop.ratings,
    stats: new StatsService(repos, settings.targetVotes, now, settings.simulation),
    exports: new ExportService(repos),
    critics: new CriticService(repos, () => waitingFor(criticRetrainer)),
    criticRetrainer,
    reliability,
    admin: new AdminService(repos, reliability, now, logger, () => raters.refreshBans()),
    leaderboards,
    writes: loop.writes,
    start: () => {
      reliability.start();
      raters.start();
      started ??= Promise.all([raters.ready(), criticRetrainer.start()]).then(() => undefined);
      return started;
    },
    ready: () => started ?? Promise.reject(new Error('services.ready() before services.start()')),
    now,
  };
}

/** What the first critic waits for, in words. */
async function waitingFor(retrainer: CriticRetrainer): Promise<string> {
  const { retrain } = await retrainer.status();
  const solutions = retrain.solutionsNeeded > 0 ? `${retrain.solutionsNeeded} more solutions need ${retrain.minVotes} votes each` : 'enough solutions are labelled';
  if (!retrain.enabled) return `${solutions}; automatic retraining is off (CROWDANIM_CRITIC_RETRAIN_RATINGS=0): POST /api/admin/critic/retrain or pnpm crowd:admin retrain`;
  if (retrain.running) return 'the first one is training now';
  return `${solutions}, and it trains by itself after ${retrain.ratingsNeeded} more ratings`;
}
