/**
 * The storage interface the services use, the same for both engines
 * (SQLite: src/repositories/sqlite-store.ts over the synchronous prepared
 * statements of this folder; PostgreSQL: src/repositories/pg/). Every method
 * is one atomic operation: a single statement, or one transaction in either
 * engine. Reads and writes that must happen together (an admin action and
 * its log entry, a fit's results, a critic with its views of every
 * solution) are one method here rather than a transaction the caller opens,
 * so that no transaction is ever held open across an await on SQLite's one
 * connection. The rating loop's operations (lease, release and vote) are
 * not here: they are the rating loop's own, one file per engine
 * (services/rating-loop/).
 */
import type { AdminLogRepository, AdminVia } from './admin-log.js';
import type { CriticsRepository } from './critics.js';
import type { MetaRepository } from './meta.js';
import type { RatersRepository } from './raters.js';
import type { FitVote, RatingsRepository } from './ratings.js';
import type { GoldPairAnswer, PairVotesRepository } from './pair-votes.js';
import type { NewSolutionRow, SolutionsRepository } from './solutions.js';
import type { TasksRepository } from './tasks.js';

/** The same methods, answering with promises. */
export type Async<T> = { [K in keyof T]: T[K] extends (...args: infer A) => infer R ? (...args: A) => Promise<R> : never };

export type MetaStore = Async<Pick<MetaRepository, 'get' | 'set' | 'getOrInsert'>>;
export type RatersStore = Async<
  Pick<RatersRepository, 'insert' | 'idByTokenHash' | 'count' | 'get' | 'isBanned' | 'setDisplayName' | 'bannedIds' | 'topRaters' | 'topContributors' | 'published'>
>;
export type SolutionsStore = Async<Pick<SolutionsRepository, 'insert' | 'exists' | 'get' | 'clip' | 'genome' | 'children' | 'list' | 'count' | 'countComplete' | 'exportChunk'>>;
export type RatingsStore = Async<Pick<RatingsRepository, 'count' | 'countSimulated' | 'exportChunk' | 'countsForRater' | 'daysForRater'>>;
export type TasksStore = Async<Pick<TasksRepository, 'countOpen'>>;
export type PairVotesStore = Async<Pick<PairVotesRepository, 'exportChunk' | 'allForFit' | 'watermark' | 'count' | 'storeScores' | 'goldAnswers' | 'goldCountsForRater'>>;
export type CriticsStore = Async<
  Pick<
    CriticsRepository,
    | 'latest'
    | 'byId'
    | 'latestTfjs'
    | 'labelledCount'
    | 'ratingsAfter'
    | 'ratingWatermark'
    | 'labelledAt'
    | 'rated'
    | 'pairVotes'
    | 'pairWatermark'
    | 'pairVotesAfter'
    | 'all'
    | 'latestTraining'
    | 'training'
    | 'startTraining'
    | 'finishTraining'
    | 'abandonRunning'
  >
>;
export type AdminLogStore = Async<Pick<AdminLogRepository, 'insert' | 'recent'>>;

/** What an admin action changes (with its admin_log entry, in one transaction). */
export type AdminChange =
  | { kind: 'gold'; solutionId: number; gold: 0 | 1 | null }
  | { kind: 'hidden'; solutionId: number; hidden: boolean }
  | { kind: 'ban'; raterId: string; banned: boolean };

export interface AdminLogEntryInput {
  at: number;
  via: AdminVia;
  action: string;
  target: string;
  detail: Record<string, unknown>;
}

/** Every vote, the gold classes and the banned raters, read in one snapshot. */
export interface FitSnapshot {
  votes: FitVote[];
  /** Answers to gold pairs: they count in the raters' gold accuracy. */
  goldPairAnswers: GoldPairAnswer[];
  goldLabels: Map<number, 0 | 1>;
  bannedIds: Set<string>;
}

/** A reliability fit's results: weighted estimates per solution, reliability per rater. */
export interface FitResult {
  /** No votes at all: every estimate and reliability is cleared first. */
  clear: boolean;
  weighted: [solutionId: number, weighted: number | null][];
  raters: [raterId: string, reliability: number, downWeighted: boolean][];
}

/** A critic to store as the newest, with its view of every solution. */
export interface NewCritic {
  createdAt: number;
  ratings: number;
  solutions: number;
  auc: number | null;
  accuracy: number;
  metrics: string;
  tfjsWeights: Uint8Array;
  ratingWatermark: number;
  /** The newest pair vote's id when its samples were read (0 when not given). */
  pairWatermark?: number | undefined;
  /** Its model JSON and tfjs model.json once its id is known (it is named by it). */
  named: (id: number) => { model: string; tfjsModel: string };
  /** [solution id, score, margin]. */
  views: [number, number, number][];
}

export type Engine = 'sqlite' | 'postgres';

export interface Store {
  readonly engine: Engine;
  readonly meta: MetaStore;
  readonly raters: RatersStore;
  readonly solutions: SolutionsStore;
  readonly ratings: RatingsStore;
  readonly tasks: TasksStore;
  readonly critics: CriticsStore;
  readonly adminLog: AdminLogStore;
  readonly pairVotes: PairVotesStore;

  /** Applies an admin change and writes its log entry (one transaction); returns the entry's id. 404 for an unknown target. */
  adminAct(change: AdminChange, entry: AdminLogEntryInput): Promise<number>;
  fitSnapshot(): Promise<FitSnapshot>;
  storeFit(result: FitResult): Promise<void>;
  /** Stores the demo set's solutions (with gold classes) and its marker, unless the marker exists; returns how many were stored. */
  storeDemo(rows: { row: NewSolutionRow; gold: 0 | 1 | undefined }[], marker: { key: string; value: string }): Promise<number>;
  /** Stores a critic as the newest and its view of every solution (one transaction); returns its id. */
  storeCritic(critic: NewCritic): Promise<number>;
  /**
   * Runs `work` unless another instance on the same database runs the job
   * `name` now (PostgreSQL: a session advisory lock; SQLite: one process per
   * database file, so only this process's own runs are excluded). Resolves
   * with undefined when it did not run.
   */
  exclusive<T>(name: string, work: () => Promise<T>): Promise<T | undefined>;
  /** A round trip to the database (GET /api/health). */
  ping(): Promise<void>;
  /** True until close(). */
  readonly open: boolean;
  close(): Promise<void>;
}
