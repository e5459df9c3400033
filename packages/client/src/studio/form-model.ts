import {
  ACTUATIONS,
  builtInSkeletons,
  CLOCK_MODES,
  CONFIG_PRESETS,
  CONFIG_VERSION,
  CONFIG_VERSIONS,
  ConfigError,
  FITNESS_PRESET_IDS,
  FITNESS_TERM_IDS,
  fitnessPresets,
  NOISE_KINDS,
  OBSERVATION_PRESETS,
  optimizerParamFields,
  optimizerSummaries,
  parseExperimentConfig,
  parseSkeletonSpec,
  resolveSkeletonId,
  type ConfigPresetId,
  type ConfigVersion,
  type ExperimentConfig,
  type FitnessTermId,
  type OptimizerParamField,
  type OptimizerParamValue,
  type OptimizerSummary,
} from '@crowdanim/core/schema';
import { paramInput, type ParamInput } from './param-input';
import { scenarioDraftFromInput, scenarioFieldOfPath, scenarioInput, type ScenarioDraft, type ScenarioFieldKey } from './scenario-model';

/**
 * The studio form's model: a draft of strings (what the user typed), turned
 * into an ExperimentConfig input and validated with core's
 * parseExperimentConfig on every change; each ConfigError issue is mapped
 * from its path to the field that shows it.
 */
export const CUSTOM = 'custom';
export const BUILT_IN_SKELETONS = Object.keys(builtInSkeletons);
export const OBSERVATIONS = OBSERVATION_PRESETS;
export const NOISES = NOISE_KINDS;
export const PRESETS = FITNESS_PRESET_IDS;
export const TERMS = FITNESS_TERM_IDS;
export const ACTUATION_CHOICES = ACTUATIONS;
export const CLOCK_CHOICES = CLOCK_MODES;
export const CONFIG_PRESET_IDS = Object.keys(CONFIG_PRESETS) as ConfigPresetId[];

const isConfigVersion = (value: unknown): value is ConfigVersion => (CONFIG_VERSIONS as readonly unknown[]).includes(value);

/**
 * The defaults a draft of config version `version` fills in: that version's
 * own (a version 1 config is read with version 1's defaults, so filling in
 * the newest ones would change its meaning). A version core does not know
 * gets the newest defaults; core then reports the version itself.
 */
function defaultsOf(version: unknown): ExperimentConfig {
  return parseExperimentConfig({ version: isConfigVersion(version) ? version : CONFIG_VERSION });
}

/**
 * The optimisers the form offers: every one in core's registry, read on each
 * call because a plug-in may register one after this module loaded.
 */
export const optimizerChoices = (): OptimizerSummary[] => optimizerSummaries();

export { formatParamValue, paramStep, rangeText, type ParamInput } from './param-input';

const paramInputsCache = new WeakMap<readonly OptimizerParamField[], ParamInput[]>();

/** The parameters the form offers for optimiser `id`, from its params schema (core caches the fields per optimiser). */
export function optimizerParams(id: string): readonly ParamInput[] {
  const fields = optimizerParamFields(id);
  let inputs = paramInputsCache.get(fields);
  if (!inputs) {
    inputs = fields.map(paramInput);
    paramInputsCache.set(fields, inputs);
  }
  return inputs;
}

export interface FormDraft {
  /**
   * The config's version, kept from a loaded config (not a form input): it
   * decides what the fields' defaults mean. Unknown while a loaded file says
   * a version core does not know; core's error then says so.
   */
  version: unknown;
  skeleton: string;
  customSkeleton: string;
  observation: string;
  hidden: string;
  /** control.actuation: how the outputs move the joints. */
  actuation: string;
  /** control.servoGain (1/s). */
  servoGain: string;
  /** control.clockHz: the gait clock (Hz). */
  clockHz: string;
  /** control.clock: '' leaves it out (a fixed clock), else fixed or adaptive. */
  clock: string;
  /** network.symmetric: '' leaves it out (not symmetric). */
  symmetric: '' | 'yes' | 'no';
  fitnessPreset: string;
  /** '' follows the preset. */
  terminate: '' | 'yes' | 'no';
  /** fitness.terminateOnContact: '' follows the preset. */
  terminateOnContact: '' | 'yes' | 'no';
  /** '' follows the preset's weight. */
  weights: Record<FitnessTermId, string>;
  /** fitness.critic of a loaded config (a trained naturalness critic), carried through unchanged. */
  critic: unknown;
  optimizer: string;
  params: Record<string, string>;
  /** optimizer.starts.count: '' leaves starts out (one start). */
  startsCount: string;
  /** optimizer.starts.trial: generations each start gets before the best goes on. */
  startsTrial: string;
  noise: string;
  seed: string;
  population: string;
  generations: string;
  episodeSeconds: string;
  initialPopulation: string[];
  /** The config's scenarios; none: the config has no `scenarios` (flat ground, no pushes). */
  scenarios: ScenarioDraft[];
  /** fitness.acrossScenarios: '' leaves it out (the mean). */
  acrossScenarios: string;
}

