import { z } from 'zod';
import { documented } from './documented.js';
import { SOLUTION_SOURCES } from './enums.js';

/**
 * The HTTP API's JSON answers as zod schemas; contract.ts infers their
 * TypeScript types, the server's tests check every answer against them
 * (through the OpenAPI document openapi.ts makes of them), and clients may
 * check what they read (createApiClient's `check`).
 */

const count = z.int().min(0);
const id = z.int().min(1);
/** 0..1. */
const share = z.number().min(0).max(1);
const timestamp = z.iso.datetime({ offset: false });

/** A stored ExperimentConfig: checked in full against core's JSON Schema of it by the document's $ref, opaque here (a client parses it with core's parseExperimentConfig). */
const storedConfig = documented(z.unknown(), { $ref: '#/components/schemas/ExperimentConfig' });

export const healthSchema = z.object({ ok: z.literal(true), version: z.string() });

export const newRaterSchema = z.object({
  raterId: z.uuid(),
  /** The bearer token for this rater, shown once. */
  token: z.string().min(1),
});

/** The crowd's verdict on a solution. */
const aggregateShape = {
  /** Mean vote in [0, 1]; null before the first vote. */
  average: share.nullable(),
  votes: count,
  /** average >= 0.5; null before the first vote (no class yet). */
  good: z.boolean().nullable(),
};
export const aggregateSchema = z.object(aggregateShape);

export const solutionSummarySchema = z
  .object({
    id,
    /** Versioned skeleton id, e.g. walker-v1. */
    skeleton: z.string(),
    /** Layer sizes, e.g. "21:30:30:30:4". */
    network: z.string(),
    fitness: z.number(),
    ...aggregateShape,
    /** 95% Wilson lower bound of the average: the rating sort's key (0 without votes). */
    score: share,
    /** Reliability-weighted probability that the solution is good (a Dawid–Skene fit over every vote, refreshed in the background); null before the first fit that saw a vote on it. */
    weighted: share.nullable(),
    /** Raters who flagged the motion as a physics glitch. */
    glitchFlags: count,
    /** Flagged by at least the server's threshold of raters: out of the gallery's default views. */
    flagged: z.boolean(),
    createdAt: timestamp,
  })
  .meta({ id: 'SolutionSummary' });

export const solutionListSchema = z.object({
  items: z.array(solutionSummarySchema),
  /** The next page's cursor; null on the last page. */
  nextCursor: z.string().nullable(),
});

/** What the newest critic predicts for a solution's stored clip. */
export const solutionCriticScoreSchema = z.object({
  /** The critic that scored it (the newest when it was trained or the solution arrived). */
  criticId: id,
  /** Predicted share of "natural" votes. */
  score: share,
});

export const solutionDetailSchema = solutionSummarySchema
  .extend({
    config: storedConfig,
    terms: z.record(z.string(), z.number()),
    source: z.enum(SOLUTION_SOURCES),
    generation: count.nullable(),
    parentId: id.nullable(),
    /** Ids of the solutions that name this one as parent. */
    children: z.array(id),
    /** Hidden by an admin (out of the gallery and the rating queue). */
    hidden: z.boolean(),
    /** The newest critic's prediction for its motion; null before any critic. */
    critic: solutionCriticScoreSchema.nullable(),
  })
  .meta({ id: 'Solution' });

export const uploadResultSchema = z.object({
  id,
  /** The server's own fitness (equal to the upload's). */
  fitness: z.number(),
  terms: z.record(z.string(), z.number()),
});

export const taskAssignmentSchema = z
  .object({
    taskId: id,
    solutionId: id,
    expiresAt: timestamp,
  })
  .meta({ id: 'Task' });

export const voteResultSchema = z.object({ solutionId: id, ...aggregateShape }).meta({ id: 'VoteResult' });

export const raterProfileSchema = z
  .object({
    raterId: z.uuid(),
    displayName: z.string().nullable(),
    createdAt: timestamp,
    simulated: z.boolean(),
    banned: z.boolean(),
    /** Votes that count in averages (gold checks not included). */
    votes: count,
    goldVotes: count,
    /** Share of gold checks answered with the known class; null before the first. */
    goldAccuracy: share.nullable(),
    /** Balanced accuracy from the last reliability fit; null before one. */
    reliability: share.nullable(),
    /** The last fit down-weighted this rater's votes (low gold accuracy or reliability, or banned). */
    downWeighted: z.boolean(),
    glitchFlags: count,
    /** Consecutive UTC days with a vote: the run ending today or yesterday, and the longest. */
    streak: z.object({ current: count, best: count }),
    /** Counted votes on solutions with at least 2 other votes, and how many side with those others' class. */
    agreement: z.object({ compared: count, agreed: count, rate: share.nullable() }),
    /** Solutions this rater published. */
    published: count,
  })
  .meta({ id: 'RaterProfile' });

const leaderboardNameShape = {
  rank: id,
  /** The display name, or "anonymous <tag>". */
  name: z.string(),
  anonymous: z.boolean(),
  /** The row of the rater whose token came with the request. */
  you: z.boolean(),
};

export const leaderboardsSchema = z
  .object({
    contributors: z.array(
      z.object({
        ...leaderboardNameShape,
        solutions: count,
        rated: count,
        good: count,
        /** Best Wilson lower bound among their solutions. */
        bestScore: share,
      }),
    ),
    raters: z.array(
      z.object({
        ...leaderboardNameShape,
        /** Counted votes that side with the weighted class. */
        usefulVotes: count,
        votes: count,
      }),
    ),
  })
  .meta({ id: 'Leaderboards' });

