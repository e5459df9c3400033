import type { Repositories } from '../repositories/index.js';
import type { AssignmentPolicyId } from './assignment.js';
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
}

export interface Services {
  raters: RaterService;
  solutions: SolutionService;
  tasks: TaskService;
  ratings: RatingService;
  stats: StatsService;
  exports: ExportService;
  critics: CriticService;
}

export function createServices(repos: Repositories, resim: Resimulator, settings: ServiceSettings, now: () => number): Services {
  return {
    raters: new RaterService(repos, now, settings.simulation),
    solutions: new SolutionService(repos, resim, now),
    tasks: new TaskService(repos, { targetVotes: settings.targetVotes, leaseMs: settings.leaseSeconds * 1000, assignment: settings.assignment }, now),
    ratings: new RatingService(repos, now, settings.simulation),
    stats: new StatsService(repos, settings.targetVotes, now, settings.simulation),
    exports: new ExportService(repos),
    critics: new CriticService(repos),
  };
}