export type FieldKey =
  | 'skeleton'
  | 'customSkeleton'
  | 'observation'
  | 'hidden'
  | 'actuation'
  | 'servoGain'
  | 'clockHz'
  | 'clock'
  | 'symmetric'
  | 'fitnessPreset'
  | 'terminate'
  | 'terminateOnContact'
  | `weight.${FitnessTermId}`
  | 'optimizer'
  | `param.${string}`
  | 'startsCount'
  | 'startsTrial'
  | 'noise'
  | 'seed'
  | 'population'
  | 'generations'
  | 'episodeSeconds'
  | 'initialPopulation'
  | ScenarioFieldKey
  | 'form';

export type FieldErrors = Partial<Record<FieldKey, string[]>>;

export interface Evaluated {
  /** The config as the user wrote it (what "Save configuration" writes). */
  input: Record<string, unknown>;
  /** parseExperimentConfig(input), or null while any field is invalid. */
  config: ExperimentConfig | null;
  errors: FieldErrors;
}

const text = (value: unknown): string => (value === undefined || value === null ? '' : String(value));

function paramsDraft(optimizer: string, params: Record<string, unknown>): Record<string, string> {
  const out: Record<string, string> = {};
  for (const field of optimizerParams(optimizer)) out[field.name] = text(params[field.name] ?? field.default);
  for (const [name, value] of Object.entries(params)) if (!(name in out)) out[name] = text(value);
  return out;
}

/**
 * A parameter's typed text as the value the config gets: undefined when
 * blank (the default applies), an error for text that cannot be one. A
 * parameter the optimiser does not have (from a loaded file) is passed on
 * as it reads, for core to reject by name.
 */
function paramValue(field: ParamInput | undefined, typed: string): { value: OptimizerParamValue } | { error: string } | undefined {
  const trimmed = typed.trim();
  if (trimmed === '') return undefined;
  switch (field?.kind) {
    case 'number':
    case 'integer': {
      const n = Number(trimmed);
      return Number.isNaN(n) ? { error: 'must be a number' } : { value: n };
    }
    case 'boolean':
      return trimmed === 'true' || trimmed === 'false' ? { value: trimmed === 'true' } : { error: 'must be yes or no' };
    case 'enum':
      return { value: field.options?.find((option) => String(option) === trimmed) ?? trimmed };
    case undefined: {
      const n = Number(trimmed);
      return { value: !Number.isNaN(n) ? n : trimmed === 'true' || trimmed === 'false' ? trimmed === 'true' : trimmed };
    }
  }
}

