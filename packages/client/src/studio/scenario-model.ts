import {
  builtInSkeletons,
  randomPushesSchema,
  SCENARIO_COMBINES,
  SCENARIO_LIMITS,
  TERRAIN_KINDS,
  terrainSchema,
  type SkeletonSpec,
} from '@crowdanim/core/schema';
import { z } from 'zod';
import { fieldOfJsonSchema, isSchemaNode, paramInput, type JsonSchemaNode, type ParamInput } from './param-input';

/**
 * The studio form's scenarios (ExperimentConfig.scenarios, core's
 * scenario/scenario.ts): a draft of strings per scenario, turned into the
 * config's input; core's validation then names each bad field, and its
 * paths map to the scenario's inputs here. The terrain's fields come from
 * the terrain schema's JSON Schema (titles, descriptions, bounds and
 * defaults are core's), like the optimisers' parameters.
 */
export const TERRAINS = TERRAIN_KINDS;
export const COMBINES = SCENARIO_COMBINES;
export const MAX_SCENARIOS = SCENARIO_LIMITS.maxScenarios;
export const MAX_PUSHES = SCENARIO_LIMITS.maxPushes;

export interface PushDraft {
  time: string;
  body: string;
  /** Impulse, N·s; blank is 0. */
  x: string;
  y: string;
  /** Keys of a loaded push the form does not know, passed on (core rejects them by name). */
  extra?: Record<string, unknown>;
}

/** randomPushes: `maxImpulse` as two fields; body '' is the skeleton's pelvis. */
export interface RandomPushesDraft {
  count: string;
  seed: string;
  from: string;
  to: string;
  maxX: string;
  maxY: string;
  body: string;
}

export interface ScenarioDraft {
  /** '' for none (the label is then made from the terrain and the pushes). */
  name: string;
  /** terrain.kind. */
  kind: string;
  /** The terrain's parameters as typed, by name; blank is the default. A key the kind lacks (a loaded file's) is passed on for core to name. */
  terrain: Record<string, string>;
  pushes: PushDraft[];
  /** null: no seeded random pushes. */
  random: RandomPushesDraft | null;
  /** Keys of a loaded scenario the form does not know, passed on as they are (core rejects them by name). */
  extra: Record<string, unknown>;
}

export type RandomKey = keyof RandomPushesDraft;
export type ScenarioFieldKey =
  | 'scenarios'
  | 'acrossScenarios'
  | `scenario.${number}`
  | `scenario.${number}.name`
  | `scenario.${number}.terrain`
  | `scenario.${number}.terrain.${string}`
  | `scenario.${number}.pushes`
  | `scenario.${number}.push.${number}.${keyof PushDraft}`
  | `scenario.${number}.random`
  | `scenario.${number}.random.${RandomKey}`;

const text = (value: unknown): string => (value === undefined || value === null ? '' : String(value));
const record = (value: unknown): Record<string, unknown> => (value !== null && typeof value === 'object' && !Array.isArray(value) ? (value as Record<string, unknown>) : {});

/** The terrain schema's JSON Schema branch of each kind (io input: the parameters as a user writes them). */
const terrainBranches: Map<string, JsonSchemaNode> = (() => {
  const schema: unknown = z.toJSONSchema(terrainSchema, { io: 'input', unrepresentable: 'any' });
  const branches = isSchemaNode(schema) && Array.isArray(schema.oneOf) ? schema.oneOf : isSchemaNode(schema) && Array.isArray(schema.anyOf) ? schema.anyOf : [];
  const out = new Map<string, JsonSchemaNode>();
  for (const branch of branches) {
    if (!isSchemaNode(branch) || !isSchemaNode(branch.properties)) continue;
    const kind = (branch.properties as Record<string, unknown>).kind;
    if (isSchemaNode(kind) && typeof kind.const === 'string') out.set(kind.const, branch);
  }
  return out;
})();

const terrainFieldsCache = new Map<string, readonly ParamInput[]>();

