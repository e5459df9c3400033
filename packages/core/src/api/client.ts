import type {
  AdminLogEntry,
  ComparisonFitSummary,
  CriticReport,
  CriticStatus,
  CriticTraining,
  ErrorBody,
  GoldLabel,
  Leaderboards,
  NewRater,
  PairVoteBody,
  PairVoteResult,
  RaterProfile,
  RefitSummary,
  SingleTaskAssignment,
  SingleVoteBody,
  SingleVoteResult,
  SolutionCycle,
  SolutionDetail,
  SolutionList,
  SolutionSummary,
  Stats,
  TaskAssignment,
  UploadBody,
  UploadResult,
  VoteBody,
  VoteResult,
} from './contract.js';
import type { AnimationFormat, CycleVariant, SolutionSort } from './enums.js';
import type { OperationId } from './routes.js';

/**
 * One typed client of the HTTP API for every caller (the web client, the
 * batch tool, the simulated crowd, the experiments). It uses only `fetch`,
 * so it runs in browsers, workers and Node alike, and it imports no schema
 * at run time (a page that only rates stays small): pass `check`
 * (checkResponse from @crowdanim/core/api) to validate every answer
 * against the contract.
 */

/** A non-2xx answer, or one the contract does not allow: its status and the contract's `{ error: { code, message } }`. */
export class ApiError extends Error {
  override readonly name = 'ApiError';
  constructor(
    readonly status: number,
    /** The server's error code; `network` when it could not be reached, `bad_response` when its answer broke the contract. */
    readonly code: string,
    message: string,
    /** Seconds the server asked to wait (Retry-After), when it said. */
    readonly retryAfterS?: number,
  ) {
    super(message);
  }
  /** "code: message", as pages and CLIs show it. */
  get summary(): string {
    return `${this.code}: ${this.message}`;
  }
}

/** The part of WHATWG fetch this client uses (browsers, Web Workers and Node 18+ have it all; core has no DOM typings). */
export interface FetchResponse {
  readonly ok: boolean;
  readonly status: number;
  readonly statusText: string;
  readonly headers: { get(name: string): string | null };
  readonly body?: { cancel(): Promise<void> } | null;
  json(): Promise<unknown>;
  arrayBuffer(): Promise<ArrayBuffer>;
}
export interface AbortSignalLike {
  readonly aborted: boolean;
  readonly reason: unknown;
  addEventListener(type: 'abort', listener: () => void, options?: { once?: boolean }): void;
}
export interface FetchInit {
  method: string;
  headers: Record<string, string>;
  body?: string;
  signal?: AbortSignalLike;
  keepalive?: boolean;
}
export type FetchLike = (url: string, init: FetchInit) => Promise<FetchResponse>;

interface Host {
  fetch: FetchLike;
  setTimeout(callback: () => void, ms: number): unknown;
  clearTimeout(timer: unknown): void;
  AbortSignal: { timeout(ms: number): AbortSignalLike; any(signals: AbortSignalLike[]): AbortSignalLike };
}
const host = globalThis as unknown as Host;

/** Validates a JSON answer of an operation; throws with what is wrong. */
export type ResponseCheck = (operation: OperationId, status: number, body: unknown) => void;

/** A token, or a function that gives the current one (e.g. from storage, created on first need). */
export type TokenSource = string | (() => string | undefined | Promise<string | undefined>);

export interface ApiClientOptions {
  /** The server, e.g. http://localhost:3000, or '' for the page's own origin. */
  baseUrl: string;
  /** The rater's (or an admin's) bearer token, sent with every request. */
  token?: TokenSource | undefined;
  /** Default: globalThis.fetch. */
  fetch?: FetchLike;
  /** Checks each JSON answer (default: none). */
  check?: ResponseCheck;
  /**
   * On 429 and 503 with Retry-After, wait and try again up to this many
   * times (default 0: such answers throw ApiError with `retryAfterS`).
   * Waits longer than `maxRetryWaitS` (default 60) are not waited.
   */
  retries?: number;
  maxRetryWaitS?: number;
  /** Per request (default 60 000 ms); 0 for none. */
  timeoutMs?: number;
}

