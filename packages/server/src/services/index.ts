import type { Logger } from 'pino';
import { GroupCommit } from '../db/group-commit.js';
import type { Repositories } from '../repositories/index.js';
import { AdminService } from './admin.js';
import type { AssignmentPolicyId } from './assignment.js';
import { LeaderboardService } from './leaderboards.js';
import { ReliabilityService } from './reliability.js';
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
}

export interface Services {
  raters: RaterService;
  solutions: SolutionService;
  tasks: TaskService;
  ratings: RatingService;
  stats: StatsService;
  exports: ExportService;
  critics: CriticService;
  reliability: ReliabilityService;
  admin: AdminService;
  leaderboards: LeaderboardService;
  /** The group commit the rating loop's writes share. */
  writes: GroupCommit;
}

export function createServices(repos: Repositories, resim: Resimulator, settings: ServiceSettings, now: () => number, logger?: Logger): Services {
  const leaderboards = new LeaderboardService(repos, now);
  const raters = new RaterService(repos, now, settings.simulation, () => leaderboards.invalidate());
  // The rating loop's writes (task leases and votes) share commits.
  const writes = new GroupCommit(repos.db);
  const reliability = new ReliabilityService(repos, { threshold: settings.reliabilityThreshold, refitMs: settings.refitSeconds * 1000 }, logger);
  return {
    raters,
    solutions: new SolutionService(repos, resim, now, settings.glitchThreshold),
    tasks: new TaskService(
      repos,
      { targetVotes: settings.targetVotes, leaseMs: settings.leaseSeconds * 1000, assignment: settings.assignment, goldRate: settings.goldRate },
      now,
      writes,
    ),
    ratings: new RatingService(repos, now, writes, settings.simulation, () => reliability.markStale()),
    stats: new StatsService(repos, settings.targetVotes, now, settings.simulation),
    exports: new ExportService(repos),
    critics: new CriticService(repos),
    reliability,
    admin: new AdminService(repos, reliability, now, logger, () => raters.refreshBans()),
    leaderboards,
    writes,
  };
}
