/** Response shapes of the HTTP API (see shared/DESIGN.md, Contracts). */
export interface Rater {
  raterId: string;
  token: string;
}

export interface SolutionSummary {
  id: number;
  skeleton: string;
  fitness: number;
  average: number | null;
  votes: number;
  good: boolean | null;
  createdAt: string;
  network?: string;
  score?: number;
}

export interface SolutionList {
  items: SolutionSummary[];
  nextCursor: string | null;
}

export interface SolutionDetail extends SolutionSummary {
  config: unknown;
  terms: Record<string, number>;
  source: string;
  generation: number | null;
  parentId: number | null;
  children: number[];
}

export interface Task {
  taskId: number;
  solutionId: number;
  expiresAt: string;
}

export interface VoteResult {
  solutionId: number;
  average: number;
  votes: number;
  good: boolean;
}

export interface PublishBody {
  config: unknown;
  genome: string;
  fitness: number;
  parentId?: number;
  generation?: number;
  source?: 'browser' | 'batch';
}

export interface PublishResult {
  id: number;
  fitness: number;
  terms: Record<string, number>;
}

export type SolutionSort = 'rating' | 'fitness' | 'recent';
export const SOLUTION_SORTS: readonly SolutionSort[] = ['rating', 'fitness', 'recent'];