export interface ListQuery {
  skeleton?: string | undefined;
  sort?: SolutionSort | undefined;
  /** 1..100 (default 20). */
  limit?: number | undefined;
  cursor?: string | undefined;
  /** Keep solutions flagged as glitches. */
  flagged?: boolean | undefined;
}

export interface CallOptions {
  signal?: AbortSignalLike | undefined;
  /** Overrides the client's timeout (e.g. an admin retraining that takes minutes). */
  timeoutMs?: number | undefined;
  /** The request outlives the page (fetch's keepalive): a call made while the page is hidden or closed. */
  keepalive?: boolean | undefined;
}

interface Request {
  operation: OperationId;
  method: 'GET' | 'POST' | 'PATCH';
  path: string;
  query?: string;
  body?: unknown;
  /** Send the token (routes that need or use one). */
  auth?: boolean;
  options?: CallOptions | undefined;
}

const segment = (value: number | string): string => encodeURIComponent(String(value));

/** name=value&... of the defined values, encoded as a form would (spaces as +). */
function queryString(values: Record<string, string | number | undefined>): string {
  return Object.entries(values)
    .filter((entry): entry is [string, string | number] => entry[1] !== undefined)
    .map(([name, value]) => `${encodeURIComponent(name)}=${encodeURIComponent(String(value)).replace(/%20/g, '+')}`)
    .join('&');
}

/** fetch wraps the socket error: ECONNREFUSED and friends sit in `cause` (or in an AggregateError inside it). */
function networkCause(error: unknown): string {
  const cause = (error as { cause?: { code?: string; errors?: { code?: string }[]; message?: string } }).cause;
  return cause?.code ?? cause?.errors?.[0]?.code ?? cause?.message ?? (error as Error).message;
}

function isErrorBody(value: unknown): value is ErrorBody {
  const error = (value as { error?: { code?: unknown; message?: unknown } } | null)?.error;
  return typeof error?.code === 'string' && typeof error.message === 'string';
}

function retryAfterOf(response: FetchResponse): number | undefined {
  const header = response.headers.get('Retry-After');
  if (header === null || !/^[0-9]+$/.test(header.trim())) return undefined;
  return Number(header.trim());
}

const wait = (ms: number, signal?: AbortSignalLike): Promise<void> =>
  new Promise((resolve, reject) => {
    if (signal?.aborted) return reject(signal.reason as Error);
    const timer = host.setTimeout(resolve, ms);
    signal?.addEventListener('abort', () => {
      host.clearTimeout(timer);
      reject(signal.reason as Error);
    }, { once: true });
  });

export interface ApiClient {
  readonly baseUrl: string;
  /** The same client with another token (e.g. one per simulated rater). */
  withToken(token: TokenSource | undefined): ApiClient;

  health(options?: CallOptions): Promise<{ ok: true; version: string }>;
  stats(options?: CallOptions): Promise<Stats>;

  createRater(body?: { simulated?: boolean }, options?: CallOptions): Promise<NewRater>;
  ownProfile(options?: CallOptions): Promise<RaterProfile>;
  setDisplayName(displayName: string | null, options?: CallOptions): Promise<RaterProfile>;
  leaderboards(query?: { limit?: number }, options?: CallOptions): Promise<Leaderboards>;

  listSolutions(query?: ListQuery, options?: CallOptions): Promise<SolutionList>;
  /** Every page of a listing, following nextCursor (pages of `limit`, default 100). */
  eachSolution(query?: Omit<ListQuery, 'cursor'>, options?: CallOptions): AsyncGenerator<SolutionSummary, void, undefined>;
  solution(id: number | string, options?: CallOptions): Promise<SolutionDetail>;
  clip(id: number | string, options?: CallOptions): Promise<Uint8Array>;
  /** The gait cycle of the stored clip, or why it has none. */
  cycle(id: number | string, options?: CallOptions): Promise<SolutionCycle>;
  genome(id: number | string, options?: CallOptions): Promise<Uint8Array>;
  upload(body: UploadBody, options?: CallOptions): Promise<UploadResult>;

