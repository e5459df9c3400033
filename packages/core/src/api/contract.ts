/**
 * The HTTP API's JSON shapes (shared/DESIGN.md, "Contracts"), shared by the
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
