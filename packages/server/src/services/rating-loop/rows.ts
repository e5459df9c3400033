/** The rows of the `tasks` table the rating loop reads (migrations 001, 004). */
export interface TaskRow {
  id: number;
  rater_id: string;
  solution_id: number;
  issued_at: number;
  expires_at: number;
  used: number;
  released: number;
  /** 1 for a gold check: it holds no lease count on its solution. */
  gold: number;
  /** A pair task's right-hand solution (solution_id is the left one); null for a single task (migration 008). */
  other_solution_id: number | null;
}

/** A task with its solution's current vote counts and flags (what a vote needs). */
export interface TaskForVote extends TaskRow {
  vote_sum: number;
  vote_count: number;
  uncertain: number;
  settled: number;
  /** The solution's gold class now (NULL: not gold): decides whether the vote counts. */
  solution_gold: number | null;
  gold_sum: number;
  gold_count: number;
}

/** The columns a vote reads: its task and its solution's counts, joined as `t` and `s`. */
export const TASK_FOR_VOTE_COLUMNS = 't.*, s.vote_sum, s.vote_count, s.uncertain, s.settled, s.gold AS solution_gold, s.gold_sum, s.gold_count';
