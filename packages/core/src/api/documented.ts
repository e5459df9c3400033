import type { z } from 'zod';

/**
 * What the OpenAPI document says a schema takes, where zod's JSON Schema of
 * it would be less exact: a path or query parameter that arrives as text
 * but means an integer in a range, an ExperimentConfig kept opaque in the
 * response schemas (the document refers to core's full JSON Schema of it).
 * openapi.ts applies these through z.toJSONSchema's `override`.
 */
const documentedAs = new WeakMap<z.ZodType, Record<string, unknown>>();

export function documented<S extends z.ZodType>(schema: S, jsonSchema: Record<string, unknown>): S {
  documentedAs.set(schema, jsonSchema);
  return schema;
}

export function documentationOf(schema: z.ZodType): Record<string, unknown> | undefined {
  return documentedAs.get(schema);
}
