import { z } from 'zod';
import { documented } from './documented.js';
import { NO_CYCLE_REASONS, SOLUTION_SOURCES } from './enums.js';
import { CURSOR_PATTERN } from './requests.js';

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
  token: z.string().min(1).describe('The bearer token for this rater, shown once.'),
});

/** The crowd's verdict on a solution. */
const aggregateShape = {
  average: share.nullable().describe('Mean vote in [0, 1]; null before the first vote.'),
  votes: count,
  good: z.boolean().nullable().describe('average >= 0.5; null before the first vote (no class yet).'),
};
export const aggregateSchema = z.object(aggregateShape);

/**
 * A solution's Bradley–Terry score from the pair votes on its skeleton:
 * P(A looks more natural than B) = σ(score(A) − score(B)), a MAP fit with a
 * standard-normal-like prior (variance 4) so that an unbeaten solution has a
 * finite score; `sd` is its Laplace standard error. Refreshed in the
 * background after pair votes, like `weighted`.
 */
export const comparisonScoreSchema = z
  .object({
    score: z.number().describe('Log-odds scale, 0 = the skeleton\'s average; the comparison sort\'s key.'),
    sd: z.number().min(0).describe('Its standard error (large with few comparisons).'),
    wins: count,
    losses: count,
    ties: count.describe('"Can\'t tell" answers: half a win and half a loss in the score.'),
  })
  .meta({ id: 'ComparisonScore' });

export const solutionSummarySchema = z
  .object({
    id,
    skeleton: z.string().describe('Versioned skeleton id, e.g. walker-v1.'),
    character: z.string().describe("The character's name: its config's own skeleton's description, else the built-in skeleton's description, else the skeleton id."),
    network: z.string().describe('Layer sizes, e.g. "21:30:30:30:4".'),
    fitness: z.number(),
    ...aggregateShape,
    score: share.describe('95% Wilson lower bound of the average: the rating sort\'s key (0 without votes).'),
    weighted: share.nullable().describe('Reliability-weighted probability that the solution is good (a Dawid–Skene fit over every vote, refreshed in the background); null before the first fit that saw a vote on it.'),
    glitchFlags: count.describe('Raters who flagged the motion as a physics glitch.'),
    flagged: z.boolean().describe('Flagged by at least the server\'s threshold of raters: out of the gallery\'s default views.'),
    comparison: comparisonScoreSchema.nullable().describe('Its score from pair votes ("which of these two is more natural?"); null before its first pair vote.'),
    createdAt: timestamp,
  })
  .meta({ id: 'SolutionSummary' });

export const solutionListSchema = z.object({
  items: z.array(solutionSummarySchema),
  nextCursor: z.string().regex(CURSOR_PATTERN).nullable().describe('The next page\'s cursor (the `cursor` parameter\'s form); null on the last page.'),
});

/** What the newest critic predicts for a solution's stored clip. */
export const solutionCriticScoreSchema = z.object({
  criticId: id.describe('The critic that scored it (the newest when it was trained or the solution arrived).'),
  score: share.describe('Predicted share of "natural" votes.'),
});

export const solutionDetailSchema = solutionSummarySchema
  .extend({
    config: storedConfig,
    terms: z.record(z.string(), z.number()),
    source: z.enum(SOLUTION_SOURCES),
    generation: count.nullable(),
    parentId: id.nullable(),
    children: z.array(id).describe('Ids of the solutions that name this one as parent.'),
    hidden: z.boolean().describe('Hidden by an admin (out of the gallery and the rating queue).'),
    critic: solutionCriticScoreSchema.nullable().describe('The newest critic\'s prediction for its motion; null before any critic.'),
  })
  .meta({ id: 'Solution' });

