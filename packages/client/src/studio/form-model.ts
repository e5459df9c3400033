import {
  builtInSkeletons,
  ConfigError,
  FITNESS_PRESET_IDS,
  FITNESS_TERM_IDS,
  fitnessPresets,
  NOISE_KINDS,
  OBSERVATION_PRESETS,
  parseExperimentConfig,
  parseSkeletonSpec,
  resolveSkeletonId,
  type ExperimentConfig,
  type FitnessTermId,
} from '@crowdanim/core/schema';

/**
 * The studio form's model: a draft of strings (what the user typed), turned
 * into an ExperimentConfig input and validated with core's
 * parseExperimentConfig on every change; each ConfigError issue is mapped
 * from its path to the field that shows it.
 */
export const CUSTOM = 'custom';
export const BUILT_IN_SKELETONS = Object.keys(builtInSkeletons);
export const OPTIMIZER_IDS = ['ga', 'de'] as const;
export const OBSERVATIONS = OBSERVATION_PRESETS;
export const NOISES = NOISE_KINDS;
export const PRESETS = FITNESS_PRESET_IDS;
export const TERMS = FITNESS_TERM_IDS;

/** The parameters the form offers per optimiser, with their labels (accessible names). */
export const OPTIMIZER_PARAMS: Record<string, { name: string; label: string; step: string }[]> = {
  de: [
    { name: 'F', label: 'F', step: '0.05' },
    { name: 'CR', label: 'CR', step: '0.05' },
  ],
  ga: [
    { name: 'tournamentSize', label: 'Tournament size', step: '1' },
    { name: 'elitism', label: 'Elitism', step: '1' },
    { name: 'crossoverRate', label: 'Crossover rate', step: '0.05' },
    { name: 'mutationRate', label: 'Mutation rate', step: '0.01' },
    { name: 'mutationSigma', label: 'Mutation sigma', step: '0.01' },
  ],
};

export interface FormDraft {
  skeleton: string;
  customSkeleton: string;
  observation: string;
  hidden: string;
  fitnessPreset: string;
  /** '' follows the preset. */
  terminate: '' | 'yes' | 'no';
  /** '' follows the preset's weight. */
  weights: Record<FitnessTermId, string>;
  /** fitness.critic of a loaded config (a trained naturalness critic), carried through unchanged. */
  critic: unknown;
  optimizer: string;
  params: Record<string, string>;
  noise: string;
  seed: string;
  population: string;
  generations: string;
  episodeSeconds: string;
  initialPopulation: string[];
}

export type FieldKey =
  | 'skeleton'
  | 'customSkeleton'
  | 'observation'
  | 'hidden'
  | 'fitnessPreset'
  | 'terminate'
  | `weight.${FitnessTermId}`
  | 'optimizer'
  | `param.${string}`
  | 'noise'
  | 'seed'
  | 'population'
  | 'generations'
  | 'episodeSeconds'
  | 'initialPopulation'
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
  let defaults: Record<string, unknown> = {};
  try {
    defaults = parseExperimentConfig({ optimizer: { id: optimizer } }).optimizer.params;
  } catch {
    // Unknown optimiser: no defaults.
  }
  const out: Record<string, string> = {};
  for (const { name } of OPTIMIZER_PARAMS[optimizer] ?? []) out[name] = text(params[name] ?? defaults[name]);
  for (const [name, value] of Object.entries(params)) if (!(name in out)) out[name] = text(value);
  return out;
}

/** A draft from any config-like value (a loaded file, local storage, a solution's config); tolerant of bad values. */
export function draftFromConfig(value: unknown): FormDraft {
  const input = (value !== null && typeof value === 'object' ? value : {}) as Record<string, unknown>;
  const defaults = parseExperimentConfig({});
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
  const network = (input.network ?? {}) as { hidden?: unknown };
  const hidden = Array.isArray(network.hidden) ? network.hidden.join(',') : defaults.network.hidden.join(',');
  const fitness = (input.fitness ?? {}) as { preset?: unknown; weights?: unknown; terminate?: unknown; critic?: unknown };
  const weightsIn = (fitness.weights !== null && typeof fitness.weights === 'object' ? fitness.weights : {}) as Record<string, unknown>;
  const weights = Object.fromEntries(TERMS.map((t) => [t, text(weightsIn[t])])) as Record<FitnessTermId, string>;
  const optimizerIn = (input.optimizer ?? {}) as { id?: unknown; params?: unknown };
  const optimizer = typeof optimizerIn.id === 'string' ? optimizerIn.id : defaults.optimizer.id;
  const paramsIn = (optimizerIn.params !== null && typeof optimizerIn.params === 'object' ? optimizerIn.params : {}) as Record<string, unknown>;
  const pick = (key: string, fallback: unknown) => text(input[key] ?? fallback);
  return {
    skeleton,
    customSkeleton,
    observation: pick('observation', defaults.observation),
    hidden,
    fitnessPreset: text(fitness.preset ?? defaults.fitness.preset),
    terminate: fitness.terminate === true ? 'yes' : fitness.terminate === false ? 'no' : '',
    weights,
    critic: fitness.critic,
    optimizer,
    params: paramsDraft(optimizer, paramsIn),
    noise: pick('noise', defaults.noise),
    seed: pick('seed', defaults.seed),
    population: pick('population', defaults.population),
    generations: pick('generations', defaults.generations),
    episodeSeconds: pick('episodeSeconds', defaults.episodeSeconds),
    initialPopulation: Array.isArray(input.initialPopulation) ? input.initialPopulation.filter((g): g is string => typeof g === 'string') : [],
  };
}

