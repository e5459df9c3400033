import type { Store } from '../repositories/store.js';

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
    private readonly repos: Store,
    private readonly targetVotes: number,
    private readonly now: () => number,
    private readonly simulation = false,
  ) {}

  async get(): Promise<Stats> {
    const { solutions, raters, ratings, tasks } = this.repos;
    const [solutionCount, raterCount, ratingCount, complete, openTasks, simulatedRatings] = await Promise.all([
      solutions.count(),
      raters.count(),
      ratings.count(),
      solutions.countComplete(this.targetVotes),
      tasks.countOpen(this.now()),
      ratings.countSimulated(),
    ]);
    return {
      solutions: solutionCount,
      raters: raterCount,
      ratings: ratingCount,
      complete,
      openTasks,
      targetVotes: this.targetVotes,
      simulation: this.simulation,
      simulatedRatings,
    };
  }
}
