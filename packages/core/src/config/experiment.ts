import { z } from 'zod';
import { decodeGenome } from '../controller/genome.js';
import { criticModelSchema } from '../critic/model.js';
import { ACTUATIONS } from '../controller/actuation.js';
import { CLOCK_MODES, controllerOutputs } from '../controller/clock.js';
import { networkLayout, type NetworkLayout } from '../controller/layout.js';
import { FITNESS_PRESET_IDS, fitnessPresets, type FitnessPreset, type FitnessPresetId } from '../fitness/presets.js';
import { FITNESS_TERM_IDS, type FitnessTermId } from '../fitness/terms.js';
import { PHYSICS } from '../physics/constants.js';
import { SCENARIO_COMBINES, scenariosSchema } from '../scenario/scenario.js';
import { OBSERVATION_PRESETS, observationSize } from '../observation/observation.js';
import { optimizers } from '../optim/registry.js';
import { getBuiltInSkeleton, resolveSkeletonId } from '../skeleton/registry.js';
import { formatPath, skeletonSpecSchema, type SkeletonSpec } from '../skeleton/spec.js';

/**
 * ExperimentConfig: one validated JSON object that fully determines a run.
 * Parsing fills every default, so a stored config says everything; parsing
 * a parsed config again gives it back unchanged.
 *
 * Bounds keep any valid config cheap enough to re-simulate on the server.
 */
/**
 * Version 2 changed the defaults (see CONFIG_DEFAULTS) and added `control`;
 * version 3 changed them again, for gaits a person would call walking: the
 * `natural-walk` fitness with its priors, an adaptive clock, a symmetric
 * network. A config says its version; one without a version is
 * read as the newest. An older config is read with its own version's
 * defaults, so every config stored before a version keeps its meaning bit
 * for bit.
 */
export const CONFIG_VERSION = 3;
export const CONFIG_VERSIONS = [1, 2, 3] as const;
export type ConfigVersion = (typeof CONFIG_VERSIONS)[number];
export const LIMITS = {
  maxEpisodeSeconds: 60,
  maxHiddenLayers: 6,
  maxLayerUnits: 256,
  minPopulation: 4,
  maxPopulation: 4096,
  maxGenerations: 100_000,
  maxSeed: 0xffff_ffff,
} as const;

/**
 * The defaults of each config version, for the fields whose default changed.
 * Version 1's are the paper's setting (21:30:30:30:4 torque network, its
 * observation, DE, distance). Version 2's find a gait fast: a clocked,
 * centred observation, target-angle (servo) actuation, separable CMA-ES, and a
 * fitness that pays for distance and for staying up. Version 3's find a
 * natural one: the natural-walk priors (effort, torso, crouch, pace, symmetry,
 * nothing but the feet on the ground), a clock the network can speed up or
 * slow down, symmetric networks (docs/gaits.md has the
 * measurements behind every choice). `clock` and `symmetric` are absent from
 * older versions' configs, which means fixed and not symmetric.
 */
export const CONFIG_DEFAULTS = {
  1: { observation: 'paper', hidden: [30, 30, 30], optimizer: 'de', population: 64, generations: 100, fitnessPreset: 'walk', actuation: 'torque', clockHz: 0.8 },
  2: { observation: 'gait', hidden: [8], optimizer: 'sep-cma-es', population: 32, generations: 150, fitnessPreset: 'steady-walk', actuation: 'servo', clockHz: 0.8 },
  3: {
    observation: 'gait',
    hidden: [8],
    optimizer: 'sep-cma-es',
    population: 32,
    generations: 188,
    fitnessPreset: 'natural-walk',
    actuation: 'servo',
    clockHz: 1.1,
    clock: 'adaptive',
    symmetric: true,
    starts: { count: 2, trial: 47 },
  },
} as const satisfies Record<ConfigVersion, object>;
/**
 * Named starting points (the studio's presets, `pnpm batch --preset`).
 * `paper` is the setting of Kenwright's paper exactly: version 1's defaults.
 */
