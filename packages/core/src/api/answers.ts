import { formatZodIssues } from '../validation/format-issues.js';
import { errorBodySchema, type ErrorCode } from './errors.js';
import { apiRoutes, ROUTE_LIMIT_NAMES, type OperationId, type RouteSpec } from './routes.js';

/**
 * Every answer a route can give, from routes.ts: its own, and the ones its
 * traits bring (rate limits, authentication, a JSON body, path parameters).
 * openapi.ts documents them; checkResponse holds an answer to them.
 */

/** What a route may answer besides its own answers, from its traits. */
export function commonErrors(route: RouteSpec): Record<number, { description: string; codes: ErrorCode[] }> {
  const errors: Record<number, { description: string; codes: ErrorCode[] }> = {};
  const add = (status: number, description: string, codes: ErrorCode[]) => {
    const known = errors[status];
    errors[status] = known ? { description: `${known.description}; ${description}`, codes: [...new Set([...known.codes, ...codes])] } : { description, codes };
  };
  if (route.body) {
    add(400, 'malformed JSON, or a body the schema refuses (the message names the field)', ['invalid_json', 'invalid_request']);
    add(413, 'body too large', ['payload_too_large']);
    add(415, 'a content encoding or charset the server does not read (send UTF-8 JSON)', ['unsupported_media_type']);
  }
  if (route.query) add(400, 'a query parameter the schema refuses (the message names it)', ['invalid_request']);
  if (route.params) add(404, 'a path parameter that names nothing', ['not_found']);
  if (route.auth === 'rater' || route.auth === 'activeRater') add(401, 'no or unknown token', ['unauthorized']);
  if (route.auth === 'activeRater') add(403, 'the rater is banned', ['banned']);
  if (route.auth === 'admin') {
    add(401, 'no or unknown token', ['unauthorized']);
    add(403, 'a rater token, or admin actions are off (no CROWDANIM_ADMIN_TOKEN)', ['forbidden', 'admin_disabled']);
  }
  add(429, `rate limit reached (per IP address${route.auth === 'rater' || route.auth === 'activeRater' ? ', per rater' : ''}${route.limit ? `, ${ROUTE_LIMIT_NAMES[route.limit]}` : ''}); see Retry-After`, ['rate_limited']);
  add(500, 'a fault of the server (logged; the message says nothing more)', ['internal']);
  add(503, 'the database cannot be reached right now (PostgreSQL restarting, the network down): nothing was changed that was not acknowledged; see Retry-After', ['database_unavailable']);
  return errors;
}

/** Every answer a route can give: its successes, its own errors and the common ones, each error status with the codes it carries. */
export function routeResponses(route: RouteSpec): Record<number, { codes?: ErrorCode[] }> {
  const out: Record<number, { codes?: ErrorCode[] }> = {};
  for (const status of Object.keys(route.success)) out[Number(status)] = {};
  const errors = routeErrors(route);
  for (const [status, error] of Object.entries(errors)) out[Number(status)] = { codes: error.codes };
  return out;
}

export function routeErrors(route: RouteSpec): Record<number, { description: string; codes: ErrorCode[] }> {
  const errors = commonErrors(route);
  for (const [status, own] of Object.entries(route.errors ?? {})) {
    const known = errors[Number(status)];
    errors[Number(status)] = known
      ? { description: `${own.description}; ${known.description}`, codes: [...new Set([...own.codes, ...known.codes])] }
      : { description: own.description, codes: [...own.codes] };
  }
  return errors;
}


const routeMatchers = (Object.entries(apiRoutes) as [OperationId, RouteSpec][]).map(([operation, route]) => ({
  operation,
  method: route.method.toUpperCase(),
  pattern: new RegExp(`^${route.path.replace(/[.]/g, '\\.').replace(/:[A-Za-z]+/g, '[^/]+')}$`),
  // A literal segment beats a parameter (/api/critic/status before /api/critic/:id).
  parameters: (route.path.match(/:/g) ?? []).length,
}));
routeMatchers.sort((a, b) => a.parameters - b.parameters);

/** The operation a request names (method and path without the query), if any. */
export function findOperation(method: string, pathname: string): OperationId | undefined {
  const upper = method.toUpperCase() === 'HEAD' ? 'GET' : method.toUpperCase();
  return routeMatchers.find((m) => m.method === upper && m.pattern.test(pathname))?.operation;
}

/**
 * Holds a JSON answer to the contract: a documented status, a body of the
 * route's schema (success) or the error body with one of the codes that
 * status carries. Throws an Error that says what is off.
 */
export function checkResponse(operation: OperationId, status: number, body: unknown): void {
  const route: RouteSpec = apiRoutes[operation];
  const success = route.success[status];
  if (success) {
    // A media type of its own (a clip, a PNG, the tfjs model.json): the document says what it is, no zod schema does.
    if (!('schema' in success)) return;
    const parsed = success.schema.safeParse(body);
    if (!parsed.success) throw new Error(`${operation} ${status}: ${formatZodIssues(parsed.error, { max: 5 })}`);
    return;
  }
  const error = routeErrors(route)[status];
  if (!error) throw new Error(`${operation} is not documented to answer ${status}`);
  const parsed = errorBodySchema.safeParse(body);
  if (!parsed.success) throw new Error(`${operation} ${status}: not the error body (${formatZodIssues(parsed.error, { max: 5 })})`);
  if (!error.codes.includes(parsed.data.error.code)) throw new Error(`${operation} ${status}: code ${parsed.data.error.code} is not among the documented ${error.codes.join(', ')}`);
}
