/**
 * The parameters of each registered optimiser as form fields, read from the
 * optimiser's own paramsSchema (through its JSON Schema), so that a user
 * interface can offer an optimiser registered after it was written.
 *
 * An optimiser describes its parameters with zod metadata:
 * `.meta({ title, description })` on each one gives the field's label and
 * help text; bounds and defaults come from the schema itself. A
 * `.meta({ title })` on the params object names the optimiser.
 *
 * Light: zod and the registry only (the registry's optimisers import neither
 * tfjs nor planck), so it is part of the `@crowdanim/core/schema` entry point.
 */
import { z } from 'zod';
import { optimizers, type AnyOptimizer } from './registry.js';

export type OptimizerParamKind = 'number' | 'integer' | 'boolean' | 'enum';
export type OptimizerParamValue = number | string | boolean;

/** One optimiser parameter, as a form shows it. Bounds are absent when the schema sets none. */
export interface OptimizerParamField {
  /** The key in `optimizer.params`. */
  name: string;
  /** The schema's title, or else the name split into words ("tournamentSize" -> "Tournament size"). */
  label: string;
  /** The schema's description: what the parameter does. */
  description?: string;
  kind: OptimizerParamKind;
  /** Inclusive bounds (JSON Schema minimum, maximum). */
  min?: number;
  max?: number;
  /** Exclusive bounds (JSON Schema exclusiveMinimum, exclusiveMaximum). */
  exclusiveMin?: number;
  exclusiveMax?: number;
  /** The value used when the parameter is left out. */
  default?: OptimizerParamValue;
  /** The allowed values of an `enum` parameter. */
  options?: readonly OptimizerParamValue[];
}

export interface OptimizerSummary {
  id: string;
  /** A short name: the params schema's title, else the reference's leading phrase, else the id. */
  label: string;
  /** The one-line reference the optimiser carries (method and paper). */
  reference: string;
}

/** The subset of a JSON Schema node this module reads. */
export interface JsonSchemaNode {
  type?: unknown;
  title?: unknown;
  description?: unknown;
  minimum?: unknown;
  maximum?: unknown;
  exclusiveMinimum?: unknown;
  exclusiveMaximum?: unknown;
  default?: unknown;
  enum?: unknown;
  const?: unknown;
  anyOf?: unknown;
  oneOf?: unknown;
  properties?: unknown;
}

export const isJsonSchemaNode = (value: unknown): value is JsonSchemaNode => isNode(value);
const isNode = (value: unknown): value is JsonSchemaNode => value !== null && typeof value === 'object' && !Array.isArray(value);
const isParamValue = (value: unknown): value is OptimizerParamValue =>
  typeof value === 'string' || typeof value === 'boolean' || (typeof value === 'number' && Number.isFinite(value));
const text = (value: unknown): string | undefined => (typeof value === 'string' && value.trim() !== '' ? value.trim() : undefined);

/**
 * A bound worth showing. zod writes the safe-integer limits as the bounds of
 * every `.int()`, which say nothing to a user.
 */
const bound = (value: unknown): number | undefined =>
  typeof value === 'number' && Number.isFinite(value) && Math.abs(value) < Number.MAX_SAFE_INTEGER ? value : undefined;

/** "tournamentSize" -> "Tournament size", "sigma_init" -> "Sigma init"; all-capital words ("CR", "ES") are kept. */
export function labelFromName(name: string): string {
  const words = name
    .replace(/[_-]+/g, ' ')
    .replace(/([a-z\d])([A-Z])/g, '$1 $2')
    .replace(/([A-Z]+)([A-Z][a-z])/g, '$1 $2')
    .trim()
    .split(/\s+/)
    .filter(Boolean);
  if (words.length === 0) return name;
  return words
    .map((word, i) => {
      if (word.length > 1 && word === word.toUpperCase()) return word;
      const lower = word.toLowerCase();
      return i === 0 ? lower.charAt(0).toUpperCase() + lower.slice(1) : lower;
    })
    .join(' ');
}

/** A nullable or optional-with-null parameter: the one non-null branch. */
function unwrapNullable(node: JsonSchemaNode): JsonSchemaNode {
  if (!Array.isArray(node.anyOf)) return node;
  const branches = node.anyOf.filter(isNode).filter((b) => b.type !== 'null');
  const only = branches.length === 1 ? branches[0]! : undefined;
  // The wrapper's own title, description and default win over the branch's.
  return only ? { ...only, ...withoutAnyOf(node) } : node;
}

function withoutAnyOf(node: JsonSchemaNode): JsonSchemaNode {
  const { anyOf: _anyOf, ...rest } = node;
  return rest;
}

function kindOf(node: JsonSchemaNode): { kind: OptimizerParamKind; options?: OptimizerParamValue[] } | undefined {
  if (Array.isArray(node.enum) && node.enum.length > 0 && node.enum.every(isParamValue)) return { kind: 'enum', options: node.enum };
  if (isParamValue(node.const)) return { kind: 'enum', options: [node.const] };
  if (node.type === 'integer') return { kind: 'integer' };
  if (node.type === 'number') return { kind: 'number' };
  if (node.type === 'boolean') return { kind: 'boolean' };
  return undefined;
}