  /** The rater's open task or a new one; null when nothing is left to rate (204). */
  /** POST /api/tasks; `ahead`: the task after the open one (prefetching the next clip). null: nothing left (204). */
  requestTask(options?: CallOptions & { ahead?: boolean; pairs?: false }): Promise<SingleTaskAssignment | null>;
  /** With `pairs: true` the task may be a pair (`kind: 'pair'`): a share CROWDANIM_PAIR_SHARE of new tasks are. */
  requestTask(options: CallOptions & { ahead?: boolean; pairs: boolean }): Promise<TaskAssignment | null>;
  /** POST /api/tasks/:taskId/release: hands an unrated task back. */
  releaseTask(taskId: number, options?: CallOptions): Promise<void>;
  rate(taskId: number, vote: SingleVoteBody, options?: CallOptions): Promise<SingleVoteResult>;
  rate(taskId: number, vote: PairVoteBody, options?: CallOptions): Promise<PairVoteResult>;
  rate(taskId: number, vote: VoteBody, options?: CallOptions): Promise<VoteResult>;

  /** The newest critic, or null before the first (404). */
  newestCritic(options?: CallOptions): Promise<CriticReport | null>;
  critic(id: number, options?: CallOptions): Promise<CriticReport>;
  criticStatus(options?: CallOptions): Promise<CriticStatus>;

  admin: {
    retrainCritic(options?: CallOptions): Promise<CriticTraining>;
    refitReliability(options?: CallOptions): Promise<RefitSummary>;
    refitComparisons(options?: CallOptions): Promise<ComparisonFitSummary>;
    setGold(id: number, label: GoldLabel | null, options?: CallOptions): Promise<AdminLogEntry>;
    setHidden(id: number, hidden: boolean, options?: CallOptions): Promise<AdminLogEntry>;
    setBanned(raterId: string, banned: boolean, options?: CallOptions): Promise<AdminLogEntry>;
    log(query?: { limit?: number }, options?: CallOptions): Promise<{ items: AdminLogEntry[] }>;
  };

  /** URLs of binary answers, for <a href> and <img src>. */
  urls: {
    genome(id: number | string): string;
    clip(id: number | string): string;
    poster(id: number | string): string;
    /** `cycle` other than `whole` (the default) exports the gait cycle only. */
    animation(id: number | string, format: AnimationFormat, cycle?: CycleVariant): string;
  };
}