export const CONFIG_PRESETS = {
  default: {
    label: 'Walks naturally (default)',
    description:
      'natural-walk priors (effort, an upright torso, no crouch, a walking pace, left-right symmetry, only the feet on the ground), an adaptive gait clock, servo joints, separable CMA-ES: a walking gait in a few thousand evaluations',
    config: {},
  },
  fast: {
    label: 'Walks fast (version 2)',
    description: 'the version 2 defaults: distance while staying up, with no posture priors; finds motion fast, often with a pitching torso or a limp',
    config: { version: 2 },
  },
  paper: {
    label: "The paper's setting",
    description: "Kenwright's setting: a 21:30:30:30:4 network on the paper's observation, joint torques, differential evolution, distance",
    config: { version: 1 },
  },
} as const satisfies Record<string, { label: string; description: string; config: object }>;
export type ConfigPresetId = keyof typeof CONFIG_PRESETS;

export const DEFAULT_HIDDEN_LAYERS: readonly number[] = CONFIG_DEFAULTS[CONFIG_VERSION].hidden;
export const NOISE_KINDS = ['builtin', 'seeded', 'chaos'] as const;
/** The most independent starts a run may have (optimizer.starts.count). */
export const MAX_STARTS = 8;
const NEWEST = CONFIG_DEFAULTS[CONFIG_VERSION];

const controlSchema = z
  .object({
    /** How outputs move the joints (controller/actuation.ts): `torque` (version 1's) or `servo` target angles. */
    actuation: z.enum(ACTUATIONS).default(NEWEST.actuation),
    /** Servo motor speed per radian of error (1/s); actuation `servo` only. */
    servoGain: z.number().positive().max(100).default(10),
    /** The gait clock of observation `gait` (Hz): its sin and cos are inputs. */
    clockHz: z.number().positive().max(10).default(0.8),
    /**
     * `fixed` (absent means fixed): the clock runs at clockHz. `adaptive`: the
     * network has one more output, u, and the clock's phase advances at
     * clockHz · (1 + CLOCK_SPAN · u) (controller/clock.ts), so the controller
     * sets its own cadence and can speed it up, slow it or reset it on a
     * footfall, as a central pattern generator with feedback does.
     */
    clock: z.enum(CLOCK_MODES).optional(),
  })
  .strict();

const termWeightsSchema = z.partialRecord(z.enum(FITNESS_TERM_IDS as [FitnessTermId, ...FitnessTermId[]]), z.number().finite());

const fitnessSchema = z
  .object({
    preset: z.enum(FITNESS_PRESET_IDS as [FitnessPresetId, ...FitnessPresetId[]]).default(NEWEST.fitnessPreset),
    /** Overrides of the preset's weights, by term id; 0 removes a term. */
    weights: termWeightsSchema.default({}),
    /** End episodes when the pelvis drops below the skeleton's pelvisMinHeight; default from the preset. */
    terminate: z.boolean().optional(),
    /** End episodes when a body other than the feet touches the ground; default from the preset (false for all but natural-walk). */
    terminateOnContact: z.boolean().optional(),
    /** The naturalness critic the `naturalness` term scores with (carried in the config so re-simulation matches). */
    critic: criticModelSchema.optional(),
    /**
     * Metres forward (over the episode) from which the critic's score counts
     * in full; below, in proportion to the distance (0 at or behind the
     * start). A crowd's critic likes calm motion, and a motion that stands
     * still or shuffles is calm: with a weight of several metres the
     * optimiser gave up metres for it (docs/crowd-loop.md). Absent: the score
     * counts whatever the distance, as before.
     */
    naturalnessFullAt: z.number().positive().finite().optional(),
    /** With several scenarios: a genome's fitness is the mean of its episodes' (default), or the worst. */
    acrossScenarios: z.enum(SCENARIO_COMBINES).optional(),
  })
  .strict()
  .superRefine((fitness, ctx) => {
    if ((fitness.weights.naturalness ?? 0) !== 0 && fitness.critic === undefined) {
      ctx.addIssue({ code: 'custom', path: ['critic'], message: 'the naturalness term needs a critic model (fitness.critic)', input: fitness });
    }
  });