function defaultOf(kind: OptimizerParamKind, value: unknown, options: readonly OptimizerParamValue[] | undefined): OptimizerParamValue | undefined {
  switch (kind) {
    case 'number':
    case 'integer':
      return typeof value === 'number' && Number.isFinite(value) ? value : undefined;
    case 'boolean':
      return typeof value === 'boolean' ? value : undefined;
    case 'enum':
      return isParamValue(value) && options?.includes(value) ? value : undefined;
  }
}

function fieldOf(name: string, raw: JsonSchemaNode): OptimizerParamField | undefined {
  const node = unwrapNullable(raw);
  const kind = kindOf(node);
  if (!kind) return undefined;
  const field: OptimizerParamField = { name, label: text(node.title) ?? labelFromName(name), kind: kind.kind };
  const description = text(node.description);
  if (description !== undefined) field.description = description;
  if (kind.kind === 'number' || kind.kind === 'integer') {
    const min = bound(node.minimum);
    const max = bound(node.maximum);
    const exclusiveMin = bound(node.exclusiveMinimum);
    const exclusiveMax = bound(node.exclusiveMaximum);
    if (min !== undefined) field.min = min;
    if (max !== undefined) field.max = max;
    if (exclusiveMin !== undefined) field.exclusiveMin = exclusiveMin;
    if (exclusiveMax !== undefined) field.exclusiveMax = exclusiveMax;
  }
  if (kind.options) field.options = kind.options;
  const defaultValue = defaultOf(kind.kind, node.default, kind.options);
  if (defaultValue !== undefined) field.default = defaultValue;
  return field;
}

/**
 * One JSON Schema property as a form field, read as an optimiser's
 * parameters are (title, description, kind, bounds, default): for any zod
 * schema with `.meta({ title, description })`, such as a scenario's terrain.
 * Undefined for a kind a form cannot offer (an object, an array).
 */
export function paramFieldOfJsonSchema(name: string, node: unknown): OptimizerParamField | undefined {
  return isNode(node) ? fieldOf(name, node) : undefined;
}

function jsonSchemaOf(alg: AnyOptimizer): JsonSchemaNode | undefined {
  try {
    // io 'input': the parameters as a user writes them (defaults make them optional).
    const schema: unknown = z.toJSONSchema(alg.paramsSchema, { io: 'input', unrepresentable: 'any' });
    return isNode(schema) ? schema : undefined;
  } catch {
    // A schema JSON Schema cannot express: the optimiser is still usable, just without fields.
    return undefined;
  }
}

interface Described {
  /** The params object's own title, if it has one. */
  title: string | undefined;
  fields: readonly OptimizerParamField[];
}

/** Registry entries never change (an id registers once), so each optimiser is described once. */
const described = new WeakMap<AnyOptimizer, Described>();

function describeOptimizer(alg: AnyOptimizer): Described {
  const cached = described.get(alg);
  if (cached) return cached;
  const schema = jsonSchemaOf(alg);
  const fields: OptimizerParamField[] = [];
  if (schema && isNode(schema.properties)) {
    for (const [name, node] of Object.entries(schema.properties)) {
      // A parameter of a kind a form cannot offer (an array, an object) is left to its default.
      const field = isNode(node) ? fieldOf(name, node) : undefined;
      if (field) fields.push(Object.freeze(field));
    }
  }
  const result: Described = { title: text(schema?.title), fields: Object.freeze(fields) };
  described.set(alg, result);
  return result;
}

/**
 * The form fields of the registered optimiser `id`, in the order its schema
 * declares them; empty for an unknown id. Parameters the form cannot offer
 * (arrays, objects) are left out: they take their defaults.
 */
export function optimizerParamFields(id: string): readonly OptimizerParamField[] {
  const alg = optimizers.get(id);
  return alg ? describeOptimizer(alg).fields : [];
}

/** "Differential evolution DE/rand/1/bin with greedy ... (Storn & Price 1997)" -> "Differential evolution DE/rand/1/bin". */
function leadingPhrase(reference: string): string | undefined {
  const phrase = reference.split(/\s+(?:with|using|after)\s+|[(:;,]/)[0]?.trim();
  return phrase !== undefined && phrase.length > 0 && phrase.length <= 60 ? phrase : undefined;
}

/** Every registered optimiser, in registration order (read live: a plug-in may register one at any time). */
export function optimizerSummaries(): OptimizerSummary[] {
  return [...optimizers.values()].map((alg) => {
    const reference = typeof alg.reference === 'string' ? alg.reference : '';
    return { id: alg.id, label: describeOptimizer(alg).title ?? leadingPhrase(reference) ?? alg.id, reference };
  });
}
