/** localStorage keys (part of the client's contract with the e2e tests). */
export const STORAGE_KEYS = {
  rater: 'crowdanim.rater',
  votes: 'crowdanim.votes',
  studioConfig: 'crowdanim.studio.config',
  studioRun: 'crowdanim.studio.run',
  voteQueue: 'crowdanim.voteQueue',
  editor: 'crowdanim.studio.editor',
} as const;

function store(): Storage | undefined {
  try {
    return typeof localStorage === 'undefined' ? undefined : localStorage;
  } catch {
    return undefined; // Storage disabled (privacy settings).
  }
}

export function readJson<T>(key: string): T | undefined {
  const text = store()?.getItem(key);
  if (text === null || text === undefined) return undefined;
  try {
    return JSON.parse(text) as T;
  } catch {
    return undefined;
  }
}

/** Writes JSON text; false when storage is unavailable or full. */
export function writeText(key: string, text: string): boolean {
  try {
    const s = store();
    if (!s) return false;
    s.setItem(key, text);
    return true;
  } catch {
    return false;
  }
}

export const writeJson = (key: string, value: unknown): boolean => writeText(key, JSON.stringify(value));

export function removeKey(key: string): void {
  try {
    store()?.removeItem(key);
  } catch {
    // Nothing to do.
  }
}
