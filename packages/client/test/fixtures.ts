import { encodeClip } from '@crowdanim/core/clip';
import { builtInSkeletons } from '@crowdanim/core/schema';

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