export function createApiClient(options: ApiClientOptions): ApiClient {
  const base = options.baseUrl.replace(/\/+$/, '');
  const doFetch: FetchLike = options.fetch ?? ((url, init) => host.fetch(url, init));
  const retries = options.retries ?? 0;
  const maxRetryWaitS = options.maxRetryWaitS ?? 60;

  async function tokenOf(): Promise<string | undefined> {
    const token = options.token;
    return typeof token === 'function' ? await token() : token;
  }

  async function send(request: Request): Promise<FetchResponse> {
    const headers: Record<string, string> = { Accept: 'application/json' };
    if (request.body !== undefined) headers['Content-Type'] = 'application/json';
    const token = request.auth === false ? undefined : await tokenOf();
    if (token) headers.Authorization = `Bearer ${token}`;
    const timeoutMs = request.options?.timeoutMs ?? options.timeoutMs ?? 60_000;
    const signals = [request.options?.signal, timeoutMs > 0 ? host.AbortSignal.timeout(timeoutMs) : undefined].filter((s): s is AbortSignalLike => s !== undefined);
    const init: FetchInit = { method: request.method, headers };
    if (request.body !== undefined) init.body = JSON.stringify(request.body);
    if (request.options?.keepalive) init.keepalive = true;
    if (signals.length > 0) init.signal = signals.length === 1 ? signals[0]! : host.AbortSignal.any(signals);
    const query = request.query;
    const url = `${base}${request.path}${query ? `?${query}` : ''}`;
    for (let attempt = 0; ; attempt++) {
      let response: FetchResponse;
      try {
        response = await doFetch(url, init);
      } catch (error) {
        if (request.options?.signal?.aborted) throw error;
        throw new ApiError(0, 'network', `could not reach the server at ${base || 'this origin'} (${networkCause(error)}); is it running?`);
      }
      if (response.ok) return response;
      const retryAfterS = retryAfterOf(response);
      if ((response.status === 429 || response.status === 503) && retryAfterS !== undefined && attempt < retries && retryAfterS <= maxRetryWaitS) {
        await response.body?.cancel();
        await wait(retryAfterS * 1000, request.options?.signal);
        continue;
      }
      throw await errorOf(request, response, retryAfterS);
    }
  }

  async function errorOf(request: Request, response: FetchResponse, retryAfterS: number | undefined): Promise<ApiError> {
    const body: unknown = await response.json().catch(() => undefined);
    if (body !== undefined) options.check?.(request.operation, response.status, body);
    if (isErrorBody(body)) return new ApiError(response.status, body.error.code, body.error.message, retryAfterS);
    return new ApiError(response.status, `http_${response.status}`, `${request.method} ${request.path}: HTTP ${response.status}${response.statusText ? ` ${response.statusText}` : ''}`, retryAfterS);
  }

  async function json<T>(request: Request): Promise<T> {
    const response = await send(request);
    return read<T>(request, response);
  }

  async function read<T>(request: Request, response: FetchResponse): Promise<T> {
    let body: unknown;
    try {
      body = await response.json();
    } catch {
      throw new ApiError(response.status, 'bad_response', `${request.method} ${request.path}: the answer is not JSON`);
    }
    if (options.check) {
      try {
        options.check(request.operation, response.status, body);
      } catch (error) {
        throw new ApiError(response.status, 'bad_response', `${request.method} ${request.path}: ${(error as Error).message}`);
      }
    }
    return body as T;
  }

  async function bytes(request: Request): Promise<Uint8Array> {
    return new Uint8Array(await (await send(request)).arrayBuffer());
  }

  const listQuery = (query: ListQuery): string =>
    queryString({
      skeleton: query.skeleton || undefined,
      sort: query.sort,
      limit: query.limit,
      cursor: query.cursor || undefined,
      flagged: query.flagged ? 'include' : undefined,
    });
  const limitQuery = (query: { limit?: number } | undefined): string => queryString({ limit: query?.limit });

  const client: ApiClient = {
    baseUrl: base,
    withToken: (token) => createApiClient({ ...options, token }),

    health: (o) => json({ operation: 'getHealth', method: 'GET', path: '/api/health', options: o }),
    stats: (o) => json({ operation: 'getStats', method: 'GET', path: '/api/stats', options: o }),

    createRater: (body, o) => json({ operation: 'createRater', method: 'POST', path: '/api/raters', ...(body ? { body } : {}), auth: false, options: o }),
    ownProfile: (o) => json({ operation: 'getOwnProfile', method: 'GET', path: '/api/raters/me', options: o }),
    setDisplayName: (displayName, o) => json({ operation: 'updateOwnProfile', method: 'PATCH', path: '/api/raters/me', body: { displayName }, options: o }),
    leaderboards: (query, o) => json({ operation: 'getLeaderboards', method: 'GET', path: '/api/leaderboards', query: limitQuery(query), options: o }),

    listSolutions: (query = {}, o) => json({ operation: 'listSolutions', method: 'GET', path: '/api/solutions', query: listQuery(query), options: o }),
    async *eachSolution(query = {}, o) {
      let cursor: string | null = null;
      do {
        const page: SolutionList = await client.listSolutions({ limit: 100, ...query, ...(cursor !== null ? { cursor } : {}) }, o);
        yield* page.items;
        cursor = page.nextCursor;
      } while (cursor !== null);
    },
    solution: (id, o) => json({ operation: 'getSolution', method: 'GET', path: `/api/solutions/${segment(id)}`, options: o }),
    cycle: (id, o) => json({ operation: 'getCycle', method: 'GET', path: `/api/solutions/${segment(id)}/cycle`, options: o }),
    clip: (id, o) => bytes({ operation: 'getClip', method: 'GET', path: `/api/solutions/${segment(id)}/clip`, options: o }),
    genome: (id, o) => bytes({ operation: 'getGenome', method: 'GET', path: `/api/solutions/${segment(id)}/genome`, options: o }),
    upload: (body, o) => json({ operation: 'uploadSolution', method: 'POST', path: '/api/solutions', body, options: o }),

    async requestTask(o?: CallOptions & { ahead?: boolean; pairs?: boolean }): Promise<never> {
      const query = [o?.ahead ? 'ahead=1' : '', o?.pairs ? 'pairs=1' : ''].filter(Boolean).join('&') || undefined;
      const request: Request = { operation: 'requestTask', method: 'POST', path: '/api/tasks', query, options: o };
      const response = await send(request);
      if (response.status === 204) return null as never;
      return read<TaskAssignment>(request, response) as Promise<never>;
    },
    async releaseTask(taskId, o) {
      const request: Request = { operation: 'releaseTask', method: 'POST', path: `/api/tasks/${segment(taskId)}/release`, options: o };
      await (await send(request)).body?.cancel();
    },
    rate: (taskId: number, vote: VoteBody, o?: CallOptions): Promise<never> =>
      json({ operation: 'rateTask', method: 'POST', path: `/api/tasks/${segment(taskId)}/rating`, body: vote, options: o }),

    async newestCritic(o) {
      try {
        return await json<CriticReport>({ operation: 'getCritic', method: 'GET', path: '/api/critic', options: o });
      } catch (error) {
        if (error instanceof ApiError && error.status === 404) return null;
        throw error;
      }
    },
    critic: (id, o) => json({ operation: 'getCriticById', method: 'GET', path: `/api/critic/${segment(id)}`, options: o }),
    criticStatus: (o) => json({ operation: 'getCriticStatus', method: 'GET', path: '/api/critic/status', options: o }),

    admin: {
      retrainCritic: (o) => json({ operation: 'retrainCritic', method: 'POST', path: '/api/admin/critic/retrain', options: { timeoutMs: 30 * 60_000, ...o } }),
      refitReliability: (o) => json({ operation: 'refitReliability', method: 'POST', path: '/api/admin/reliability/refit', options: o }),
      refitComparisons: (o) => json({ operation: 'refitComparisons', method: 'POST', path: '/api/admin/comparisons/refit', options: o }),
      setGold: (id, label, o) => json({ operation: 'markGold', method: 'POST', path: `/api/admin/solutions/${segment(id)}/gold`, body: { label }, options: o }),
      setHidden: (id, hidden, o) => json({ operation: 'setHidden', method: 'POST', path: `/api/admin/solutions/${segment(id)}/hidden`, body: { hidden }, options: o }),
      setBanned: (raterId, banned, o) => json({ operation: 'banRater', method: 'POST', path: `/api/admin/raters/${segment(raterId)}/ban`, body: { banned }, options: o }),
      log: (query, o) => json({ operation: 'adminLog', method: 'GET', path: '/api/admin/log', query: limitQuery(query), options: o }),
    },

    urls: {
      genome: (id) => `${base}/api/solutions/${segment(id)}/genome`,
      clip: (id) => `${base}/api/solutions/${segment(id)}/clip`,
      poster: (id) => `${base}/api/solutions/${segment(id)}/poster.png`,
      animation: (id, format, cycle = 'whole') => `${base}/api/solutions/${segment(id)}/animation.${format}${cycle === 'whole' ? '' : `?cycle=${cycle}`}`,
    },
  };
  return client;
}
