import { CLIP_FPS, encodeClip } from '../clip/codec.js';
import { parseExperimentConfig, resolveExperiment, skeletonIdOf, type ResolvedExperiment } from '../config/experiment.js';
import { checkGenome, type Genome } from '../controller/genome.js';
import { ServoActuator } from '../controller/actuation.js';
import { advanceClock } from '../controller/clock.js';
import { ControllerKernel } from '../controller/kernel.js';
import { combineTerms, computeTerms, type EpisodeStats, type FitnessTerms } from '../fitness/terms.js';
import { motionFeatures } from '../critic/features.js';
import { CriticScorer } from '../critic/model.js';
import { bodyPlan, type BodyPlan } from '../gait/body-plan.js';
import { mirrorMaps, type MirrorMaps } from '../gait/mirror.js';
import { cos } from '../math/detmath.js';
import { wrapAngle, writeObservation } from '../observation/observation.js';
import { PHYSICS } from '../physics/constants.js';
import { CharacterWorld } from '../physics/world.js';
import { schedulePushes, type ScheduledPush } from '../scenario/pushes.js';
import { FLAT_SCENARIO, isPlainScenario, type Scenario } from '../scenario/scenario.js';
import { buildGround, type Ground } from '../scenario/terrain.js';
import type { ClipWorld } from '../clip/codec.js';

/** Physics steps per clip frame: 60 Hz physics recorded at 30 fps. */
const STEPS_PER_FRAME = Math.round(1 / (PHYSICS.timeStep * CLIP_FPS));

/**
 * An episode's fitness when the simulation produced a non-finite value
 * (it never should; this keeps a broken genome from poisoning a run).
 */
export const INVALID_FITNESS = -1e9;

export interface EpisodeResult {
  fitness: number;
  /** With several scenarios: the mean of each term (acrossScenarios mean) or the worst episode's terms (worst). */
  terms: FitnessTerms;
  /** Encoded clip (clip/codec.ts) of the first scenario; empty when not recorded. */
  clip: Uint8Array;
  /** Physics steps over every scenario. */
  steps: number;
  /** Whether any scenario's episode ended early. */
  terminated: boolean;
  /** Per scenario, in config order, when the config lists scenarios. */
  scenarios?: ScenarioResult[];
}

/** One scenario's episode of a genome. */
export interface ScenarioResult {
  fitness: number;
  terms: FitnessTerms;
  steps: number;
  terminated: boolean;
}

/** A scenario with what its episodes need, built once per runner. */
interface PreparedScenario {
  scenario: Scenario;
  /** undefined for flat ground. */
  ground: Ground | undefined;
  pushes: ScheduledPush[];
  /** What its clips carry; undefined for the plain world (flat, no pushes): a version 1 clip. */
  clipWorld: ClipWorld | undefined;
}

export interface EpisodeOptions {
  /** Record and encode the clip (default true). */
  recordClip?: boolean;
  /**
   * Receives the applied torques, step by step, joint by joint (length
   * steps * joints); with servo actuation, the torques the motors applied
   * (solved by the engine, so replayTorques only approximates that motion).
   */
  torqueLog?: Float64Array;
  /** Ignore the config's termination rule (benchmarks run every step). */
  ignoreTermination?: boolean;
}

/**
 * Runs episodes of one experiment. Deterministic: an episode depends only on
 * the config and the genome (randomness belongs to the optimiser, never to
 * the physics). Holds reusable buffers, so use one instance per thread.
 */
export class EpisodeRunner {
  readonly experiment: ResolvedExperiment;
  private readonly kernel: ControllerKernel;
  private readonly frames: Float32Array;
  private readonly critic: CriticScorer | undefined;
  private readonly servo: ServoActuator | undefined;
  private readonly scenarios: PreparedScenario[];
  private readonly plan: BodyPlan;
  /** Present only when the asymmetry term is weighed: it costs a second network pass per step. */
  private readonly mirror: { maps: MirrorMaps; actual: Float32Array; state: Float32Array } | undefined;
  private readonly torques: Float64Array;

