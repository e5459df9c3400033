import type { Db } from '../db/open.js';
import { AdminLogRepository } from './admin-log.js';
import { CriticsRepository } from './critics.js';
import { MetaRepository } from './meta.js';
import { PairVotesRepository } from './pair-votes.js';
import { RatersRepository } from './raters.js';
import { RatingsRepository } from './ratings.js';
import { SolutionsRepository } from './solutions.js';
import { TasksRepository } from './tasks.js';

export interface Repositories {
  db: Db;
  meta: MetaRepository;
  raters: RatersRepository;
  solutions: SolutionsRepository;
  tasks: TasksRepository;
  ratings: RatingsRepository;
  critics: CriticsRepository;
  adminLog: AdminLogRepository;
  pairVotes: PairVotesRepository;
}

export function createRepositories(db: Db): Repositories {
  return {
    db,
    meta: new MetaRepository(db),
    raters: new RatersRepository(db),
    solutions: new SolutionsRepository(db),
    tasks: new TasksRepository(db),
    ratings: new RatingsRepository(db),
    critics: new CriticsRepository(db),
    adminLog: new AdminLogRepository(db),
    pairVotes: new PairVotesRepository(db),
  };
}