/** The parameters of terrain `kind` as inputs, in the schema's order; empty for flat or an unknown kind. */
export function terrainFields(kind: string): readonly ParamInput[] {
  let fields = terrainFieldsCache.get(kind);
  if (!fields) {
    const properties = record(terrainBranches.get(kind)?.properties);
    fields = Object.entries(properties)
      .filter(([name]) => name !== 'kind')
      .map(([name, node]) => (isSchemaNode(node) ? fieldOfJsonSchema(name, node) : undefined))
      .filter((field) => field !== undefined)
      .map(paramInput);
    terrainFieldsCache.set(kind, fields);
  }
  return fields;
}

/** Labels for randomPushes' parameters, which carry no titles in core's schema. */
const RANDOM_LABELS: Record<Exclude<RandomKey, 'body'>, string> = {
  count: 'Random pushes',
  seed: 'Push seed',
  from: 'From (s)',
  to: 'To (s)',
  maxX: 'Largest impulse x (N·s)',
  maxY: 'Largest impulse y (N·s)',
};
const RANDOM_DESCRIPTIONS: Record<Exclude<RandomKey, 'body'>, string> = {
  count: 'how many pushes the seed draws',
  seed: 'the times and impulses come from this seed alone',
  from: 'pushes come at times drawn uniformly from here',
  to: 'to here (before the episode ends)',
  maxX: 'each forward or backward impulse drawn uniformly within ± this',
  maxY: 'each upward or downward impulse drawn uniformly within ± this',
};

/** The seeded random pushes' numeric parameters as inputs (bounds and defaults from core's schema). */
export const RANDOM_FIELDS: readonly (ParamInput & { name: Exclude<RandomKey, 'body'> })[] = (() => {
  const schema: unknown = z.toJSONSchema(randomPushesSchema, { io: 'input', unrepresentable: 'any' });
  const properties = record(isSchemaNode(schema) ? schema.properties : undefined);
  const impulse = record(properties.maxImpulse);
  const impulseAxes = record(impulse.properties);
  const impulseDefault = record(impulse.default);
  const nodes: [Exclude<RandomKey, 'body'>, unknown][] = [
    ['count', properties.count],
    ['seed', properties.seed],
    ['from', properties.from],
    ['to', properties.to],
    ['maxX', { ...record(impulseAxes.x), default: impulseDefault.x }],
    ['maxY', { ...record(impulseAxes.y), default: impulseDefault.y }],
  ];
  return nodes.flatMap(([name, node]) => {
    if (!isSchemaNode(node)) return [];
    const field = fieldOfJsonSchema(name, { ...node, description: node.description ?? RANDOM_DESCRIPTIONS[name] }, RANDOM_LABELS[name]);
    return field ? [{ ...paramInput(field), name }] : [];
  });
})();

const defaultText = (field: ParamInput | undefined): string => (field?.default === undefined ? '' : String(field.default));

/** The terrain draft of a kind at its defaults, keeping what `from` holds for it. */
function terrainDraft(kind: string, from: Record<string, unknown> = {}): Record<string, string> {
  const out: Record<string, string> = {};
  for (const field of terrainFields(kind)) out[field.name] = text(from[field.name] ?? field.default);
  for (const [name, value] of Object.entries(from)) if (name !== 'kind' && !(name in out)) out[name] = text(value);
  return out;
}

export const newScenarioDraft = (kind: string = 'flat'): ScenarioDraft => ({ name: '', kind, terrain: terrainDraft(kind), pushes: [], random: null, extra: {} });

/** The scenario after the user picks another terrain: its parameters start at their defaults. */
export const withTerrainKind = (scenario: ScenarioDraft, kind: string): ScenarioDraft => ({ ...scenario, kind, terrain: terrainDraft(kind) });

/** A new push: at 1 s, on the pelvis, 30 N·s forward (about 1 m/s on the walker). */
export const newPushDraft = (body: string): PushDraft => ({ time: '1', body, x: '30', y: '0' });

export function newRandomDraft(): RandomPushesDraft {
  const byName = new Map(RANDOM_FIELDS.map((field) => [field.name, field]));
  return {
    count: defaultText(byName.get('count')),
    seed: defaultText(byName.get('seed')),
    from: defaultText(byName.get('from')),
    to: defaultText(byName.get('to')),
    maxX: defaultText(byName.get('maxX')),
    maxY: defaultText(byName.get('maxY')),
    body: '',
  };
}

