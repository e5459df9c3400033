import { isJsonSchemaNode, paramFieldOfJsonSchema, type JsonSchemaNode, type OptimizerParamField, type OptimizerParamValue } from '@crowdanim/core/schema';

/**
 * A schema's parameter as a form input: core's OptimizerParamField (label,
 * description, kind, bounds, default) plus the input's step, placeholder
 * and hint. The optimiser's fields come from core (optimizerParamFields);
 * other parameters with zod `.meta({ title, description })` (the terrains
 * of scenarios) are read from their JSON Schema here, the same way.
 */
/** An optimiser parameter as the form shows it: core's field plus what the input needs. */
export interface ParamInput extends OptimizerParamField {
  /** The number input's step: 1 for integers, else a power of ten about a tenth of the default. */
  step: string;
  /** Shown in a blank field, which means the default. */
  placeholder: string;
  /** What the parameter does, its default and its range, in words (the input's accessible description). */
  hint: string;
}

/** A parameter value in words: flags read yes / no. */
export const formatParamValue = (value: OptimizerParamValue): string => (typeof value === 'boolean' ? (value ? 'yes' : 'no') : String(value));

/** The number input's step for a parameter (see ParamInput.step). */
export function paramStep(field: OptimizerParamField): string {
  if (field.kind === 'integer') return '1';
  // The arrows then move a number by about a tenth of its usual size, or a hundredth of its range.
  const scale = typeof field.default === 'number' && field.default !== 0 ? Math.abs(field.default) / 10 : undefined;
  const low = field.min ?? field.exclusiveMin;
  const high = field.max ?? field.exclusiveMax;
  const span = scale ?? (low !== undefined && high !== undefined && high > low ? (high - low) / 100 : undefined);
  // Written as 1eN: 10 ** -4 is 0.00009999999999999999 in binary floating point.
  return span === undefined ? '0.01' : String(Number(`1e${Math.floor(Math.log10(span))}`));
}

/** "from 2 to 64", "more than 0, at most 10", "at least 0"; undefined without bounds. */
export function rangeText(field: OptimizerParamField): string | undefined {
  if (field.min !== undefined && field.max !== undefined) return `from ${field.min} to ${field.max}`;
  const lower = field.min !== undefined ? `at least ${field.min}` : field.exclusiveMin !== undefined ? `more than ${field.exclusiveMin}` : undefined;
  const upper = field.max !== undefined ? `at most ${field.max}` : field.exclusiveMax !== undefined ? `less than ${field.exclusiveMax}` : undefined;
  const parts = [lower, upper].filter((part): part is string => part !== undefined);
  return parts.length > 0 ? parts.join(', ') : undefined;
}

const asSentence = (text: string): string => {
  const capitalised = text.charAt(0).toUpperCase() + text.slice(1);
  return /[.!?]$/.test(capitalised) ? capitalised : `${capitalised}.`;
};

export function paramInput(field: OptimizerParamField): ParamInput {
  const limits = [field.default !== undefined ? `default ${formatParamValue(field.default)}` : undefined, rangeText(field)].filter(
    (part): part is string => part !== undefined,
  );
  const hint = [field.description, limits.length > 0 ? limits.join('; ') : undefined]
    .filter((part): part is string => part !== undefined)
    .map(asSentence)
    .join(' ');
  return { ...field, step: paramStep(field), placeholder: field.default !== undefined ? String(field.default) : '', hint };
}


export type { JsonSchemaNode };
export const isSchemaNode = isJsonSchemaNode;

/**
 * One JSON Schema property as a field, read by core as it reads an
 * optimiser's parameters: undefined for a kind a form cannot offer (an
 * object, an array). `label` stands in for a missing title.
 */
export function fieldOfJsonSchema(name: string, node: JsonSchemaNode, label?: string): OptimizerParamField | undefined {
  const field = paramFieldOfJsonSchema(name, node);
  if (field && label !== undefined && (typeof node.title !== 'string' || node.title.trim() === '')) field.label = label;
  return field;
}
