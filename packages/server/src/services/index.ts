import type { Logger } from 'pino';
import type { Store } from '../repositories/store.js';
import { AdminService } from './admin.js';
import { AnimationExportService } from './animation-export.js';
import { PosterService } from './poster.js';
import { LeaderboardService } from './leaderboards.js';
import { ComparisonService } from './comparisons.js';
import { ReliabilityService } from './reliability.js';
import type { CriticComputer } from '../critic/thread-trainer.js';
import { CriticRetrainer, type CriticRetrainSettings } from './critic-retrainer.js';
import { CriticService } from './critics.js';
import { ExportService } from './export.js';
import { RaterService } from './raters.js';
import { SolutionService, type Resimulator } from './solutions.js';
import { StatsService } from './stats.js';
import { createRatingLoop, type AssignmentPolicyId, type LoopWrites, type TaskAssigner, type VoteRecorder } from './rating-loop/index.js';

export type { LoopWrites, TaskAssigner, VoteRecorder };

export interface ServiceSettings {
  targetVotes: number;
  leaseSeconds: number;
  assignment: AssignmentPolicyId;
  /** Only simulated raters (and so votes) on this server. */
  simulation: boolean;
  /** Share of tasks that are gold checks (0..1). */
  goldRate: number;
  /** Share of new tasks that are pairs, for clients that can show them (0..1). */
  pairShare: number;
  /** Glitch flags that take a solution out of the gallery's default views. */
  glitchThreshold: number;
  /** Gold accuracy or reliability below which a rater is down-weighted. */
  reliabilityThreshold: number;
  /** Background refit period of the weighted estimates, in seconds (0: on demand only). */
  refitSeconds: number;
  /** When and how the critic retrains by itself. */
  criticRetrain: CriticRetrainSettings;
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
  /** The Bradley–Terry scores from pair votes. */
  comparisons: ComparisonService;
  admin: AdminService;
  leaderboards: LeaderboardService;
  /** The rating loop's writes (services/rating-loop/; SQLite: the group commit they share). */
  writes: LoopWrites;
  /** Starts the background work (refit, ban refresh, critic retraining); resolves as ready() does. */
  start(): Promise<void>;
  /** Resolves once start() has read what it reads at start (bans, abandoned trainings). */
  ready(): Promise<void>;
  /** The server's clock (ms since the epoch). */
  now: () => number;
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
  // Comparison scores are cheap to fit and a rater expects to see a pair vote count soon: every 2 s at most, off with the reliability fit's 0.
  const comparisons = new ComparisonService(repos, { refitMs: settings.refitSeconds > 0 ? Math.min(settings.refitSeconds * 1000, 2000) : 0 }, logger);
  const criticRetrainer = new CriticRetrainer(repos, criticComputer, settings.criticRetrain, now, logger);
  const solutions = new SolutionService(repos, resim, now, settings.glitchThreshold);
  let started: Promise<void> | undefined;
  const onVote = () => criticRetrainer.noteVotes(1);
  const loop = createRatingLoop(
    repos,
    { targetVotes: settings.targetVotes, leaseMs: settings.leaseSeconds * 1000, assignment: settings.assignment, goldRate: settings.goldRate, simulation: settings.simulation, pairShare: settings.pairShare },
    now,
    onVote,
  );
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
    comparisons,
    admin: new AdminService(repos, reliability, now, logger, () => raters.refreshBans()),
    leaderboards,
    writes: loop.writes,
    start: () => {
      reliability.start();
      comparisons.start();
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