  constructor(experiment: ResolvedExperiment) {
    this.experiment = experiment;
    this.kernel = new ControllerKernel(experiment.layout);
    const { control } = experiment.config;
    this.servo = control.actuation === 'servo' ? new ServoActuator(experiment.skeleton, control.servoGain) : undefined;
    const critic = experiment.config.fitness.critic;
    this.critic = critic ? new CriticScorer(critic) : undefined;
    this.frames = new Float32Array((Math.floor(experiment.steps / STEPS_PER_FRAME) + 1) * experiment.skeleton.bodies.length * 3);
    this.scenarios = (experiment.config.scenarios ?? [FLAT_SCENARIO]).map((scenario) => prepareScenario(scenario, experiment));
    this.plan = bodyPlan(experiment.skeleton);
    const joints = experiment.skeleton.joints.length;
    this.torques = new Float64Array(joints);
    // Without mirrored bodies there is no mirror image to compare with (the term stays 0).
    this.mirror =
      (experiment.weights.asymmetry ?? 0) !== 0 && this.plan.bodyPairs.length > 0
        ? {
            maps: mirrorMaps(experiment.skeleton, experiment.config.observation, this.plan),
            actual: new Float32Array(experiment.layout.sizes.at(-1)!),
            state: new Float32Array(experiment.layout.sizes[0]!),
          }
        : undefined;
  }

  /**
   * One episode per scenario (one, on flat ground, without `scenarios`);
   * the fitness is their mean, or the worst with acrossScenarios "worst".
   */
  run(genome: Genome, options: EpisodeOptions = {}): EpisodeResult {
    checkGenome(genome, this.experiment.layout);
    this.kernel.load(genome);
    if (this.experiment.config.scenarios === undefined) return this.runScenario(this.scenarios[0]!, genome, options);
    const results: EpisodeResult[] = this.scenarios.map((scenario, i) => this.runScenario(scenario, genome, i === 0 ? options : { ...options, recordClip: false }));
    const scenarios = results.map(({ fitness, terms, steps, terminated }) => ({ fitness, terms, steps, terminated }));
    const steps = results.reduce((n, r) => n + r.steps, 0);
    const terminated = results.some((r) => r.terminated);
    const clip = results[0]!.clip;
    if (this.experiment.config.fitness.acrossScenarios === 'worst') {
      let worst = results[0]!;
      for (const result of results) if (result.fitness < worst.fitness) worst = result;
      return { fitness: worst.fitness, terms: worst.terms, clip, steps, terminated, scenarios };
    }
    const terms = { ...results[0]!.terms };
    for (const key of Object.keys(terms) as (keyof FitnessTerms)[]) {
      let sum = 0;
      for (const result of results) sum += result.terms[key];
      terms[key] = sum / results.length;
    }
    let sum = 0;
    for (const result of results) sum += result.fitness;
    return { fitness: sum / results.length, terms, clip, steps, terminated, scenarios };
  }

