import type { Logger } from 'pino';
import { GroupCommit } from '../db/group-commit.js';
import type { Repositories } from '../repositories/index.js';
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
import { RatingService } from './ratings.js';
import { SolutionService, type Resimulator } from './solutions.js';
import { StatsService } from './stats.js';
import { TaskService } from './tasks.js';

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

export interface Services {
  raters: RaterService;
  solutions: SolutionService;
  tasks: TaskService;
  ratings: RatingService;
  stats: StatsService;
  exports: ExportService;
  critics: CriticService;
  animations: AnimationExportService;
  posters: PosterService;
  criticRetrainer: CriticRetrainer;
  reliability: ReliabilityService;
  admin: AdminService;
  leaderboards: LeaderboardService;
  /** The group commit the rating loop's writes share. */
  writes: GroupCommit;
}

export function createServices(
  repos: Repositories,
  resim: Resimulator,
  criticComputer: CriticComputer,
  settings: ServiceSettings,
  now: () => number,
  logger?: Logger,
): Services {
  const leaderboards = new LeaderboardService(repos, now);
  const raters = new RaterService(repos, now, settings.simulation, () => leaderboards.invalidate());
  // The rating loop's writes (task leases and votes) share commits.
  const writes = new GroupCommit(repos.db);
  const reliability = new ReliabilityService(repos, { threshold: settings.reliabilityThreshold, refitMs: settings.refitSeconds * 1000 }, logger);
  const criticRetrainer = new CriticRetrainer(repos, criticComputer, settings.criticRetrain, now, logger);
  const solutions = new SolutionService(repos, resim, now, settings.glitchThreshold);
  return {
    raters,
    solutions,
    animations: new AnimationExportService(solutions),
    posters: new PosterService(solutions),
    tasks: new TaskService(
      repos,
      { targetVotes: settings.targetVotes, leaseMs: settings.leaseSeconds * 1000, assignment: settings.assignment, goldRate: settings.goldRate },
      now,
      writes,
    ),
    ratings: new RatingService(repos, now, writes, settings.simulation, () => {
      reliability.markStale();
      criticRetrainer.noteVotes(1);
    }),
    stats: new StatsService(repos, settings.targetVotes, now, settings.simulation),
    exports: new ExportService(repos),
    critics: new CriticService(repos, () => waitingFor(criticRetrainer)),
    criticRetrainer,
    reliability,
    admin: new AdminService(repos, reliability, now, logger, () => raters.refreshBans()),
    leaderboards,
    writes,
  };
}

/** What the first critic waits for, in words. */
function waitingFor(retrainer: CriticRetrainer): string {
  const { retrain } = retrainer.status();
  const solutions = retrain.solutionsNeeded > 0 ? `${retrain.solutionsNeeded} more solutions need ${retrain.minVotes} votes each` : 'enough solutions are labelled';
  if (!retrain.enabled) return `${solutions}; automatic retraining is off (CROWDANIM_CRITIC_RETRAIN_RATINGS=0): POST /api/admin/critic/retrain or pnpm crowd:admin retrain`;
  if (retrain.running) return 'the first one is training now';
  return `${solutions}, and it trains by itself after ${retrain.ratingsNeeded} more ratings`;
}