export const defaultDraft = (): FormDraft => draftFromConfig({});

/** The draft after the user picks another optimiser: its parameters start at their defaults. */
export function withOptimizer(draft: FormDraft, optimizer: string): FormDraft {
  return { ...draft, optimizer, params: paramsDraft(optimizer, {}) };
}

/** The JSON text a built-in skeleton starts the custom editor with. */
export function skeletonTemplate(id: string): string {
  const spec = builtInSkeletons[id] ?? builtInSkeletons['walker-v1']!;
  return JSON.stringify({ ...spec, id: spec.id.replace(/-v\d+$/, '_custom-v1') }, null, 2);
}

function fieldOfPath(path: string, draft: FormDraft): FieldKey {
  if (path === 'skeleton') return draft.skeleton === CUSTOM ? 'customSkeleton' : 'skeleton';
  if (path.startsWith('skeleton.') || path.startsWith('skeleton[')) return 'customSkeleton';
  if (path === 'observation' || path === 'noise' || path === 'seed' || path === 'population' || path === 'generations' || path === 'episodeSeconds') {
    return path;
  }
  if (path.startsWith('network')) return 'hidden';
  if (path === 'fitness.preset') return 'fitnessPreset';
  if (path === 'fitness.terminate') return 'terminate';
  if (path.startsWith('fitness.critic')) return (TERMS as string[]).includes('naturalness') ? ('weight.naturalness' as FieldKey) : 'form';
  const weight = /^fitness\.weights\.(\w+)/.exec(path);
  if (weight && (TERMS as string[]).includes(weight[1]!)) return `weight.${weight[1] as FitnessTermId}`;
  if (path === 'optimizer.id') return 'optimizer';
  const param = /^optimizer\.params\.(\w+)/.exec(path);
  if (param) return (OPTIMIZER_PARAMS[draft.optimizer] ?? []).some((p) => p.name === param[1]) ? `param.${param[1]}` : 'optimizer';
  if (path.startsWith('optimizer')) return 'optimizer';
  if (path.startsWith('initialPopulation')) return 'initialPopulation';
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
  const input: Record<string, unknown> = { version: 1 };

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
  if (parts.every((p) => /^\d+$/.test(p))) input.network = { hidden: parts.map(Number) };
  else add(errors, 'hidden', 'layer sizes are whole numbers separated by commas, e.g. 30,30,30');

  const weights: Record<string, number> = {};
  for (const term of TERMS) {
    const n = numberOf(draft.weights[term]);
    if (n === undefined) continue;
    if (Number.isNaN(n)) add(errors, `weight.${term}`, 'must be a number');
    else weights[term] = n;
  }
  const fitness: Record<string, unknown> = { preset: draft.fitnessPreset, weights };
  if (draft.terminate !== '') fitness.terminate = draft.terminate === 'yes';
  if (draft.critic !== undefined) fitness.critic = draft.critic;
  input.fitness = fitness;

  const params: Record<string, number> = {};
  for (const [name, value] of Object.entries(draft.params)) {
    const n = numberOf(value);
    if (n === undefined) continue;
    if (Number.isNaN(n)) add(errors, `param.${name}`, 'must be a number');
    else params[name] = n;
  }
  input.optimizer = { id: draft.optimizer, params };
  input.noise = draft.noise;

  for (const key of ['seed', 'population', 'generations', 'episodeSeconds'] as const) {
    const n = numberOf(draft[key]);
    if (n === undefined) add(errors, key, 'required');
    else if (Number.isNaN(n)) add(errors, key, 'must be a number');
    else input[key] = n;
  }
  input.initialPopulation = draft.initialPopulation;

  // Core's own validation, as the server and the workers will apply it.
  let config: ExperimentConfig | null = null;
  const checked = skeletonOk ? input : { ...input, skeleton: 'walker-v1', initialPopulation: [] };
  try {
    config = parseExperimentConfig(checked);
  } catch (e) {
    if (!(e instanceof ConfigError)) throw e;
    for (const issue of e.issues) {
      const field = fieldOfPath(issue.path, draft);
      if (!skeletonOk && (field === 'customSkeleton' || field === 'initialPopulation')) continue;
      add(errors, field, issue.path === 'optimizer.params' || field === 'form' ? `${issue.path}: ${issue.message}` : issue.message);
    }
  }
  const valid = Object.keys(errors).length === 0;
  return { input, config: valid && skeletonOk ? config : null, errors };
}

export const presetWeight = (preset: string, term: FitnessTermId): number =>
  (fitnessPresets as Record<string, { weights: Partial<Record<FitnessTermId, number>> }>)[preset]?.weights[term] ?? 0;