  private runScenario(prepared: PreparedScenario, genome: Genome, options: EpisodeOptions): EpisodeResult {
    const { skeleton, config, steps } = this.experiment;
    const recordClip = options.recordClip ?? true;
    // The critic judges the recorded motion, so its frames are kept even when no clip is wanted.
    const recordFrames = recordClip || this.critic !== undefined;
    const terminate = this.experiment.terminate && !options.ignoreTermination;
    const terminateOnContact = this.experiment.terminateOnContact && !options.ignoreTermination;
    const world = new CharacterWorld(skeleton, prepared.ground);
    const pushes = prepared.pushes;
    let nextPush = 0;
    const pelvis = world.bodies[world.pelvisIndex]!;
    const pelvisSpawnAngle = world.spawnAngles[world.pelvisIndex]!;
    const footIndices = world.footIndices;
    const feet = footIndices.map((i) => world.bodies[i]!);
    const footSpawnY = feet.map((f) => f.getWorldCenter().y);
    const jointCount = skeleton.joints.length;
    const applied = this.torques;
    const joints = world.joints;
    const kernel = this.kernel;
    const servo = this.servo;
    const mirror = this.mirror;
    const { clockHz } = config.control;
    const adaptiveClock = config.control.clock === 'adaptive';
    let phase = 0;
    const { nonFeet, standingHeight } = this.plan;

    const start = pelvis.getWorldCenter();
    const stats: EpisodeStats = {
      steps: 0,
      seconds: 0,
      terminated: false,
      pelvisStartX: start.x,
      pelvisEndX: start.x,
      pelvisStartY: start.y,
      pelvisMaxY: start.y,
      uprightSum: 0,
      footMaxRise: 0,
      effortSum: 0,
      standingSteps: 0,
      dt: PHYSICS.timeStep,
      naturalness: 0,
      tiltSquares: 0,
      spinSquares: 0,
      crouchSum: 0,
      nonFootContactSteps: 0,
      positiveWork: 0,
      asymmetrySum: 0,
      flightSteps: 0,
      plannedSeconds: config.episodeSeconds,
      froudeSpeed: this.plan.froudeSpeed,
      weight: this.plan.mass * -PHYSICS.gravity,
    };
    let frameCount = 0;
    if (recordFrames) frameCount = this.recordFrame(world, frameCount);

    for (let s = 0; s < steps; s++) {
      while (nextPush < pushes.length && pushes[nextPush]!.step === s) {
        const push = pushes[nextPush++]!;
        world.push(push.body, push.x, push.y);
      }
      writeObservation(world, config.observation, s * PHYSICS.timeStep, config.episodeSeconds, kernel.input, clockHz, adaptiveClock ? phase : undefined);
      let outputs = kernel.forward(genome);
      if (mirror) {
        // The same network on the mirrored state: a symmetric controller answers the mirrored action.
        const { maps, actual, state } = mirror;
        actual.set(outputs);
        const input = kernel.input;
        state.set(input);
        for (let i = 0; i < state.length; i++) input[i] = maps.sign[i]! * state[maps.source[i]!]!;
        const mirrored = kernel.forward(genome);
        let squares = 0;
        for (let j = 0; j < jointCount; j++) {
          const d = mirrored[j]! - actual[maps.action[j]!]!;
          squares += d * d;
        }
        stats.asymmetrySum += squares / jointCount;
        outputs = actual;
      }
      if (adaptiveClock) phase = advanceClock(phase, clockHz, outputs[jointCount]!, PHYSICS.timeStep);
      if (servo) {
        servo.drive(world, outputs);
        world.step();
        stats.effortSum += servo.effort(world, applied);
      } else {
        stats.effortSum += world.applyControls(outputs, applied);
        world.step();
      }
      if (options.torqueLog) options.torqueLog.set(applied, s * jointCount);
      stats.steps = s + 1;
      for (let j = 0; j < jointCount; j++) {
        const power = applied[j]! * joints[j]!.getJointSpeed();
        if (power > 0) stats.positiveWork += power * PHYSICS.timeStep;
      }

      const centre = pelvis.getWorldCenter();
      if (centre.y > stats.pelvisMaxY) stats.pelvisMaxY = centre.y;
      const tilt = pelvis.getAngle() - pelvisSpawnAngle;
      stats.uprightSum += cos(tilt);
      const wrapped = wrapAngle(tilt);
      stats.tiltSquares += wrapped * wrapped;
      const spin = pelvis.getAngularVelocity();
      stats.spinSquares += spin * spin;
      for (let f = 0; f < feet.length; f++) {
        const rise = feet[f]!.getWorldCenter().y - footSpawnY[f]!;
        if (rise > stats.footMaxRise) stats.footMaxRise = rise;
      }
      // Height above the ground under the pelvis (on flat ground, y itself).
      const height = centre.y - world.groundHeight(centre.x);
      if (height < standingHeight) stats.crouchSum += 1 - height / standingHeight;
      const standing = height >= skeleton.pelvisMinHeight;
      if (standing) stats.standingSteps++;
      let contact = false;
      for (let i = 0; i < nonFeet.length && !contact; i++) contact = world.touchesGround(nonFeet[i]!);
      if (contact) stats.nonFootContactSteps++;
      if (feet.length > 0) {
        let grounded = false;
        for (let f = 0; f < footIndices.length && !grounded; f++) grounded = world.touchesGround(footIndices[f]!);
        if (!grounded) stats.flightSteps++;
      }
      if (recordFrames && stats.steps % STEPS_PER_FRAME === 0) frameCount = this.recordFrame(world, frameCount);
      if ((terminate && !standing) || (terminateOnContact && contact)) {
        stats.terminated = true;
        break;
      }
    }
    stats.pelvisEndX = pelvis.getWorldCenter().x;
    stats.seconds = stats.steps * PHYSICS.timeStep;
    if (this.critic) {
      const score = this.critic.score(motionFeatures({ flat: this.frames, frameCount, fps: CLIP_FPS }, skeleton, config.episodeSeconds));
      const fullAt = config.fitness.naturalnessFullAt;
      // The critic's score of a walk: in proportion to the distance below fitness.naturalnessFullAt.
      stats.naturalness = fullAt === undefined ? score : score * Math.min(1, Math.max(0, (stats.pelvisEndX - stats.pelvisStartX) / fullAt));
    }

    const terms = computeTerms(stats);
    const fitness = combineTerms(terms, this.experiment.weights);
    const bodyNames = skeleton.bodies.map((b) => b.name);
    return {
      fitness: Number.isFinite(fitness) ? fitness : INVALID_FITNESS,
      terms,
      clip: recordClip ? encodeClip(skeletonIdOf(config), bodyNames, CLIP_FPS, this.frames, frameCount, prepared.clipWorld) : new Uint8Array(0),
      steps: stats.steps,
      terminated: stats.terminated,
    };
  }