export const adminLogEntrySchema = z
  .object({
    id,
    at: timestamp,
    via: z.enum(['api', 'cli']),
    action: z.string(),
    target: z.string(),
    detail: z.record(z.string(), z.unknown()),
  })
  .meta({ id: 'AdminLogEntry' });

export const adminLogSchema = z.object({ items: z.array(adminLogEntrySchema) });

/** POST /api/admin/reliability/refit: what the fit saw. */
export const refitSummarySchema = z.object({
  votes: count,
  raters: count,
  solutions: count,
  goldSolutions: count,
  downWeighted: count,
  iterations: count,
  ms: z.number().min(0),
});

export const statsSchema = z
  .object({
    solutions: count,
    raters: count,
    ratings: count,
    /** Solutions with at least targetVotes votes. */
    complete: count,
    openTasks: count,
    targetVotes: count,
    /** A simulated-crowd server (CROWDANIM_SIMULATION): every rater and rating is simulated. */
    simulation: z.boolean(),
    simulatedRatings: count,
  })
  .meta({ id: 'Stats' });

/** A critic's held-out metrics (core's CriticMetrics): k-fold cross-validation, every labelled solution scored by a critic trained without its fold. */
export const criticMetricsSchema = z
  .object({
    /** Out-of-fold ROC AUC against the crowd's classes; null when one class is missing. */
    auc: share.nullable(),
    accuracy: share,
    trainSamples: count,
    heldOutSamples: count,
    folds: count,
  })
  .meta({ id: 'CriticMetrics' });

const criticSummaryShape = {
  id,
  createdAt: timestamp,
  /** Votes behind the labelled solutions it learned from. */
  ratings: count,
  /** Labelled solutions it learned from. */
  solutions: count,
  metrics: criticMetricsSchema,
};

/** GET /api/critic and /api/critic/:id. `model` is core's CriticModel (what a config's fitness.critic takes), named "critic-<id>"; check it with criticModelSchema. */
export const criticReportSchema = z
  .object({ ...criticSummaryShape, model: documented(z.record(z.string(), z.unknown()), { type: 'object', description: "core's CriticModel (an ExperimentConfig's fitness.critic)" }) })
  .meta({ id: 'Critic' });
export const criticSummarySchema = z.object(criticSummaryShape).meta({ id: 'CriticSummary' });

export const CRITIC_TRAINING_TRIGGERS = ['ratings', 'admin'] as const;
export const CRITIC_TRAINING_OUTCOMES = ['running', 'accepted', 'rejected', 'failed'] as const;

/** One retraining attempt, kept whether or not it replaced the critic. */
export const criticTrainingSchema = z
  .object({
    id,
    /** `ratings`: the new-ratings threshold; `admin`: POST /api/admin/critic/retrain or pnpm crowd:admin retrain. */
    trigger: z.enum(CRITIC_TRAINING_TRIGGERS),
    startedAt: timestamp,
    finishedAt: timestamp.nullable(),
    /** running; accepted (the new newest critic); rejected (worse AUC, or too few labelled solutions); failed (an error). */
    outcome: z.enum(CRITIC_TRAINING_OUTCOMES),
    /** Why it was rejected or failed; null when accepted. */
    reason: z.string().nullable(),
    /** The critic it stored (accepted only). */
    criticId: id.nullable(),
    auc: share.nullable(),
    accuracy: share.nullable(),
    solutions: count,
    ratings: count,
  })
  .meta({ id: 'CriticTraining' });

/** GET /api/critic/status: answers 200 with or without a critic, so that a client can say how many ratings are still needed. */
export const criticStatusSchema = z
  .object({
    critic: criticSummarySchema.nullable(),
    retrain: z.object({
      /** false when CROWDANIM_CRITIC_RETRAIN_RATINGS is 0 (admin retraining still works). */
      enabled: z.boolean(),
      /** CROWDANIM_CRITIC_RETRAIN_RATINGS: new ratings since the last critic that start a retraining. */
      everyRatings: count,
      /** CROWDANIM_CRITIC_MIN_SOLUTIONS: labelled solutions a critic needs. */
      minSolutions: count,
      /** CROWDANIM_CRITIC_MIN_VOTES: votes that make a solution labelled. */
      minVotes: count,
      labelledSolutions: count,
      /** Ratings (gold checks not counted) since the newest critic was trained (all of them without one). */
      ratingsSinceLast: count,
      /** Labelled solutions still missing (0 once there are enough). */
      solutionsNeeded: count,
      /** New ratings still missing before the next automatic retraining (0 when due). */
      ratingsNeeded: count,
      /** A retraining is under way. */
      running: z.boolean(),
    }),
    lastTraining: criticTrainingSchema.nullable(),
  })
  .meta({ id: 'CriticStatus' });

/** A row of GET /api/export/solutions (JSON; CSV has the same columns, `terms` as JSON text). */
export const exportedSolutionSchema = solutionSummarySchema.omit({ flagged: true }).extend({
  hidden: z.boolean(),
  source: z.enum(SOLUTION_SOURCES),
  generation: count.nullable(),
  parentId: id.nullable(),
  terms: z.record(z.string(), z.number()),
});

/** A row of GET /api/export/votes: the rater as a pseudonym that cannot be looked up. */
export const exportedVoteSchema = z.object({
  id,
  rater: z.string(),
  solutionId: id,
  value: z.union([z.literal(0), z.literal(1)]),
  createdAt: timestamp,
  simulated: z.boolean(),
  glitch: z.boolean(),
});
