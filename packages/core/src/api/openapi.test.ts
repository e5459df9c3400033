import { describe, expect, it } from 'vitest';
import { routeErrors } from './answers.js';
import { ERROR_CODES } from './errors.js';
import { openApiDocument } from './openapi.js';
import { CURSOR_PATTERN, FLOAT32_BASE64_PATTERN } from './requests.js';
import { apiRoutes, openApiPath, type RouteSpec } from './routes.js';

type Operation = { operationId: string; parameters?: { name: string; in: string; required: boolean; schema: Record<string, unknown> }[]; responses: Record<string, { content?: Record<string, { schema: Record<string, unknown> }> }>; requestBody?: unknown };

const document = openApiDocument({ version: '9.9.9' }) as { info: { version: string }; paths: Record<string, Record<string, Operation>>; components: { schemas: Record<string, unknown> } };
const routes = Object.entries(apiRoutes) as [string, RouteSpec][];

describe('the OpenAPI document made from the contract', () => {
  it('has every route once, under its OpenAPI path and method, with its operation id', () => {
    const operations = Object.entries(document.paths).flatMap(([path, methods]) => Object.entries(methods).map(([method, op]) => `${method} ${path} ${op.operationId}`));
    expect(operations.sort()).toEqual(routes.map(([id, route]) => `${route.method} ${openApiPath(route.path)} ${id}`).sort());
    expect(document.info.version).toBe('9.9.9');
  });

  it('documents every error status a route can give, each with the error body and its codes', () => {
    for (const [id, route] of routes) {
      const responses = document.paths[openApiPath(route.path)]![route.method]!.responses;
      for (const status of ['429', '500']) expect(responses[status], `${id} ${status}`).toBeDefined();
      if (route.auth === 'rater' || route.auth === 'activeRater' || route.auth === 'admin') expect(responses['401'], `${id} 401`).toBeDefined();
      if (route.body) for (const status of ['400', '413', '415']) expect(responses[status], `${id} ${status}`).toBeDefined();
      if (route.params) expect(responses['404'], `${id} 404`).toBeDefined();
      for (const [status, error] of Object.entries(routeErrors(route))) {
        expect(responses[status]!.content!['application/json']!.schema).toEqual({ $ref: '#/components/schemas/Error' });
        for (const code of error.codes) expect(ERROR_CODES).toContain(code);
      }
    }
  });

  it('documents the constraints the server enforces on parameters', () => {
    const list = document.paths['/api/solutions']!.get!.parameters!;
    expect(list.find((p) => p.name === 'limit')).toMatchObject({ in: 'query', required: false, schema: { type: 'integer', minimum: 1, maximum: 100, default: 20 } });
    expect(list.find((p) => p.name === 'sort')!.schema).toMatchObject({ enum: ['rating', 'fitness', 'recent', 'comparison'] });
    expect(list.find((p) => p.name === 'skeleton')!.schema).toMatchObject({ minLength: 1, maxLength: 100 });
    const solution = document.paths['/api/solutions/{id}']!.get!.parameters!;
    expect(solution).toEqual([expect.objectContaining({ name: 'id', in: 'path', required: true, schema: { type: 'integer', minimum: 1, maximum: 999_999_999_999_999 } })]);
    const upload = document.components.schemas.Upload as { properties: Record<string, Record<string, unknown>>; required: string[] };
    expect(upload.properties.genome).toMatchObject({ minLength: 8, pattern: FLOAT32_BASE64_PATTERN.source });
    expect(list.find((p) => p.name === 'cursor')!.schema).toMatchObject({ maxLength: 200, pattern: CURSOR_PATTERN.source });
    expect(upload.properties.config).toEqual({ $ref: '#/components/schemas/ExperimentConfig' });
    expect(upload.required.sort()).toEqual(['config', 'fitness', 'genome']);
  });

  it('refers only to schemas it defines', () => {
    const refs = [...JSON.stringify(document).matchAll(/"\$ref":"#\/components\/schemas\/([^"]+)"/g)].map((m) => m[1]!);
    expect(refs.length).toBeGreaterThan(20);
    for (const name of new Set(refs)) expect(document.components.schemas, name).toHaveProperty(name);
    expect(JSON.stringify(document)).not.toContain('#/$defs/');
  });
});
