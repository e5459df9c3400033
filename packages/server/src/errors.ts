import { ApiError as ContractError } from '@crowdanim/core/api-client';

/**
 * The one error type the server's layers throw for an expected failure:
 * core's ApiError (what the clients read back), with the response headers
 * that go with it. The error middleware turns it into
 * `{ error: { code, message } }` with its status; anything else becomes a
 * 500 `internal` without details.
 */
export class ApiError extends ContractError {
  constructor(
    status: number,
    code: string,
    message: string,
    /** Extra response headers, e.g. Retry-After. */
    readonly headers: Readonly<Record<string, string>> = {},
  ) {
    super(status, code, message, headers['Retry-After'] === undefined ? undefined : Number(headers['Retry-After']));
  }
}

export const badRequest = (message: string) => new ApiError(400, 'invalid_request', message);
export const unauthorized = (message = 'a valid "Authorization: Bearer <token>" header is required (POST /api/raters gives one)') =>
  new ApiError(401, 'unauthorized', message);
export const forbidden = (message: string) => new ApiError(403, 'forbidden', message);
export const notFound = (message: string) => new ApiError(404, 'not_found', message);
export const conflict = (code: string, message: string) => new ApiError(409, code, message);
export const unprocessable = (code: string, message: string) => new ApiError(422, code, message);
export const unavailable = (code: string, message: string, retryAfterS = 5) =>
  new ApiError(503, code, message, { 'Retry-After': String(retryAfterS) });
