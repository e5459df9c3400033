import type {
  Leaderboards,
  NewRater,
  RaterProfile,
  CriticReport,
  CriticStatus,
  CriticTraining,
  ComparisonScore,
  PairTaskAssignment,
  SingleTaskAssignment,
  SolutionCriticScore,
  SolutionDetail,
  SolutionList,
  SolutionSummary,
  TaskAssignment,
  UploadBody,
  UploadResult,
  VoteBody,
  VoteResult,
} from '@crowdanim/core/api-client';

/** Answers of the HTTP API: the contract's types, inferred in core from the schemas the server validates with. */
export type { ComparisonScore, CriticReport, CriticStatus, CriticTraining, Leaderboards, RaterProfile, SolutionCriticScore, SolutionDetail, SolutionList, SolutionSummary, VoteResult };
export type Rater = NewRater;
export type Task = TaskAssignment;
/** One solution: "does this look natural?" (no `kind`, as before pairs). */
export type SingleTask = SingleTaskAssignment;
/** Two solutions of one skeleton, shown in sync: "which looks more natural?". */
export type PairTask = PairTaskAssignment;
/** A pair vote: the more natural side, or `tie` ("can't tell"). (Core's PairChoice is not in its api-client entry; this is the same type.) */
export type PairChoice = NonNullable<VoteBody['choice']>;
export type PublishBody = UploadBody;
export type PublishResult = UploadResult;
export { SOLUTION_SORTS, type SolutionSort } from '@crowdanim/core/api-client';
