import { readJson, STORAGE_KEYS, writeJson } from '../storage';

/** How many votes this browser's rater has cast (localStorage `crowdanim.votes`). */
export function readVoteCount(): number {
  const value = readJson<unknown>(STORAGE_KEYS.votes);
  if (typeof value === 'number' && Number.isInteger(value) && value >= 0) return value;
  const nested = (value as { count?: unknown } | undefined)?.count;
  return typeof nested === 'number' && Number.isInteger(nested) && nested >= 0 ? nested : 0;
}

export function writeVoteCount(count: number): void {
  writeJson(STORAGE_KEYS.votes, count);
}
