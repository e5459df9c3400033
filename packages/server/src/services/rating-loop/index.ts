export * from './contract.js';
export { createRatingLoop } from './create.js';
export { PgRatingLoop } from './postgres.js';
export { SqliteRatingLoop } from './sqlite.js';
export type { TaskForVote, TaskRow } from './rows.js';
export { ASSIGNMENT_POLICIES, drawShuffle, POLICY_QUEUES, type AssignmentPolicyId, type AssignmentQueue } from './rules.js';
