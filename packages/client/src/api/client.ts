import { ApiError, createApiClient, type ApiClient, type CallOptions, type ListQuery } from '@crowdanim/core/api-client';
import { readJson, removeKey, STORAGE_KEYS, writeJson } from '../storage';
import type { Leaderboards, PairChoice, PublishBody, PublishResult, Rater, RaterProfile, SolutionDetail, SolutionList, Task, VoteResult } from './types';

/**
 * The web client's calls to its own server, through core's typed client
 * (@crowdanim/core/api-client: no schemas at run time, so the rating page
 * stays small), as this browser's rater: created on first need and kept in
 * localStorage, re-created once when the server no longer knows its token.
 */

export { ApiError };

/** Same origin; Vite's dev and preview servers proxy /api to the crowd server. */
export const API_BASE = '/api';

const anonymous = createApiClient({ baseUrl: '' });

// --- rater identity ---------------------------------------------------------

let creating: Promise<Rater> | undefined;

function isRater(value: unknown): value is Rater {
  const v = value as Partial<Rater> | undefined;
  return typeof v?.raterId === 'string' && typeof v.token === 'string' && v.token.length > 0;
}

export function storedRater(): Rater | undefined {
  const value = readJson<unknown>(STORAGE_KEYS.rater);
  return isRater(value) ? value : undefined;
}

/** The rater of this browser: from localStorage, or POST /api/raters on first need. */
export function ensureRater(): Promise<Rater> {
  const stored = storedRater();
  if (stored) return Promise.resolve(stored);
  creating ??= (async () => {
    try {
      const rater = await anonymous.createRater();
      if (!isRater(rater)) throw new ApiError(500, 'bad_response', 'POST /api/raters did not return { raterId, token }');
      writeJson(STORAGE_KEYS.rater, { raterId: rater.raterId, token: rater.token });
      return rater;
    } finally {
      creating = undefined;
    }
  })();
  return creating;
}

export function forgetRater(): void {
  removeKey(STORAGE_KEYS.rater);
}

const asRater = createApiClient({ baseUrl: '', token: async () => (await ensureRater()).token });

/** A call as this browser's rater; a 401 means the server forgot the token: a new rater, once. */
async function withRater<T>(call: (api: ApiClient) => Promise<T>): Promise<T> {
  try {
    return await call(asRater);
  } catch (error) {
    if (!(error instanceof ApiError) || error.status !== 401) throw error;
    forgetRater();
    return call(asRater);
  }
}

const signalOnly = (signal: AbortSignal | undefined): CallOptions => (signal ? { signal } : {});

// --- endpoints -------------------------------------------------------------

export type ListParams = Omit<ListQuery, 'flagged'> & {
  /** Include solutions flagged as glitches. */
  flagged?: boolean;
};

export const listSolutions = (params: ListParams = {}, signal?: AbortSignal): Promise<SolutionList> => anonymous.listSolutions(params, signalOnly(signal));

export const getSolution = (id: number | string, signal?: AbortSignal): Promise<SolutionDetail> => anonymous.solution(id, signalOnly(signal));

export const getClipBytes = (id: number | string, signal?: AbortSignal): Promise<Uint8Array> => anonymous.clip(id, signalOnly(signal));

export const getGenomeBytes = (id: number | string, signal?: AbortSignal): Promise<Uint8Array> => anonymous.genome(id, signalOnly(signal));

export const genomeUrl = (id: number | string): string => anonymous.urls.genome(id);

/** The server's animation file (skinned glTF 2.0, BVH, DragonBones JSON); `cycle`: the whole clip (default), the gait cycle with its root motion, or in place (the glTF and DragonBones files start with it). */
export const animationUrl = (id: number | string, format: 'gltf' | 'bvh' | 'dragonbones', cycle: 'whole' | 'root' | 'inplace' = 'whole'): string =>
  anonymous.urls.animation(id, format, cycle);

/** The server's poster of a solution (one frame, 1200 × 630 PNG; the link previews' og:image). */
export const posterUrl = (id: number | string): string => anonymous.urls.poster(id);

/** The rater's open task or a new one (`ahead`: the one after it), single or pair; null when nothing is left to rate (204). */
// `pairs`: this client shows pair tasks (issue #28); the server decides the mix (CROWDANIM_PAIR_SHARE).
export const requestTask = (options?: { ahead?: boolean }): Promise<Task | null> => withRater((api) => api.requestTask({ ...options, pairs: true }));

/** Hands an unrated task back; `keepalive` lets the request outlive the page (sent while it is being left). */
export const releaseTask = (taskId: number): Promise<void> => withRater((api) => api.releaseTask(taskId, { keepalive: true }));

export const vote = (taskId: number, value: 0 | 1, glitch = false): Promise<VoteResult> => withRater((api) => api.rate(taskId, glitch ? { value, glitch } : { value }));

/** A pair task's answer: the more natural side, or tie ("can't tell"). */
export const votePair = (taskId: number, choice: PairChoice): Promise<VoteResult> => withRater((api) => api.rate(taskId, { choice }));

export const getOwnProfile = (): Promise<RaterProfile> => withRater((api) => api.ownProfile());

export const setDisplayName = (displayName: string | null): Promise<RaterProfile> => withRater((api) => api.setDisplayName(displayName));

/** The leaderboards; with this browser's rater (when it has one) so its rows are marked. */
export const getLeaderboards = (signal?: AbortSignal): Promise<Leaderboards> => anonymous.withToken(storedRater()?.token).leaderboards({}, signalOnly(signal));

export const publishSolution = (body: PublishBody): Promise<PublishResult> => withRater((api) => api.upload(body));

// --- the critic --------------------------------------------------------------

export const getCriticStatusAnswer = (signal?: AbortSignal) => anonymous.criticStatus(signalOnly(signal));
export const getNewestCriticAnswer = (signal?: AbortSignal) => anonymous.newestCritic(signalOnly(signal));
export const getCriticAnswer = (id: number, signal?: AbortSignal) => anonymous.critic(id, signalOnly(signal));