const KNOWN_KEYS = new Set(['name', 'terrain', 'pushes', 'randomPushes']);
const PUSH_KEYS = new Set(['time', 'body', 'impulse']);

/** A scenario's draft from any scenario-like value (a loaded file, a stored config); tolerant of bad values. */
export function scenarioDraftFromInput(value: unknown): ScenarioDraft {
  const input = record(value);
  const terrainIn = record(input.terrain);
  const kind = typeof terrainIn.kind === 'string' ? terrainIn.kind : input.terrain === undefined ? 'flat' : text(terrainIn.kind);
  const pushes = (Array.isArray(input.pushes) ? input.pushes : []).map((p): PushDraft => {
    const push = record(p);
    const impulse = record(push.impulse);
    const draft: PushDraft = { time: text(push.time), body: text(push.body), x: text(impulse.x), y: text(impulse.y) };
    const extra = Object.fromEntries(Object.entries(push).filter(([key]) => !PUSH_KEYS.has(key)));
    if (Object.keys(extra).length > 0) draft.extra = extra;
    return draft;
  });
  let random: RandomPushesDraft | null = null;
  if (input.randomPushes !== undefined) {
    const r = record(input.randomPushes);
    const defaults = newRandomDraft();
    const max = r.maxImpulse === undefined ? undefined : record(r.maxImpulse);
    random = {
      count: text(r.count ?? defaults.count),
      seed: text(r.seed ?? defaults.seed),
      from: text(r.from ?? defaults.from),
      to: text(r.to ?? defaults.to),
      maxX: max ? text(max.x) : defaults.maxX,
      maxY: max ? text(max.y) : defaults.maxY,
      body: text(r.body),
    };
  }
  const extra = Object.fromEntries(Object.entries(input).filter(([key]) => !KNOWN_KEYS.has(key)));
  return { name: text(input.name), kind, terrain: terrainDraft(kind, terrainIn), pushes, random, extra };
}

/** A number typed in a field: undefined when blank, NaN when not a number. */
function numberOf(value: string): number | undefined {
  const trimmed = value.trim();
  return trimmed === '' ? undefined : Number(trimmed);
}

export interface ScenarioInput {
  /** The scenario as the config gets it. */
  input: Record<string, unknown>;
  /** Fields whose text is not a value at all (core never sees them). */
  errors: [ScenarioFieldKey, string][];
}

/** Builds scenario `index`'s config input from its draft; blank fields are left to their defaults. */
export function scenarioInput(scenario: ScenarioDraft, index: number): ScenarioInput {
  const errors: [ScenarioFieldKey, string][] = [];
  const out: Record<string, unknown> = { ...scenario.extra };
  if (scenario.name.trim() !== '') out.name = scenario.name;

  const fields = new Map(terrainFields(scenario.kind).map((field) => [field.name, field]));
  const terrain: Record<string, unknown> = { kind: scenario.kind };
  for (const [name, typed] of Object.entries(scenario.terrain)) {
    const trimmed = typed.trim();
    if (trimmed === '') continue;
    const field = fields.get(name);
    if (field && field.kind !== 'number' && field.kind !== 'integer') {
      terrain[name] = field.options?.find((option) => String(option) === trimmed) ?? trimmed;
      continue;
    }
    const n = Number(trimmed);
    if (Number.isNaN(n)) {
      if (field) errors.push([`scenario.${index}.terrain.${name}`, 'must be a number']);
      else terrain[name] = trimmed;
    } else terrain[name] = n;
  }
  out.terrain = terrain;

  out.pushes = scenario.pushes.map((push, p) => {
    const entry: Record<string, unknown> = { ...push.extra, body: push.body };
    const time = numberOf(push.time);
    if (time === undefined) errors.push([`scenario.${index}.push.${p}.time`, 'required']);
    else if (Number.isNaN(time)) errors.push([`scenario.${index}.push.${p}.time`, 'must be a number']);
    else entry.time = time;
    const impulse: Record<string, number> = {};
    for (const axis of ['x', 'y'] as const) {
      const n = numberOf(push[axis]);
      if (n === undefined) continue;
      if (Number.isNaN(n)) errors.push([`scenario.${index}.push.${p}.${axis}`, 'must be a number']);
      else impulse[axis] = n;
    }
    entry.impulse = impulse;
    return entry;
  });

  if (scenario.random) {
    const r = scenario.random;
    const random: Record<string, unknown> = {};
    const byName = new Map(RANDOM_FIELDS.map((field) => [field.name, field]));
    const read = (key: Exclude<RandomKey, 'body'>): number | undefined => {
      const n = numberOf(r[key]);
      if (n !== undefined && Number.isNaN(n)) {
        errors.push([`scenario.${index}.random.${key}`, 'must be a number']);
        return undefined;
      }
      return n;
    };
    for (const key of ['count', 'seed', 'from', 'to'] as const) {
      const n = read(key);
      if (n !== undefined) random[key] = n;
    }
    const maxX = read('maxX');
    const maxY = read('maxY');
    // Core's maxImpulse needs both axes: a blank one is its default.
    if (maxX !== undefined || maxY !== undefined) {
      random.maxImpulse = { x: maxX ?? Number(defaultText(byName.get('maxX')) || 0), y: maxY ?? Number(defaultText(byName.get('maxY')) || 0) };
    }
    if (r.body.trim() !== '') random.body = r.body;
    out.randomPushes = random;
  }
  return { input: out, errors };
}