const optimizerSchema = z
  .object({
    id: z.string().default(NEWEST.optimizer),
    params: z.record(z.string(), z.unknown()).default({}),
    /**
     * Several independent starts (absent or a count of 1 means one): `count` searches, each
     * from a generation 0 of its own, run one after the other for `trial`
     * generations each; the start with the best fitness then has the rest of
     * the run (run/run.ts). Which start a search lands in decides most of
     * where it ends (docs/gaits.md), and a few hundred evaluations tell a
     * doomed start from a good one.
     */
    starts: z
      .object({
        count: z.int().min(1).max(MAX_STARTS),
        trial: z.int().min(1),
      })
      .strict()
      .optional(),
  })
  .strict();

const baseSchema = z
  .object({
    version: z.union([z.literal(1), z.literal(2), z.literal(3)], { error: `version must be one of ${CONFIG_VERSIONS.join(', ')}` }).default(CONFIG_VERSION),
    /** A built-in skeleton's id or short name ("walker" means the newest walker), or a whole SkeletonSpec. */
    skeleton: z.union([z.string(), skeletonSpecSchema]).default('walker-v1'),
    observation: z.enum(OBSERVATION_PRESETS).default(NEWEST.observation),
    network: z
      .object({
        hidden: z
          .array(z.int().min(1).max(LIMITS.maxLayerUnits))
          .max(LIMITS.maxHiddenLayers)
          .default([...NEWEST.hidden]),
        /**
         * A symmetric network (absent means no): every genome the run
         * evaluates is the symmetric part of the optimiser's candidate, a
         * network that is its own mirror image (gait/mirror.ts), which
         * answers the mirrored state with the mirrored action, so the legs
         * do alike half a cycle apart. Skeletons without mirrored bodies
         * ignore it. Seeded genomes enter as their symmetric part.
         */
        symmetric: z.boolean().optional(),
      })
      .strict()
      .prefault({}),
    control: controlSchema.prefault({}),
    fitness: fitnessSchema.prefault({}),
    optimizer: optimizerSchema.prefault({}),
    noise: z.enum(NOISE_KINDS).default('seeded'),
    seed: z.int().min(0).max(LIMITS.maxSeed).default(1),
    population: z.int().min(LIMITS.minPopulation).max(LIMITS.maxPopulation).default(NEWEST.population),
    generations: z.int().min(1).max(LIMITS.maxGenerations).default(NEWEST.generations),
    episodeSeconds: z.number().positive().max(LIMITS.maxEpisodeSeconds).default(10),
    /** Base64 little-endian float32 genomes placed, in order, at the start of generation 0. */
    initialPopulation: z.array(z.string()).max(LIMITS.maxPopulation).default([]),
    /** The situations each genome is evaluated in (scenario/scenario.ts); absent: flat ground, no pushes. */
    scenarios: scenariosSchema.optional(),
  })
  .strict();

const isRecord = (value: unknown): value is Record<string, unknown> => value !== null && typeof value === 'object' && !Array.isArray(value);

const isVersion = (value: unknown): value is ConfigVersion => (CONFIG_VERSIONS as readonly unknown[]).includes(value);

/** Fills every field whose default depends on the version with its version's default (the newest for a config without one). */
function withVersionDefaults(input: unknown): unknown {
  if (!isRecord(input)) return input;
  const version = input.version === undefined ? CONFIG_VERSION : input.version;
  if (!isVersion(version)) return input;
  const defaults: (typeof CONFIG_DEFAULTS)[ConfigVersion] = CONFIG_DEFAULTS[version];
  const out: Record<string, unknown> = { ...input };
  const fill = (key: string, nested: string | undefined, value: unknown) => {
    if (nested === undefined) {
      if (out[key] === undefined) out[key] = value;
      return;
    }
    const inner = out[key];
    if (inner === undefined) out[key] = { [nested]: value };
    else if (isRecord(inner) && inner[nested] === undefined) out[key] = { ...inner, [nested]: value };
  };
  fill('observation', undefined, defaults.observation);
  fill('network', 'hidden', [...defaults.hidden]);
  fill('optimizer', 'id', defaults.optimizer);
  fill('population', undefined, defaults.population);
  fill('generations', undefined, defaults.generations);
  fill('fitness', 'preset', defaults.fitnessPreset);
  fill('control', 'actuation', defaults.actuation);
  fill('control', 'clockHz', defaults.clockHz);
  if ('clock' in defaults) fill('control', 'clock', defaults.clock);
  if ('symmetric' in defaults) fill('network', 'symmetric', defaults.symmetric);
  if ('starts' in defaults) fill('optimizer', 'starts', { ...defaults.starts });
  return out;
}

