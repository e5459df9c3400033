import type { z } from 'zod';
import type { ErrorCode, errorBodySchema } from './errors.js';
import type { GOLD_LABELS } from './enums.js';
import type { raterUpdateSchema, uploadBodySchema, voteBodySchema } from './requests.js';
import type {
  adminLogEntrySchema,
  aggregateSchema,
  comparisonScoreSchema,
  comparisonFitSummarySchema,
  comparisonTallySchema,
  criticMetricsSchema,
  criticReportSchema,
  criticStatusSchema,
  criticTrainingSchema,
  cycleSchema,
  leaderboardsSchema,
  newRaterSchema,
  raterProfileSchema,
  refitSummarySchema,
  solutionCriticScoreSchema,
  solutionDetailSchema,
  solutionListSchema,
  solutionSummarySchema,
  statsSchema,
  taskAssignmentSchema,
  uploadResultSchema,
  voteResultSchema,
} from './responses.js';

/**
 * The HTTP API's JSON shapes as TypeScript types, inferred from the zod
 * schemas in requests.ts and responses.ts (the one source: the server
 * validates with them, the OpenAPI document is made from them). Answers are
 * the schemas' outputs, request bodies their inputs.
 */

export type Aggregate = z.output<typeof aggregateSchema>;
export type NewRater = z.output<typeof newRaterSchema>;
export type SolutionSummary = z.output<typeof solutionSummarySchema>;
export type SolutionList = z.output<typeof solutionListSchema>;
export type SolutionDetail = z.output<typeof solutionDetailSchema>;
/** GET /api/solutions/:id/cycle: the gait cycle, or found: false with the reason. */
export type SolutionCycle = z.output<typeof cycleSchema>;
export type SolutionCriticScore = z.output<typeof solutionCriticScoreSchema>;
export type GoldLabel = (typeof GOLD_LABELS)[number];
export type VoteBody = z.input<typeof voteBodySchema>;
/** A single task's vote: 1 natural and life-like, 0 not. */
export type SingleVoteBody = { value: 0 | 1; glitch?: boolean };
/** A pair task's vote: the more natural side, or tie. */
export type PairVoteBody = { choice: 'left' | 'right' | 'tie' };
export type RaterProfile = z.output<typeof raterProfileSchema>;
export type RaterUpdate = z.input<typeof raterUpdateSchema>;
export type Leaderboards = z.output<typeof leaderboardsSchema>;
export type LeaderboardName = Pick<Leaderboards['raters'][number], 'rank' | 'name' | 'anonymous' | 'you'>;
export type AdminLogEntry = z.output<typeof adminLogEntrySchema>;
export type UploadBody = z.input<typeof uploadBodySchema>;
export type UploadResult = z.output<typeof uploadResultSchema>;
export type TaskAssignment = z.output<typeof taskAssignmentSchema>;
export type VoteResult = z.output<typeof voteResultSchema>;
/** A single task's answer (no `kind`). */
export type SingleTaskAssignment = Exclude<TaskAssignment, { kind: 'pair' }>;
export type PairTaskAssignment = Extract<TaskAssignment, { kind: 'pair' }>;
export type SingleVoteResult = Exclude<VoteResult, { kind: 'pair' }>;
export type PairVoteResult = Extract<VoteResult, { kind: 'pair' }>;
export type ComparisonScore = z.output<typeof comparisonScoreSchema>;
export type ComparisonTally = z.output<typeof comparisonTallySchema>;
export type ComparisonFitSummary = z.output<typeof comparisonFitSummarySchema>;
export type ErrorBody = z.output<typeof errorBodySchema>;
export type { ErrorCode };
export type CriticMetricsReport = z.output<typeof criticMetricsSchema>;
export type CriticReport = z.output<typeof criticReportSchema>;
export type CriticTraining = z.output<typeof criticTrainingSchema>;
export type CriticStatus = z.output<typeof criticStatusSchema>;
export type RefitSummary = z.output<typeof refitSummarySchema>;
export type Stats = z.output<typeof statsSchema>;
