/**
 * Holds every answer the API tests get to the contract: each response of an
 * app made by makeApp is checked, as it is sent, against the OpenAPI
 * document the server serves (ajv, JSON Schema 2020-12: the generated
 * schemas themselves) and against core's zod schemas (checkResponse). A
 * status the route does not document, an error code its status does not
 * list, a media type it does not name, or a body that breaks the schema is
 * a violation; contract-setup.ts fails the test that caused it.
 */
import { Ajv2020, type ValidateFunction } from 'ajv/dist/2020.js';
import addFormatsModule from 'ajv-formats';
import { apiRoutes, checkResponse, findOperation, openApiPath, type OperationId } from '@crowdanim/core/api';
import type { Request, Response } from 'express';
import { openApiDocument } from '../openapi/document.js';
import type { CrowdApp } from '../http/app.js';

type Json = Record<string, unknown>;

const violations: string[] = [];
const answered = new Set<OperationId>();

/** The operations answered in this test file so far (whatever the status). */
export const answeredOperations = (): ReadonlySet<OperationId> => answered;

/** The violations since the last call (and forgets them). */
export function takeContractViolations(): string[] {
  return violations.splice(0, violations.length);
}

const document = openApiDocument() as Json & { paths: Record<string, Record<string, { responses: Record<string, { content?: Record<string, unknown> }> }>> };
// ajv-formats is CommonJS: its default export arrives as the module object under NodeNext.
const addFormats = ((addFormatsModule as unknown as { default?: typeof addFormatsModule }).default ?? addFormatsModule) as unknown as (ajv: Ajv2020) => void;
const ajv = new Ajv2020({ strict: false });
addFormats(ajv);
ajv.addSchema({ ...document, $id: 'crowdanim-openapi' });
const validators = new Map<string, ValidateFunction>();

const pointer = (...parts: string[]): string => parts.map((p) => p.replace(/~/g, '~0').replace(/\//g, '~1')).join('/');

function validatorFor(operation: OperationId, status: number): ValidateFunction {
  const route = apiRoutes[operation];
  const key = `${operation} ${status}`;
  let validate = validators.get(key);
  if (!validate) {
    validate = ajv.compile({ $ref: `crowdanim-openapi#/${pointer('paths', openApiPath(route.path), route.method, 'responses', String(status), 'content', 'application/json', 'schema')}` });
    validators.set(key, validate);
  }
  return validate;
}

function check(req: Request, res: Response, body: Buffer): void {
  if (req.method === 'OPTIONS') return;
  const path = req.originalUrl.split('?')[0]!;
  const operation = findOperation(req.method, path);
  if (!operation) return; // 404 for no such endpoint, 405 for a method a path does not serve: not a route's answer
  answered.add(operation);
  const route = apiRoutes[operation];
  const status = res.statusCode;
  const where = `${req.method} ${path} -> ${status}`;
  const documented = document.paths[openApiPath(route.path)]?.[route.method]?.responses[String(status)];
  if (!documented) {
    violations.push(`${where}: ${operation} does not document ${status}`);
    return;
  }
  const mediaType = String(res.getHeader('Content-Type') ?? '').split(';')[0]!.trim();
  if (!documented.content) {
    if (body.length > 0) violations.push(`${where}: documented without a body, answered ${body.length} bytes`);
    return;
  }
  if (req.method === 'HEAD') return;
  if (!(mediaType in documented.content)) {
    violations.push(`${where}: media type ${mediaType || '(none)'} is not among the documented ${Object.keys(documented.content).join(', ')}`);
    return;
  }
  if (mediaType !== 'application/json') return;
  let parsed: unknown;
  try {
    parsed = JSON.parse(body.toString('utf8'));
  } catch {
    violations.push(`${where}: the body is not JSON`);
    return;
  }
  const validate = validatorFor(operation, status);
  if (!validate(parsed)) violations.push(`${where}: against the OpenAPI document: ${ajv.errorsText(validate.errors, { separator: '; ' })}`);
  try {
    checkResponse(operation, status, parsed);
  } catch (error) {
    violations.push(`${where}: against core's schemas: ${(error as Error).message}`);
  }
}

/** Checks every answer of `app` (its response prototype records what is written and checks it at the end). */
export function checkAnswersAgainstContract(app: CrowdApp): void {
  const proto = app.response as Response & { write: Response['write']; end: Response['end'] };
  const write = proto.write;
  const end = proto.end;
  const chunks = new WeakMap<Response, Buffer[]>();
  const keep = (res: Response, chunk: unknown, encoding: unknown) => {
    if (chunk === undefined || chunk === null || typeof chunk === 'function') return;
    const list = chunks.get(res) ?? [];
    list.push(Buffer.isBuffer(chunk) ? chunk : Buffer.from(chunk as string, typeof encoding === 'string' ? (encoding as BufferEncoding) : 'utf8'));
    chunks.set(res, list);
  };
  proto.write = function (this: Response, chunk: unknown, ...rest: unknown[]) {
    keep(this, chunk, rest[0]);
    return (write as (...args: unknown[]) => boolean).call(this, chunk, ...rest);
  } as Response['write'];
  proto.end = function (this: Response, chunk?: unknown, ...rest: unknown[]) {
    keep(this, chunk, rest[0]);
    check(this.req, this, Buffer.concat(chunks.get(this) ?? []));
    return (end as (...args: unknown[]) => Response).call(this, chunk, ...rest);
  } as Response['end'];
}