/** GET /api/solutions/:id/cycle: the gait's cycle in the stored clip (core's findCycle), or why it has none. */
const cycleFoundSchema = z.object({
  solutionId: id,
  version: z.int().min(1),
  found: z.literal(true),
  periodS: z.number().positive().describe('The gait period (s).'),
  periods: z.int().min(1).describe('Whole periods in the window.'),
  strideM: z.number().describe('Forward travel of the pelvis per period (m).'),
  startFrame: count.describe('First frame of the window.'),
  endFrame: count.describe('Last frame: its pose is the first one shifted by the travel; a loop plays startFrame..endFrame − 1.'),
  fps: z.int().min(1),
  travel: z.object({ x: z.number(), y: z.number() }).describe('Pelvis travel over the window (m).'),
  periodicity: share.describe("The joint angles' autocorrelation at the period."),
  seamErrorRad: z.number().min(0).describe('Largest difference of a joint angle or the pelvis angle between the first and last pose (rad), unblended.'),
  seamSpeedErrorRadS: z.number().min(0).describe("Largest difference of a joint's angular speed (rad/s)."),
  seamHeightErrorM: z.number().min(0).describe("Difference of the pelvis's height above the ground (m)."),
});
const cycleNotFoundSchema = z.object({
  solutionId: id,
  version: z.int().min(1),
  found: z.literal(false),
  reason: z.enum(NO_CYCLE_REASONS),
  message: z.string().describe('The reason in words, with the figures that decided it.'),
  fps: z.int().min(1),
});
export const cycleSchema = z.discriminatedUnion('found', [cycleFoundSchema, cycleNotFoundSchema]).meta({ id: 'GaitCycle' });

export const uploadResultSchema = z.object({
  id,
  fitness: z.number().describe('The server\'s own fitness (equal to the upload\'s).'),
  terms: z.record(z.string(), z.number()),
});

const singleTaskSchema = z
  .object({
    taskId: id,
    solutionId: id,
    expiresAt: timestamp,
  })
  .meta({ id: 'Task' });

/** Two solutions of one skeleton, played in sync: which one looks more natural? */
const pairTaskSchema = z
  .object({
    taskId: id,
    kind: z.literal('pair'),
    left: id.describe('The solution shown on the left (above on a phone).'),
    right: id.describe('The solution shown on the right (below on a phone).'),
    expiresAt: timestamp,
  })
  .meta({ id: 'PairTask' });

/** A single task (no `kind`, as before pairs), or with `pairs=1` a pair task (`kind: "pair"`). */
export const taskAssignmentSchema = z.union([singleTaskSchema, pairTaskSchema]);

/** A solution's pair comparisons so far (ties count half to each side in its score). */
export const comparisonTallySchema = z.object({
  solutionId: id,
  wins: count,
  losses: count,
  ties: count,
});

export const voteResultSchema = z
  .union([
    z.object({ solutionId: id, ...aggregateShape }),
    z.object({ kind: z.literal('pair'), left: comparisonTallySchema, right: comparisonTallySchema }).meta({ id: 'PairVoteResult' }),
  ])
  .meta({ id: 'VoteResult' });

export const raterProfileSchema = z
  .object({
    raterId: z.uuid(),
    displayName: z.string().nullable(),
    createdAt: timestamp,
    simulated: z.boolean(),
    banned: z.boolean(),
    votes: count.describe('Votes that count in averages (gold checks not included).'),
    goldVotes: count,
    goldAccuracy: share.nullable().describe('Share of gold checks answered with the known class; null before the first.'),
    reliability: share.nullable().describe('Balanced accuracy from the last reliability fit; null before one.'),
    downWeighted: z.boolean().describe('The last fit down-weighted this rater\'s votes (low gold accuracy or reliability, or banned).'),
    glitchFlags: count,
    streak: z.object({ current: count, best: count }).describe('Consecutive UTC days with a vote: the run ending today or yesterday, and the longest.'),
    agreement: z.object({ compared: count, agreed: count, rate: share.nullable() }).describe('Counted votes on solutions with at least 2 other votes, and how many side with those others\' class.'),
    published: count.describe('Solutions this rater published.'),
  })
  .meta({ id: 'RaterProfile' });

const leaderboardNameShape = {
  rank: id,
  name: z.string().describe('The display name, or "anonymous <tag>".'),
  anonymous: z.boolean(),
  you: z.boolean().describe('The row of the rater whose token came with the request.'),
};

