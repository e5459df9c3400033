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
} from '@crowdanim/core/schema';

/** Response shapes of the HTTP API: the contract's types, shared with the server through core. */
export type { CriticReport, CriticStatus, CriticTraining, Leaderboards, RaterProfile, SolutionCriticScore, SolutionDetail, SolutionList, SolutionSummary, VoteResult };
export type Rater = NewRater;
export type Task = TaskAssignment;
export type PublishBody = UploadBody;
export type PublishResult = UploadResult;

export type SolutionSort = 'rating' | 'fitness' | 'recent';
export const SOLUTION_SORTS: readonly SolutionSort[] = ['rating', 'fitness', 'recent'];