export const experimentConfigSchema = z.preprocess(withVersionDefaults, baseSchema).transform((config, ctx) => {
  let skeleton: string | SkeletonSpec = config.skeleton;
  let spec: SkeletonSpec;
  if (typeof skeleton === 'string') {
    const id = resolveSkeletonId(skeleton);
    if (id === undefined) {
      ctx.addIssue({ code: 'custom', path: ['skeleton'], message: `unknown skeleton "${skeleton}"`, input: skeleton });
      return z.NEVER;
    }
    skeleton = id;
    spec = getBuiltInSkeleton(id);
  } else {
    spec = skeleton;
  }

  const optimizer = optimizers.get(config.optimizer.id);
  if (!optimizer) {
    ctx.addIssue({
      code: 'custom',
      path: ['optimizer', 'id'],
      message: `unknown optimizer "${config.optimizer.id}" (known: ${[...optimizers.keys()].join(', ')})`,
      input: config.optimizer.id,
    });
    return z.NEVER;
  }
  const params = optimizer.paramsSchema.safeParse(config.optimizer.params);
  if (!params.success) {
    for (const issue of params.error.issues) {
      ctx.addIssue({ code: 'custom', path: ['optimizer', 'params', ...(issue.path as (string | number)[])], message: issue.message, input: config.optimizer.params });
    }
    return z.NEVER;
  }

  // Version 1 configs were stored without this check (ga's elitism was checked only when a run started),
  // and a stored config must keep parsing.
  const populationProblem = config.version >= 2 ? optimizer.populationProblem?.(config.population, params.data) : undefined;
  if (populationProblem !== undefined) {
    ctx.addIssue({ code: 'custom', path: ['population'], message: populationProblem, input: config.population });
    return z.NEVER;
  }

  if (config.control.actuation === 'servo') {
    // Output 0 is the spawn pose (joint angle 0), so the servo needs 0 within every joint's range.
    const joint = spec.joints.find((j) => j.lowerAngle > 0 || j.upperAngle < 0);
    if (joint) {
      ctx.addIssue({
        code: 'custom',
        path: ['control', 'actuation'],
        message: `servo actuation needs angle 0 (the spawn pose) within every joint's range; joint "${joint.name}" has [${joint.lowerAngle}, ${joint.upperAngle}] (use actuation "torque", or a skeleton whose spawn pose is inside its limits)`,
        input: config.control.actuation,
      });
      return z.NEVER;
    }
  }

  const bodyNames = new Set(spec.bodies.map((b) => b.name));
  const unknownBody = (name: string) => `no body "${name}" in skeleton ${spec.id} (its bodies: ${[...bodyNames].join(', ')})`;
  config.scenarios?.forEach((scenario, i) => {
    scenario.pushes.forEach((push, p) => {
      if (!bodyNames.has(push.body)) ctx.addIssue({ code: 'custom', path: ['scenarios', i, 'pushes', p, 'body'], message: unknownBody(push.body), input: push.body });
      if (push.time >= config.episodeSeconds) {
        ctx.addIssue({ code: 'custom', path: ['scenarios', i, 'pushes', p, 'time'], message: `the push at ${push.time} s comes after the episode's end (episodeSeconds ${config.episodeSeconds})`, input: push.time });
      }
    });
    const random = scenario.randomPushes;
    if (random?.body !== undefined && !bodyNames.has(random.body)) ctx.addIssue({ code: 'custom', path: ['scenarios', i, 'randomPushes', 'body'], message: unknownBody(random.body), input: random.body });
    if (random && random.to >= config.episodeSeconds) {
      ctx.addIssue({ code: 'custom', path: ['scenarios', i, 'randomPushes', 'to'], message: `pushes up to ${random.to} s would come after the episode's end (episodeSeconds ${config.episodeSeconds})`, input: random.to });
    }
  });

  const layout = networkLayout([observationSize(spec, config.observation), ...config.network.hidden, controllerOutputs(spec, config.control)]);
  if (spec.joints.length === 0) {
    ctx.addIssue({ code: 'custom', path: ['skeleton'], message: 'the skeleton has no joints, so there is nothing to control', input: config.skeleton });
    return z.NEVER;
  }
  if (config.initialPopulation.length > config.population) {
    ctx.addIssue({
      code: 'custom',
      path: ['initialPopulation'],
      message: `initialPopulation has ${config.initialPopulation.length} genomes but population is ${config.population}`,
      input: config.initialPopulation,
    });
  }
  config.initialPopulation.forEach((text, i) => {
    const problem = genomeProblem(text, layout);
    if (problem) ctx.addIssue({ code: 'custom', path: ['initialPopulation', i], message: problem, input: text });
  });

  return { ...config, skeleton, optimizer: { ...config.optimizer, params: params.data as Record<string, unknown> } };
});