  private recordFrame(world: CharacterWorld, frame: number): number {
    let o = frame * world.bodies.length * 3;
    for (let b = 0; b < world.bodies.length; b++) {
      const body = world.bodies[b]!;
      const p = body.getPosition();
      this.frames[o++] = p.x;
      this.frames[o++] = p.y;
      this.frames[o++] = body.getAngle() - world.spawnAngles[b]!;
    }
    return frame + 1;
  }
}

function prepareScenario(scenario: Scenario, experiment: ResolvedExperiment): PreparedScenario {
  const ground = scenario.terrain.kind === 'flat' ? undefined : buildGround(scenario.terrain);
  const pushes = schedulePushes(scenario, experiment.skeleton);
  const clipWorld = isPlainScenario(scenario)
    ? undefined
    : {
        terrain: scenario.terrain.kind,
        ground: (ground ?? buildGround(scenario.terrain)).pieces,
        pushes: pushes.map((p) => ({ time: p.step * PHYSICS.timeStep, body: p.body, x: p.x, y: p.y })),
      };
  return { scenario, ground, pushes, clipWorld };
}

/** The single-genome path (the server re-simulates uploads with it). */
export function runEpisode(configInput: unknown, genome: Genome, options?: EpisodeOptions): EpisodeResult {
  return new EpisodeRunner(resolveExperiment(parseExperimentConfig(configInput))).run(genome, options);
}

/** The batched path: a whole population, in order. */
export function evaluatePopulation(runner: EpisodeRunner, genomes: readonly Genome[], options?: EpisodeOptions): EpisodeResult[] {
  return genomes.map((genome) => runner.run(genome, options));
}

/**
 * Physics alone: replays recorded torques (from EpisodeOptions.torqueLog)
 * without observation, controller or fitness. Returns the pelvis body's final
 * position x (as recorded in clips).
 */
export function replayTorques(experiment: ResolvedExperiment, torqueLog: Float64Array, steps: number): number {
  const world = new CharacterWorld(experiment.skeleton);
  const joints = experiment.skeleton.joints.length;
  for (let s = 0; s < steps; s++) {
    world.applyTorques(torqueLog.subarray(s * joints, (s + 1) * joints));
    world.step();
  }
  return world.bodies[world.pelvisIndex]!.getPosition().x;
}
