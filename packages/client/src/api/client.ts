import { readJson, removeKey, STORAGE_KEYS, writeJson } from '../storage';
import type { Leaderboards, PublishBody, PublishResult, Rater, RaterProfile, SolutionDetail, SolutionList, SolutionSort, Task, VoteResult } from './types';

/** Same origin; Vite's dev and preview servers proxy /api to the crowd server. */
export const API_BASE = '/api';

/** A non-2xx answer: the status and the contract's `{ error: { code, message } }`. */
export class ApiError extends Error {
  override readonly name = 'ApiError';
  constructor(
    readonly status: number,
    readonly code: string,
    message: string,
  ) {
    super(message);
  }
  /** "code: message", as the pages show it. */
  get summary(): string {
    return `${this.code}: ${this.message}`;
  }
}

interface RequestOptions {
  method?: string;
  body?: unknown;
  auth?: boolean;
  signal?: AbortSignal;
}

async function errorOf(response: Response): Promise<ApiError> {
  let code = `http_${response.status}`;
  let message = response.statusText || `HTTP ${response.status}`;
  try {
    const body = (await response.json()) as { error?: { code?: unknown; message?: unknown } };
    if (typeof body.error?.code === 'string') code = body.error.code;
    if (typeof body.error?.message === 'string') message = body.error.message;
  } catch {
    // Not JSON: keep the status line.
  }
  return new ApiError(response.status, code, message);
}

async function send(path: string, options: RequestOptions, token?: string): Promise<Response> {
  const headers: Record<string, string> = { Accept: 'application/json' };
  if (options.body !== undefined) headers['Content-Type'] = 'application/json';
  if (token) headers.Authorization = `Bearer ${token}`;
  const init: RequestInit = { method: options.method ?? 'GET', headers };
  if (options.body !== undefined) init.body = JSON.stringify(options.body);
  if (options.signal) init.signal = options.signal;
  return fetch(`${API_BASE}${path}`, init);
}

/** Sends a request; with `auth`, as the rater (created on first need, re-created once if the server no longer knows the token). */
export async function request(path: string, options: RequestOptions = {}): Promise<Response> {
  if (!options.auth) {
    const response = await send(path, options);
    if (!response.ok) throw await errorOf(response);
    return response;
  }
  let rater = await ensureRater();
  let response = await send(path, options, rater.token);
  if (response.status === 401) {
    forgetRater();
    rater = await ensureRater();
    response = await send(path, options, rater.token);
  }
  if (!response.ok) throw await errorOf(response);
  return response;
}

async function json<T>(path: string, options: RequestOptions = {}): Promise<T> {
  const response = await request(path, options);
  return (await response.json()) as T;
}

async function bytes(path: string, signal?: AbortSignal): Promise<Uint8Array> {
  const response = await request(path, signal ? { signal } : {});
  return new Uint8Array(await response.arrayBuffer());
}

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
      const rater = await json<Rater>('/raters', { method: 'POST' });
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

// --- endpoints -------------------------------------------------------------

export interface ListParams {
  sort?: SolutionSort;
  skeleton?: string | undefined;
  limit?: number;
  cursor?: string | undefined;
  /** Include solutions flagged as glitches. */
  flagged?: boolean;
}

export function listSolutions(params: ListParams = {}, signal?: AbortSignal): Promise<SolutionList> {
  const query = new URLSearchParams();
  if (params.skeleton) query.set('skeleton', params.skeleton);
  if (params.sort) query.set('sort', params.sort);
  if (params.limit) query.set('limit', String(params.limit));
  if (params.cursor) query.set('cursor', params.cursor);
  if (params.flagged) query.set('flagged', 'include');
  const text = query.toString();
  return json<SolutionList>(`/solutions${text ? `?${text}` : ''}`, signal ? { signal } : {});
}

export const getSolution = (id: number | string, signal?: AbortSignal): Promise<SolutionDetail> =>
  json<SolutionDetail>(`/solutions/${encodeURIComponent(String(id))}`, signal ? { signal } : {});

export const getClipBytes = (id: number | string, signal?: AbortSignal): Promise<Uint8Array> =>
  bytes(`/solutions/${encodeURIComponent(String(id))}/clip`, signal);

export const getGenomeBytes = (id: number | string, signal?: AbortSignal): Promise<Uint8Array> =>
  bytes(`/solutions/${encodeURIComponent(String(id))}/genome`, signal);

export const genomeUrl = (id: number | string): string => `${API_BASE}/solutions/${encodeURIComponent(String(id))}/genome`;

/** The stored clip as an animation file (the server's glTF 2.0 or BVH export). */
export const animationUrl = (id: number | string, format: 'gltf' | 'bvh'): string => `${API_BASE}/solutions/${encodeURIComponent(String(id))}/animation.${format}`;

/** The server's poster of a solution (one frame, 1200 × 630 PNG; the link previews' og:image). */
export const posterUrl = (id: number | string): string => `${API_BASE}/solutions/${encodeURIComponent(String(id))}/poster.png`;

/** The rater's open task or a new one; null when nothing is left to rate (204). */
export async function requestTask(): Promise<Task | null> {
  const response = await request('/tasks', { method: 'POST', auth: true });
  if (response.status === 204) return null;
  return (await response.json()) as Task;
}

export const vote = (taskId: number, value: 0 | 1, glitch = false): Promise<VoteResult> =>
  json<VoteResult>(`/tasks/${taskId}/rating`, { method: 'POST', auth: true, body: glitch ? { value, glitch } : { value } });

export const getOwnProfile = (): Promise<RaterProfile> => json<RaterProfile>('/raters/me', { auth: true });

export const setDisplayName = (displayName: string | null): Promise<RaterProfile> =>
  json<RaterProfile>('/raters/me', { method: 'PATCH', auth: true, body: { displayName } });

/** The leaderboards; with this browser's rater (when it has one) so its rows are marked. */
export async function getLeaderboards(signal?: AbortSignal): Promise<Leaderboards> {
  const rater = storedRater();
  const response = await send('/leaderboards', signal ? { signal } : {}, rater?.token);
  if (!response.ok) throw await errorOf(response);
  return (await response.json()) as Leaderboards;
}

export const publishSolution = (body: PublishBody): Promise<PublishResult> =>
  json<PublishResult>('/solutions', { method: 'POST', auth: true, body });