const RANDOM_PATHS: Record<string, RandomKey> = { count: 'count', seed: 'seed', from: 'from', to: 'to', body: 'body', 'maxImpulse.x': 'maxX', 'maxImpulse.y': 'maxY' };

/**
 * The field that shows an issue of core's at `rest`, the part of its path
 * after `scenarios[index]` (".terrain.stepHeight", ".pushes[0].impulse.x").
 * `exact`: the field is that very value; otherwise it is the group the value
 * belongs to (the whole scenario, its terrain, pushes or random pushes), and
 * the message should say the path.
 */
export function scenarioFieldOfPath(rest: string, index: number, scenario: ScenarioDraft | undefined): { field: ScenarioFieldKey; exact: boolean } {
  const whole = (field: ScenarioFieldKey, exact = false) => ({ field, exact });
  if (rest === '') return whole(`scenario.${index}`, true);
  if (rest === '.name') return whole(`scenario.${index}.name`, true);
  if (rest === '.terrain' || rest === '.terrain.kind') return whole(`scenario.${index}.terrain`, true);
  const param = /^\.terrain\.([^.[]+)$/.exec(rest);
  if (param) return scenario && param[1]! in scenario.terrain ? whole(`scenario.${index}.terrain.${param[1]!}`, true) : whole(`scenario.${index}.terrain`);
  if (rest === '.pushes') return whole(`scenario.${index}.pushes`, true);
  const push = /^\.pushes\[(\d+)\](?:\.(time|body|impulse)(?:\.(x|y))?)?$/.exec(rest);
  if (push) {
    const part = push[2] === 'impulse' ? (push[3] as 'x' | 'y' | undefined) : (push[2] as 'time' | 'body' | undefined);
    return part ? whole(`scenario.${index}.push.${Number(push[1])}.${part}`, true) : whole(`scenario.${index}.pushes`);
  }
  if (rest === '.randomPushes') return whole(`scenario.${index}.random`, true);
  const random = /^\.randomPushes\.(.+)$/.exec(rest);
  const key = random ? RANDOM_PATHS[random[1]!] : undefined;
  if (key) return whole(`scenario.${index}.random.${key}`, true);
  if (random) return whole(`scenario.${index}.random`);
  if (rest.startsWith('.pushes')) return whole(`scenario.${index}.pushes`);
  return whole(`scenario.${index}`);
}

/** The skeleton a draft names, for the push bodies and the preview; null for a custom one that does not parse yet. */
export function draftSkeleton(skeleton: string, customSkeleton: string, parse: (value: unknown) => SkeletonSpec): SkeletonSpec | null {
  const builtIn = builtInSkeletons[skeleton];
  if (builtIn) return builtIn;
  try {
    return parse(JSON.parse(customSkeleton));
  } catch {
    return null;
  }
}