/** A draft from any config-like value (a loaded file, local storage, a solution's config); tolerant of bad values. */
export function draftFromConfig(value: unknown): FormDraft {
  const input = (value !== null && typeof value === 'object' ? value : {}) as Record<string, unknown>;
  // Without a version a config is read as the newest, as core reads it.
  const version = input.version === undefined ? CONFIG_VERSION : input.version;
  const defaults = defaultsOf(version);
  let skeleton = defaults.skeleton as string;
  let customSkeleton = '';
  const sk = input.skeleton;
  if (typeof sk === 'string') {
    const id = resolveSkeletonId(sk);
    if (id) skeleton = id;
    else {
      skeleton = CUSTOM;
      customSkeleton = JSON.stringify(sk);
    }
  } else if (sk !== null && typeof sk === 'object') {
    skeleton = CUSTOM;
    customSkeleton = JSON.stringify(sk, null, 2);
  }
  const network = (input.network ?? {}) as { hidden?: unknown; symmetric?: unknown };
  const hidden = Array.isArray(network.hidden) ? network.hidden.join(',') : defaults.network.hidden.join(',');
  const control = (input.control !== null && typeof input.control === 'object' ? input.control : {}) as { actuation?: unknown; servoGain?: unknown; clockHz?: unknown; clock?: unknown };
  const fitness = (input.fitness ?? {}) as { preset?: unknown; weights?: unknown; terminate?: unknown; terminateOnContact?: unknown; critic?: unknown; acrossScenarios?: unknown };
  const yesNo = (value: unknown): '' | 'yes' | 'no' => (value === true ? 'yes' : value === false ? 'no' : '');
  const weightsIn = (fitness.weights !== null && typeof fitness.weights === 'object' ? fitness.weights : {}) as Record<string, unknown>;
  const weights = Object.fromEntries(TERMS.map((t) => [t, text(weightsIn[t])])) as Record<FitnessTermId, string>;
  const optimizerIn = (input.optimizer ?? {}) as { id?: unknown; params?: unknown; starts?: unknown };
  const startsIn = (optimizerIn.starts !== null && typeof optimizerIn.starts === 'object' ? optimizerIn.starts : optimizerIn.starts === undefined ? defaults.optimizer.starts : undefined) as
    | { count?: unknown; trial?: unknown }
    | undefined;
  const optimizer = typeof optimizerIn.id === 'string' ? optimizerIn.id : defaults.optimizer.id;
  const paramsIn = (optimizerIn.params !== null && typeof optimizerIn.params === 'object' ? optimizerIn.params : {}) as Record<string, unknown>;
  const pick = (key: string, fallback: unknown) => text(input[key] ?? fallback);
  return {
    version,
    skeleton,
    customSkeleton,
    observation: pick('observation', defaults.observation),
    hidden,
    actuation: text(control.actuation ?? defaults.control.actuation),
    servoGain: text(control.servoGain ?? defaults.control.servoGain),
    clockHz: text(control.clockHz ?? defaults.control.clockHz),
    clock: text(control.clock ?? defaults.control.clock),
    symmetric: yesNo(network.symmetric ?? defaults.network.symmetric),
    fitnessPreset: text(fitness.preset ?? defaults.fitness.preset),
    terminate: yesNo(fitness.terminate),
    terminateOnContact: yesNo(fitness.terminateOnContact),
    weights,
    critic: fitness.critic,
    optimizer,
    params: paramsDraft(optimizer, paramsIn),
    startsCount: text(startsIn?.count),
    startsTrial: text(startsIn?.trial),
    noise: pick('noise', defaults.noise),
    seed: pick('seed', defaults.seed),
    population: pick('population', defaults.population),
    generations: pick('generations', defaults.generations),
    episodeSeconds: pick('episodeSeconds', defaults.episodeSeconds),
    initialPopulation: Array.isArray(input.initialPopulation) ? input.initialPopulation.filter((g): g is string => typeof g === 'string') : [],
    scenarios: Array.isArray(input.scenarios) ? input.scenarios.map(scenarioDraftFromInput) : [],
    acrossScenarios: text(fitness.acrossScenarios),
  };
}

export const defaultDraft = (): FormDraft => draftFromConfig({});

/** The draft a "Start from" preset gives: the whole form replaced by that preset's config. */
export const presetDraft = (id: ConfigPresetId): FormDraft => draftFromConfig(CONFIG_PRESETS[id].config);

/** The draft after the user picks another optimiser: its parameters start at their defaults. */
export function withOptimizer(draft: FormDraft, optimizer: string): FormDraft {
  return { ...draft, optimizer, params: paramsDraft(optimizer, {}) };
}

/** The JSON text a built-in skeleton starts the custom editor with. */
export function skeletonTemplate(id: string): string {
  const spec = builtInSkeletons[id] ?? builtInSkeletons['walker-v1']!;
  return JSON.stringify({ ...spec, id: spec.id.replace(/-v\d+$/, '_custom-v1') }, null, 2);
}

