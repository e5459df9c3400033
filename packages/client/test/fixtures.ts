import { encodeClip, type ClipWorld } from '@crowdanim/core/clip';
import {
  builtInSkeletons,
  CRITIC_FORMAT_VERSION,
  criticLayout,
  encodeGenome,
  FEATURE_COUNT,
  FEATURE_VERSION,
  type CriticModel,
  type CriticReport,
  type CriticStatus,
} from '@crowdanim/core/schema';

export const WALKER = builtInSkeletons['walker-v1']!;

/** A walker clip whose pelvis moves 0.1 m forward per frame (so frame f is at distance f / 10 m). */
export function walkerClip(frames = 30, fps = 30): Uint8Array {
  const names = WALKER.bodies.map((b) => b.name);
  const flat: number[] = [];
  for (let f = 0; f < frames; f++) {
    for (const body of WALKER.bodies) flat.push(body.position.x + f * 0.1, body.position.y, 0.01 * f);
  }
  return encodeClip(WALKER.id, names, fps, flat, frames);
}

/**
 * A walker clip that walks in place of a real one: the legs swing in
 * antiphase with a 0.8 s period while the pelvis moves at 1.2 m/s, so it has
 * a gait cycle of 0.8 s and a stride of 0.96 m (core's findCycle).
 */
export function walkingClip(seconds = 6, fps = 30): Uint8Array {
  const names = WALKER.bodies.map((b) => b.name);
  const flat: number[] = [];
  for (let f = 0; f <= seconds * fps; f++) {
    const a = (2 * Math.PI * f) / (0.8 * fps);
    const angle: Record<string, number> = { thigh_left: 0.4 * Math.sin(a), shin_left: 0.2 * Math.sin(a), thigh_right: -0.4 * Math.sin(a), shin_right: -0.2 * Math.sin(a) };
    for (const body of WALKER.bodies) flat.push(body.position.x + (1.2 * f) / fps, body.position.y, angle[body.name] ?? 0);
  }
  return encodeClip(WALKER.id, names, fps, flat, seconds * fps + 1);
}

/**
 * A walker clip in a world (version 2): frame f puts the walker's spawn pose
 * at pelvis x = x(f) and lifted by lift(f) m (its lowest body then
 * `lift(f)` above where it stood at the start).
 */
export function walkerWorldClip(world: ClipWorld, frames: number, x: (f: number) => number, lift: (f: number) => number = () => 0, fps = 30): Uint8Array {
  const names = WALKER.bodies.map((b) => b.name);
  const pelvisX = WALKER.bodies.find((b) => b.name === WALKER.pelvis)!.position.x;
  const flat: number[] = [];
  for (let f = 0; f < frames; f++) {
    for (const body of WALKER.bodies) flat.push(body.position.x - pelvisX + x(f), body.position.y + lift(f), 0);
  }
  return encodeClip(WALKER.id, names, fps, flat, frames, world);
}

export interface FakeResponse {
  status: number;
  body?: unknown;
  bytes?: Uint8Array;
}

export type Route = (request: { method: string; path: string; body: unknown; headers: Record<string, string> }) => FakeResponse | undefined;

/** A fetch that answers like the server's contract; records each request. */
export function fakeFetch(route: Route) {
  const requests: { method: string; path: string; body: unknown; headers: Record<string, string> }[] = [];
  const fetch = async (input: string | URL | Request, init?: RequestInit): Promise<Response> => {
    const url = typeof input === 'string' ? input : input instanceof URL ? input.href : input.url;
    const method = (init?.method ?? 'GET').toUpperCase();
    const headers = { ...((init?.headers as Record<string, string> | undefined) ?? {}) };
    const body = typeof init?.body === 'string' ? (JSON.parse(init.body) as unknown) : undefined;
    const request = { method, path: url, body, headers };
    requests.push(request);
    const answer = route(request) ?? { status: 404, body: { error: { code: 'not_found', message: `no route ${method} ${url}` } } };
    if (answer.bytes) return new Response(answer.bytes as Uint8Array<ArrayBuffer>, { status: answer.status, headers: { 'Content-Type': 'application/octet-stream' } });
    if (answer.status === 204) return new Response(null, { status: 204 });
    return new Response(JSON.stringify(answer.body ?? {}), { status: answer.status, headers: { 'Content-Type': 'application/json' } });
  };
  return { fetch, requests };
}

/** A valid critic model (core's criticModelSchema): no hidden layer, small weights. */
export function criticModel(id = 'critic-3'): CriticModel {
  const length = criticLayout({ hidden: [] }).genomeLength;
  const weights = new Float32Array(length).map((_, i) => ((i % 7) - 3) / 100);
  return {
    format: CRITIC_FORMAT_VERSION,
    featureVersion: FEATURE_VERSION,
    id,
    hidden: [],
    mean: Array.from({ length: FEATURE_COUNT }, () => 0),
    scale: Array.from({ length: FEATURE_COUNT }, () => 1),
    weights: encodeGenome(weights),
  };
}

/** GET /api/critic's answer for critic `id`, trained `ageMs` ago. */
export function criticReport(id = 3, ageMs = 4 * 60_000 + 5_000): Omit<CriticReport, 'model'> & { model: CriticModel } {
  return {
    id,
    createdAt: new Date(Date.now() - ageMs).toISOString(),
    ratings: 240,
    solutions: 31,
    metrics: { auc: 0.853, accuracy: 0.78, trainSamples: 25, heldOutSamples: 31, folds: 5 },
    model: criticModel(`critic-${id}`),
  };
}

/** GET /api/critic/status's answer; `critic` null before the first one. */
export function criticStatus(critic: ReturnType<typeof criticReport> | null, retrain: Partial<CriticStatus['retrain']> = {}): CriticStatus {
  const summary = critic ? (({ model: _model, ...rest }) => rest)(critic) : null;
  return {
    critic: summary,
    retrain: {
      enabled: true,
      everyRatings: 200,
      minSolutions: 30,
      minVotes: 3,
      labelledSolutions: critic ? 31 : 18,
      ratingsSinceLast: critic ? 143 : 50,
      solutionsNeeded: critic ? 0 : 12,
      ratingsNeeded: critic ? 57 : 150,
      running: false,
      ...retrain,
    },
    lastTraining: null,
  };
}
