import { z } from 'zod';
import { experimentConfigJsonSchema } from '../config/experiment.js';
import { documentationOf } from './documented.js';
import { routeErrors } from './answers.js';
import { ERROR_CODES, type ErrorCode } from './errors.js';
import { apiRoutes, openApiPath, type RouteSpec } from './routes.js';

type Json = Record<string, unknown>;

export interface OpenApiOptions {
  /** The server's version (info.version). */
  version: string;
}

/**
 * JSON Schemas of zod schemas for one document: named schemas (`.meta({ id })`)
 * go to components.schemas once and are referred to by $ref; documented()
 * schemas take what they document.
 */
class SchemaWriter {
  readonly components: Record<string, Json> = {};

  write(schema: z.ZodType, io: 'input' | 'output'): Json {
    const json = z.toJSONSchema(schema, {
      io,
      target: 'draft-2020-12',
      unrepresentable: 'any',
      override: (ctx) => {
        const documentation = documentationOf(ctx.zodSchema as unknown as z.ZodType);
        if (!documentation) return;
        for (const key of Object.keys(ctx.jsonSchema)) delete (ctx.jsonSchema as Json)[key];
        Object.assign(ctx.jsonSchema, documentation);
      },
    }) as Json;
    const { $schema: _dialect, $defs, ...rest } = json;
    for (const [name, definition] of Object.entries(($defs ?? {}) as Record<string, Json>)) this.add(name, retarget(definition));
    return retarget(rest);
  }

  private add(name: string, definition: Json): void {
    const existing = this.components[name];
    if (existing && JSON.stringify(existing) !== JSON.stringify(definition)) {
      throw new Error(`two different schemas are named ${name} (one as a request, one as a response?): give one another id`);
    }
    this.components[name] = definition;
  }
}

/** $refs into $defs point into components.schemas instead. */
function retarget(json: Json): Json {
  return JSON.parse(JSON.stringify(json).replaceAll('"#/$defs/', '"#/components/schemas/')) as Json;
}

const errorContent = { 'application/json': { schema: { $ref: '#/components/schemas/Error' } } };

function describeCodes(description: string, codes: readonly ErrorCode[]): Json {
  return { description: `${description} (code: ${codes.join(', ')})`, content: errorContent };
}

const retryAfterHeader = { 'Retry-After': { description: 'seconds to wait before trying again', schema: { type: 'integer', minimum: 0 } } };

function parameters(writer: SchemaWriter, where: 'path' | 'query', schema: z.ZodObject | undefined): Json[] {
  if (!schema) return [];
  return Object.entries(schema.shape).map(([name, property]) => {
    const json = writer.write(property as z.ZodType, 'input');
    const { description, ...rest } = json;
    const optional = (property as z.ZodType).safeParse(undefined).success;
    return {
      name,
      in: where,
      required: where === 'path' || !optional,
      ...(description ? { description } : {}),
      schema: rest,
    };
  });
}

function operation(writer: SchemaWriter, operationId: string, route: RouteSpec): Json {
  const responses: Json = {};
  for (const [status, success] of Object.entries(route.success)) {
    if ('schema' in success) responses[status] = { description: success.description, content: { 'application/json': { schema: writer.write(success.schema, 'output') }, ...(success.also ?? {}) } };
    else if ('content' in success) responses[status] = { description: success.description, content: success.content };
    else responses[status] = { description: success.description };
  }
  for (const [status, error] of Object.entries(routeErrors(route))) {
    const response = describeCodes(error.description, error.codes);
    if (Number(status) === 429 || Number(status) === 503 || route.retryAfter?.includes(Number(status))) response.headers = retryAfterHeader;
    responses[status] = response;
  }
  const security = route.auth === 'rater' || route.auth === 'activeRater' ? [{ bearer: [] }] : route.auth === 'admin' ? [{ admin: [] }] : route.auth === 'optionalRater' ? [{}, { bearer: [] }] : undefined;
  return {
    operationId,
    summary: route.summary,
    ...(security ? { security } : {}),
    ...(route.params || route.query ? { parameters: [...parameters(writer, 'path', route.params), ...parameters(writer, 'query', route.query)] } : {}),
    ...(route.body ? { requestBody: { required: !route.bodyOptional, content: { 'application/json': { schema: writer.write(route.body, 'input') } } } } : {}),
    responses,
  };
}

/**
 * The OpenAPI 3.1 document of the HTTP API, made from routes.ts and the zod
 * schemas it names: nothing in it is written by hand.
 */
export function openApiDocument(options: OpenApiOptions): Json {
  const writer = new SchemaWriter();
  const paths: Record<string, Json> = {};
  for (const [operationId, route] of Object.entries(apiRoutes) as [string, RouteSpec][]) {
    const path = openApiPath(route.path);
    paths[path] = { ...(paths[path] ?? {}), [route.method]: operation(writer, operationId, route) };
  }
  const { $schema: _dialect, ...config } = experimentConfigJsonSchema() as Json;
  return {
    openapi: '3.1.0',
    jsonSchemaDialect: 'https://json-schema.org/draft/2020-12/schema',
    info: {
      title: 'crowdanim crowd server',
      version: options.version,
      description:
        'Stores solutions (re-simulated and verified on upload), hands out rating tasks, records votes and aggregates them. Errors are `{ error: { code, message } }`; every route may answer 429 and 503 (with Retry-After) and 500. A method a path does not serve answers 405 with an Allow header.',
    },
    servers: [{ url: '/' }],
    components: {
      securitySchemes: {
        bearer: { type: 'http', scheme: 'bearer', description: 'the token from POST /api/raters' },
        admin: { type: 'http', scheme: 'bearer', description: "the server's CROWDANIM_ADMIN_TOKEN" },
      },
      schemas: {
        ...writer.components,
        Error: {
          type: 'object',
          required: ['error'],
          additionalProperties: false,
          properties: {
            error: {
              type: 'object',
              required: ['code', 'message'],
              additionalProperties: false,
              properties: { code: { type: 'string', enum: [...ERROR_CODES] }, message: { type: 'string' } },
            },
          },
        },
        ExperimentConfig: config,
      },
    },
    paths,
  };
}
