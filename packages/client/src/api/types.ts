import type {
  Leaderboards,
  NewRater,
  RaterProfile,
  CriticReport,
  CriticStatus,
  CriticTraining,
  SolutionCriticScore,
  SolutionDetail,
  SolutionList,
  SolutionSummary,
  TaskAssignment,
  UploadBody,
  UploadResult,
  VoteResult,
} from '@crowdanim/core/api-client';

/** Answers of the HTTP API: the contract's types, inferred in core from the schemas the server validates with. */
export type { CriticReport, CriticStatus, CriticTraining, Leaderboards, RaterProfile, SolutionCriticScore, SolutionDetail, SolutionList, SolutionSummary, VoteResult };
export type Rater = NewRater;
export type Task = TaskAssignment;
export type PublishBody = UploadBody;
export type PublishResult = UploadResult;
export { SOLUTION_SORTS, type SolutionSort } from '@crowdanim/core/api-client';