export const leaderboardsSchema = z
  .object({
    contributors: z.array(
      z.object({
        ...leaderboardNameShape,
        solutions: count,
        rated: count,
        good: count,
        bestScore: share.describe('Best Wilson lower bound among their solutions.'),
      }),
    ),
    raters: z.array(
      z.object({
        ...leaderboardNameShape,
        usefulVotes: count.describe('Counted votes that side with the weighted class.'),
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
    complete: count.describe('Solutions with at least targetVotes votes.'),
    openTasks: count,
    targetVotes: count,
    simulation: z.boolean().describe('A simulated-crowd server (CROWDANIM_SIMULATION): every rater and rating is simulated.'),
    simulatedRatings: count,
  })
  .meta({ id: 'Stats' });

/** A critic's held-out metrics (core's CriticMetrics): k-fold cross-validation, every labelled solution scored by a critic trained without its fold. */
export const criticMetricsSchema = z
  .object({
    auc: share.nullable().describe('Out-of-fold ROC AUC against the crowd\'s classes; null when one class is missing.'),
    accuracy: share,
    trainSamples: count,
    heldOutSamples: count,
    folds: count,
    binarySamples: count.optional().describe('Labelled solutions with binary votes: what auc and accuracy are computed over (absent for critics from before pair votes).'),
    pairAccuracy: share
      .nullable()
      .optional()
      .describe('Share of the held-out decisive pair votes (both solutions in the held-out fold) whose chosen side it scores higher; null when there were none.'),
    trainPairs: count.optional().describe('Pair votes it learned from.'),
    heldOutPairs: count.optional().describe('Decisive pair votes behind pairAccuracy.'),
  })
  .meta({ id: 'CriticMetrics' });

const criticSummaryShape = {
  id,
  createdAt: timestamp,
  ratings: count.describe('Votes behind the labelled solutions it learned from.'),
  solutions: count.describe('Labelled solutions it learned from.'),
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
    trigger: z.enum(CRITIC_TRAINING_TRIGGERS).describe('`ratings`: the new-ratings threshold; `admin`: POST /api/admin/critic/retrain or pnpm crowd:admin retrain.'),
    startedAt: timestamp,
    finishedAt: timestamp.nullable(),
    outcome: z.enum(CRITIC_TRAINING_OUTCOMES).describe('running; accepted (the new newest critic); rejected (worse AUC, or too few labelled solutions); failed (an error).'),
    reason: z.string().nullable().describe('Why it was rejected or failed; null when accepted.'),
    criticId: id.nullable().describe('The critic it stored (accepted only).'),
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
      enabled: z.boolean().describe('false when CROWDANIM_CRITIC_RETRAIN_RATINGS is 0 (admin retraining still works).'),
      everyRatings: count.describe('CROWDANIM_CRITIC_RETRAIN_RATINGS: new ratings since the last critic that start a retraining.'),
      minSolutions: count.describe('CROWDANIM_CRITIC_MIN_SOLUTIONS: labelled solutions a critic needs.'),
      minVotes: count.describe('CROWDANIM_CRITIC_MIN_VOTES: votes that make a solution labelled.'),
      minPairVotes: count.optional().describe('Pair votes that make a solution labelled too (gold pairs not counted).'),
      labelledSolutions: count,
      ratingsSinceLast: count.describe('Ratings (gold checks not counted) since the newest critic was trained (all of them without one).'),
      solutionsNeeded: count.describe('Labelled solutions still missing (0 once there are enough).'),
      ratingsNeeded: count.describe('New ratings still missing before the next automatic retraining (0 when due).'),
      running: z.boolean().describe('A retraining is under way.'),
    }),
    lastTraining: criticTrainingSchema.nullable(),
  })
  .meta({ id: 'CriticStatus' });

/** A row of GET /api/export/solutions (JSON; CSV has the same columns, `terms` as JSON text). */
export const exportedSolutionSchema = solutionSummarySchema.omit({ flagged: true, comparison: true }).extend({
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

/** A row of GET /api/export/pair-votes: the rater as the same pseudonym as in /api/export/votes. */
export const exportedPairVoteSchema = z.object({
  id,
  rater: z.string(),
  left: id,
  right: id,
  choice: z.enum(['left', 'right', 'tie']),
  createdAt: timestamp,
  simulated: z.boolean(),
});

/** POST /api/admin/comparisons/refit: what the Bradley–Terry fit saw. */
export const comparisonFitSummarySchema = z
  .object({
    pairVotes: count.describe('Pair votes fitted (gold pairs left out).'),
    solutions: count.describe('Solutions that got a score.'),
    skeletons: count.describe('Skeletons fitted apart (pairs never cross skeletons).'),
    ms: z.number().min(0),
  })
  .meta({ id: 'ComparisonFitSummary' });
