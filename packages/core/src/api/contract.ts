/**
 * The HTTP API's JSON shapes (packages/server/README.md, "HTTP API"), shared by the
 * server that produces them and the clients (browser, batch tool) that read
 * them. Types only: nothing here runs.
 */

/** The crowd's verdict on a solution. */
export interface Aggregate {
  /** Mean vote in [0, 1]; null before the first vote. */
  average: number | null;
  votes: number;
  /** average >= 0.5; null before the first vote (no class yet). */
  good: boolean | null;
}

/** POST /api/raters (201). */
export interface NewRater {
  raterId: string;
  token: string;
}

/** An item of GET /api/solutions. */
export interface SolutionSummary extends Aggregate {
  id: number;
  skeleton: string;
  /** Layer sizes, e.g. "21:30:30:30:4". */
  network: string;
  fitness: number;
  /** 95% Wilson lower bound of the average: the rating sort's key. */
  score: number;
  /**
   * Reliability-weighted probability that the solution is good (a
   * Dawid–Skene fit over every vote, refreshed in the background); null
   * before the first fit that saw a vote on it.
   */
  weighted: number | null;
  /** Raters who flagged the motion as a physics glitch. */
  glitchFlags: number;
  /** Flagged by at least the server's threshold of raters: out of the gallery's default views. */
  flagged: boolean;
  createdAt: string;
}

/** GET /api/solutions. */
export interface SolutionList {
  items: SolutionSummary[];
  nextCursor: string | null;
}

/** GET /api/solutions/:id. */
export interface SolutionDetail extends SolutionSummary {
  config: unknown;
  terms: Record<string, number>;
  source: string;
  generation: number | null;
  parentId: number | null;
  children: number[];
  /** Hidden by an admin (out of the gallery and the rating queue). */
  hidden: boolean;
  /** The newest critic's prediction for its motion; null before any critic. */
  critic: SolutionCriticScore | null;
}

/** A gold check's known class. */
export type GoldLabel = 'good' | 'poor';

/** POST /api/tasks/:taskId/rating body. */
export interface VoteBody {
  value: 0 | 1;
  /** Flags the motion as exploiting the physics (flying, jittering through the ground). */
  glitch?: boolean;
}

/** GET /api/raters/me: a rater's own page. */
export interface RaterProfile {
  raterId: string;
  displayName: string | null;
  createdAt: string;
  simulated: boolean;
  banned: boolean;
  /** Votes that count in averages (gold checks not included). */
  votes: number;
  goldVotes: number;
  /** Share of gold checks answered with the known class; null before the first. */
  goldAccuracy: number | null;
  /** Balanced accuracy from the last reliability fit; null before one. */
  reliability: number | null;
  /** The last fit down-weighted this rater's votes (low gold accuracy or reliability, or banned). */
  downWeighted: boolean;
  glitchFlags: number;
  /** Consecutive UTC days with a vote: the run ending today or yesterday, and the longest. */
  streak: { current: number; best: number };
  /** Counted votes on solutions with at least 2 other votes, and how many side with those others' class. */
  agreement: { compared: number; agreed: number; rate: number | null };
  /** Solutions this rater published. */
  published: number;
}

/** PATCH /api/raters/me body. */
export interface RaterUpdate {
  /** 2-32 letters, digits, spaces, . _ -; null removes it (and the rater from named leaderboard rows). */
  displayName: string | null;
}

export interface LeaderboardName {
  rank: number;
  /** The display name, or "anonymous <tag>". */
  name: string;
  anonymous: boolean;
  /** The row of the rater who asked (with a token). */
  you: boolean;
}

/** GET /api/leaderboards. */
export interface Leaderboards {
  contributors: (LeaderboardName & { solutions: number; rated: number; good: number; bestScore: number })[];
  raters: (LeaderboardName & { usefulVotes: number; votes: number })[];
}

/** An admin action, as GET /api/admin/log lists them. */
export interface AdminLogEntry {
  id: number;
  at: string;
  via: 'api' | 'cli';
  action: string;
  target: string;
  detail: Record<string, unknown>;
}

