import type { Repositories } from '../repositories/index.js';

export interface Stats {
  solutions: number;
  raters: number;
  ratings: number;
  /** Solutions with at least targetVotes votes. */
  complete: number;
  /** Leases not yet used or expired. */
  openTasks: number;
  targetVotes: number;
  /** True on a simulated-crowd server (CROWDANIM_SIMULATION): every rater and rating here is simulated. */
  simulation: boolean;
  /** Ratings marked simulated. */
  simulatedRatings: number;
}

export class StatsService {
  constructor(
    private readonly repos: Repositories,
    private readonly targetVotes: number,
    private readonly now: () => number,
    private readonly simulation = false,
  ) {}

  get(): Stats {
    const { solutions, raters, ratings, tasks } = this.repos;
    return {
      solutions: solutions.count(),
      raters: raters.count(),
      ratings: ratings.count(),
      complete: solutions.countComplete(this.targetVotes),
      openTasks: tasks.countOpen(this.now()),
      targetVotes: this.targetVotes,
      simulation: this.simulation,
      simulatedRatings: ratings.countSimulated(),
    };
  }
}