function genomeProblem(text: string, layout: NetworkLayout): string | undefined {
  let genome: Float32Array;
  try {
    genome = decodeGenome(text);
  } catch (error) {
    return (error as Error).message;
  }
  if (genome.length !== layout.genomeLength) {
    return `genome has ${genome.length} values but the network ${layout.sizes.join(':')} needs ${layout.genomeLength}`;
  }
  const bad = genome.findIndex((v) => !Number.isFinite(v));
  return bad >= 0 ? `genome value ${bad} is not a finite number` : undefined;
}

export type ExperimentConfig = z.output<typeof experimentConfigSchema>;
export type ExperimentConfigInput = z.input<typeof baseSchema>;

export class ConfigError extends Error {
  override readonly name = 'ConfigError';
  constructor(
    message: string,
    /** Each problem with the path of the field it concerns. */
    readonly issues: { path: string; message: string }[],
  ) {
    super(message);
  }
}

function configError(title: string, error: z.ZodError): ConfigError {
  const issues = error.issues.map((issue) => ({ path: formatPath(issue.path as (string | number)[]), message: issue.message }));
  return new ConfigError(`${title}:\n${issues.map((i) => `${i.path}: ${i.message}`).join('\n')}`, issues);
}

/** Validates and fills defaults; throws a ConfigError whose message names each bad field. */
export function parseExperimentConfig(input: unknown): ExperimentConfig {
  const parsed = experimentConfigSchema.safeParse(input);
  if (parsed.success) return parsed.data;
  throw configError('invalid experiment config', parsed.error);
}

/** Everything a parsed config implies, computed once. */
export interface ResolvedExperiment {
  config: ExperimentConfig;
  skeleton: SkeletonSpec;
  layout: NetworkLayout;
  weights: Partial<Record<FitnessTermId, number>>;
  terminate: boolean;
  terminateOnContact: boolean;
  /** Physics steps per episode. */
  steps: number;
}

export function resolveExperiment(config: ExperimentConfig): ResolvedExperiment {
  const skeleton = skeletonSpecOf(config);
  const preset: FitnessPreset = fitnessPresets[config.fitness.preset];
  return {
    config,
    skeleton,
    layout: networkLayout([observationSize(skeleton, config.observation), ...config.network.hidden, controllerOutputs(skeleton, config.control)]),
    weights: { ...preset.weights, ...config.fitness.weights },
    terminate: config.fitness.terminate ?? preset.terminate,
    terminateOnContact: config.fitness.terminateOnContact ?? preset.terminateOnContact ?? false,
    steps: Math.round(config.episodeSeconds / PHYSICS.timeStep),
  };
}

/** The config's skeleton: a built-in one by id, or the custom spec it carries. */
export function skeletonSpecOf(config: ExperimentConfig): SkeletonSpec {
  return typeof config.skeleton === 'string' ? getBuiltInSkeleton(config.skeleton) : config.skeleton;
}

export function skeletonIdOf(config: ExperimentConfig): string {
  return typeof config.skeleton === 'string' ? config.skeleton : config.skeleton.id;
}

/** JSON Schema (draft 2020-12) of the config as a user writes it. */
export function experimentConfigJsonSchema(): object {
  return z.toJSONSchema(baseSchema, { io: 'input', unrepresentable: 'any' });
}

/** Parses a user's SkeletonSpec on its own, with errors that name the field. */
export function parseSkeletonSpec(input: unknown): SkeletonSpec {
  const parsed = skeletonSpecSchema.safeParse(input);
  if (parsed.success) return parsed.data;
  throw configError('invalid skeleton', parsed.error);
}