/** POST /api/solutions body. */
export interface UploadBody {
  config: unknown;
  /** Base64 of the little-endian float32 genome. */
  genome: string;
  fitness: number;
  parentId?: number;
  generation?: number;
  source?: 'browser' | 'batch' | 'api';
}

/** POST /api/solutions (201). */
export interface UploadResult {
  id: number;
  fitness: number;
  terms: Record<string, number>;
}

/** POST /api/tasks (201). */
export interface TaskAssignment {
  taskId: number;
  solutionId: number;
  /** ISO 8601. */
  expiresAt: string;
}

/** POST /api/tasks/:taskId/rating (201). */
export interface VoteResult extends Aggregate {
  solutionId: number;
}

/** The contract's error body. */
export interface ErrorBody {
  error: { code: string; message: string };
}

/** A critic's held-out metrics (core's CriticMetrics). */
export interface CriticMetricsReport {
  /** 5-fold out-of-fold ROC AUC against the crowd's classes (null when one class is missing). */
  auc: number | null;
  accuracy: number;
  trainSamples: number;
  heldOutSamples: number;
  folds: number;
}

/**
 * GET /api/critic (the newest) and GET /api/critic/:id: a trained
 * naturalness critic. `model` is core's CriticModel, what a config's
 * `fitness.critic` takes; its `id` is "critic-<id>".
 */
export interface CriticReport {
  id: number;
  /** ISO 8601. */
  createdAt: string;
  /** Votes behind the labelled solutions it learned from. */
  ratings: number;
  /** Labelled solutions it learned from. */
  solutions: number;
  metrics: CriticMetricsReport;
  model: unknown;
}

/** One retraining attempt, kept whether or not it replaced the critic. */
export interface CriticTraining {
  id: number;
  /** `ratings`: the new-ratings threshold; `admin`: POST /api/admin/critic/retrain or pnpm crowd:admin retrain. */
  trigger: 'ratings' | 'admin';
  /** ISO 8601. */
  startedAt: string;
  finishedAt: string | null;
  /** running; accepted (the new newest critic); rejected (worse AUC, or too few labelled solutions); failed (an error). */
  outcome: 'running' | 'accepted' | 'rejected' | 'failed';
  /** Why it was rejected or failed; null when accepted. */
  reason: string | null;
  /** The critic it stored (accepted only). */
  criticId: number | null;
  auc: number | null;
  accuracy: number | null;
  solutions: number;
  ratings: number;
}

/**
 * GET /api/critic/status: the newest critic's summary, what the automatic
 * retraining waits for, and the last attempt. Answers 200 with or without
 * a critic, so that a client can say how many ratings are still needed.
 */
export interface CriticStatus {
  critic: Omit<CriticReport, 'model'> | null;
  retrain: {
    /** false when CROWDANIM_CRITIC_RETRAIN_RATINGS is 0 (admin retraining still works). */
    enabled: boolean;
    /** CROWDANIM_CRITIC_RETRAIN_RATINGS: new ratings since the last critic that start a retraining. */
    everyRatings: number;
    /** CROWDANIM_CRITIC_MIN_SOLUTIONS: labelled solutions a critic needs. */
    minSolutions: number;
    /** CROWDANIM_CRITIC_MIN_VOTES: votes that make a solution labelled. */
    minVotes: number;
    labelledSolutions: number;
    /** Ratings (gold checks not counted) since the newest critic was trained (all of them without one). */
    ratingsSinceLast: number;
    /** Labelled solutions still missing (0 once there are enough). */
    solutionsNeeded: number;
    /** New ratings still missing before the next automatic retraining (0 when due). */
    ratingsNeeded: number;
    /** A retraining is under way. */
    running: boolean;
  };
  lastTraining: CriticTraining | null;
}

/** What the newest critic predicts for a solution (SolutionDetail.critic). */
export interface SolutionCriticScore {
  /** The critic that scored its stored clip (the newest when it was trained or the solution arrived). */
  criticId: number;
  /** Predicted share of "natural" votes in [0, 1]. */
  score: number;
}