/** The field of an issue's path, and whether its message should say the path (the field shows a group, not that value). */
function placeOfPath(path: string, draft: FormDraft): { field: FieldKey; withPath: boolean } {
  const scenario = /^scenarios\[(\d+)\](.*)$/.exec(path);
  if (scenario) {
    const index = Number(scenario[1]);
    const { field, exact } = scenarioFieldOfPath(scenario[2]!, index, draft.scenarios[index]);
    return { field, withPath: !exact };
  }
  const field = fieldOfPath(path, draft);
  return { field, withPath: path === 'optimizer.params' || field === 'form' };
}

function fieldOfPath(path: string, draft: FormDraft): FieldKey {
  if (path === 'skeleton') return draft.skeleton === CUSTOM ? 'customSkeleton' : 'skeleton';
  if (path.startsWith('skeleton.') || path.startsWith('skeleton[')) return 'customSkeleton';
  if (path === 'observation' || path === 'noise' || path === 'seed' || path === 'population' || path === 'generations' || path === 'episodeSeconds') {
    return path;
  }
  if (path === 'network.symmetric') return 'symmetric';
  if (path.startsWith('network')) return 'hidden';
  if (path === 'control.actuation') return 'actuation';
  if (path === 'control.servoGain') return 'servoGain';
  if (path === 'control.clockHz') return 'clockHz';
  if (path === 'control.clock') return 'clock';
  if (path === 'fitness.preset') return 'fitnessPreset';
  if (path === 'fitness.terminate') return 'terminate';
  if (path === 'fitness.terminateOnContact') return 'terminateOnContact';
  if (path.startsWith('fitness.critic')) return (TERMS as string[]).includes('naturalness') ? ('weight.naturalness' as FieldKey) : 'form';
  const weight = /^fitness\.weights\.(\w+)/.exec(path);
  if (weight && (TERMS as string[]).includes(weight[1]!)) return `weight.${weight[1] as FitnessTermId}`;
  if (path === 'optimizer.id') return 'optimizer';
  if (path === 'optimizer.starts.count') return 'startsCount';
  if (path === 'optimizer.starts.trial') return 'startsTrial';
  const param = /^optimizer\.params\.([^.[]+)/.exec(path);
  if (param) return optimizerParams(draft.optimizer).some((p) => p.name === param[1]) ? `param.${param[1]}` : 'optimizer';
  if (path.startsWith('optimizer')) return 'optimizer';
  if (path.startsWith('initialPopulation')) return 'initialPopulation';
  if (path === 'fitness.acrossScenarios') return 'acrossScenarios';
  if (path === 'scenarios') return 'scenarios';
  return 'form';
}

function add(errors: FieldErrors, field: FieldKey, message: string): void {
  (errors[field] ??= []).push(message);
}

/** A number typed in a field: undefined when blank, NaN when not a number. */
function numberOf(value: string): number | undefined {
  const trimmed = value.trim();
  if (trimmed === '') return undefined;
  return Number(trimmed);
}

/** Builds the config input from a draft and validates it; errors are keyed by field. */
export function evaluateDraft(draft: FormDraft): Evaluated {
  const errors: FieldErrors = {};
  // The draft's own version: a version 1 config loaded into the form is saved as version 1, meaning what it meant.
  const input: Record<string, unknown> = { version: draft.version };

  // Skeleton: a built-in id, or a custom SkeletonSpec checked on its own so errors name its fields.
  let skeletonOk = true;
  if (draft.skeleton === CUSTOM) {
    let spec: unknown;
    try {
      spec = JSON.parse(draft.customSkeleton);
    } catch (e) {
      skeletonOk = false;
      add(errors, 'customSkeleton', draft.customSkeleton.trim() === '' ? 'paste or upload a SkeletonSpec (JSON)' : `not valid JSON: ${(e as Error).message}`);
    }
    if (skeletonOk) {
      input.skeleton = spec;
      try {
        parseSkeletonSpec(spec);
      } catch (e) {
        skeletonOk = false;
        if (e instanceof ConfigError) for (const issue of e.issues) add(errors, 'customSkeleton', `${issue.path}: ${issue.message}`);
        else add(errors, 'customSkeleton', (e as Error).message);
      }
    }
  } else {
    input.skeleton = draft.skeleton;
  }

  input.observation = draft.observation;

  const hiddenText = draft.hidden.trim();
  const parts = hiddenText === '' ? [] : hiddenText.split(/[\s,:;]+/).filter(Boolean);
  if (parts.every((p) => /^\d+$/.test(p))) input.network = { hidden: parts.map(Number), ...(draft.symmetric !== '' ? { symmetric: draft.symmetric === 'yes' } : {}) };
  else add(errors, 'hidden', 'layer sizes are whole numbers separated by commas, e.g. 30,30,30');

  const control: Record<string, unknown> = { actuation: draft.actuation };
  if (draft.clock !== '') control.clock = draft.clock;
  for (const key of ['servoGain', 'clockHz'] as const) {
    const n = numberOf(draft[key]);
    if (n === undefined) add(errors, key, 'required');
    else if (Number.isNaN(n)) add(errors, key, 'must be a number');
    else control[key] = n;
  }
  input.control = control;

  const weights: Record<string, number> = {};
  for (const term of TERMS) {
    const n = numberOf(draft.weights[term]);
    if (n === undefined) continue;
    if (Number.isNaN(n)) add(errors, `weight.${term}`, 'must be a number');
    else weights[term] = n;
  }
  const fitness: Record<string, unknown> = { preset: draft.fitnessPreset, weights };
  if (draft.terminate !== '') fitness.terminate = draft.terminate === 'yes';
  if (draft.terminateOnContact !== '') fitness.terminateOnContact = draft.terminateOnContact === 'yes';
  if (draft.critic !== undefined) fitness.critic = draft.critic;
  if (draft.acrossScenarios !== '') fitness.acrossScenarios = draft.acrossScenarios;
  input.fitness = fitness;

  const paramFields = new Map(optimizerParams(draft.optimizer).map((field) => [field.name, field]));
  const params: Record<string, OptimizerParamValue> = {};
  for (const [name, typed] of Object.entries(draft.params)) {
    const parsed = paramValue(paramFields.get(name), typed);
    if (parsed === undefined) continue;
    if ('error' in parsed) add(errors, `param.${name}`, parsed.error);
    else params[name] = parsed.value;
  }
  const optimizerInput: Record<string, unknown> = { id: draft.optimizer, params };
  const count = numberOf(draft.startsCount);
  const trial = numberOf(draft.startsTrial);
  if (count !== undefined || trial !== undefined) {
    if (count === undefined) add(errors, 'startsCount', 'required with a trial length');
    else if (Number.isNaN(count)) add(errors, 'startsCount', 'must be a number');
    if (trial === undefined) add(errors, 'startsTrial', 'required with starts');
    else if (Number.isNaN(trial)) add(errors, 'startsTrial', 'must be a number');
    optimizerInput.starts = { count, trial };
  }
  input.optimizer = optimizerInput;
  input.noise = draft.noise;

  for (const key of ['seed', 'population', 'generations', 'episodeSeconds'] as const) {
    const n = numberOf(draft[key]);
    if (n === undefined) add(errors, key, 'required');
    else if (Number.isNaN(n)) add(errors, key, 'must be a number');
    else input[key] = n;
  }
  input.initialPopulation = draft.initialPopulation;
  if (draft.scenarios.length > 0) {
    input.scenarios = draft.scenarios.map((scenario, i) => {
      const built = scenarioInput(scenario, i);
      for (const [field, message] of built.errors) add(errors, field, message);
      return built.input;
    });
  }

  // Core's own validation, as the server and the workers will apply it.
  let config: ExperimentConfig | null = null;
  const checked = skeletonOk ? input : { ...input, skeleton: 'walker-v1', initialPopulation: [] };
  // A field whose text is no value at all already says so; core's word on the value left out would only repeat it.
  const typedWrong = new Set(Object.keys(errors));
  try {
    config = parseExperimentConfig(checked);
  } catch (e) {
    if (!(e instanceof ConfigError)) throw e;
    for (const issue of e.issues) {
      const { field, withPath } = placeOfPath(issue.path, draft);
      if (!skeletonOk && (field === 'customSkeleton' || field === 'initialPopulation')) continue;
      if (typedWrong.has(field)) continue;
      add(errors, field, withPath ? `${issue.path}: ${issue.message}` : issue.message);
    }
  }
  const valid = Object.keys(errors).length === 0;
  return { input, config: valid && skeletonOk ? config : null, errors };
}

export const presetWeight = (preset: string, term: FitnessTermId): number =>
  (fitnessPresets as Record<string, { weights: Partial<Record<FitnessTermId, number>> }>)[preset]?.weights[term] ?? 0;
