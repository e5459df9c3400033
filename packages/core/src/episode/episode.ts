import { CLIP_FPS, encodeClip } from '../clip/codec.js';
import { parseExperimentConfig, resolveExperiment, skeletonIdOf, type ResolvedExperiment } from '../config/experiment.js';
import { checkGenome, type Genome } from '../controller/genome.js';
import { ServoActuator } from '../controller/actuation.js';
import { ControllerKernel } from '../controller/kernel.js';
import { combineTerms, computeTerms, type EpisodeStats, type FitnessTerms } from '../fitness/terms.js';
import { motionFeatures } from '../critic/features.js';
import { CriticScorer } from '../critic/model.js';
import { cos } from '../math/detmath.js';
import { writeObservation } from '../observation/observation.js';
import { PHYSICS } from '../physics/constants.js';
import { CharacterWorld } from '../physics/world.js';

/** Physics steps per clip frame: 60 Hz physics recorded at 30 fps. */
const STEPS_PER_FRAME = Math.round(1 / (PHYSICS.timeStep * CLIP_FPS));

/**
 * An episode's fitness when the simulation produced a non-finite value
 * (it never should; this keeps a broken genome from poisoning a run).
 */
export const INVALID_FITNESS = -1e9;

export interface EpisodeResult {
  fitness: number;
  terms: FitnessTerms;
  /** Encoded clip (clip/codec.ts); empty when not recorded. */
  clip: Uint8Array;
  steps: number;
  terminated: boolean;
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

  constructor(experiment: ResolvedExperiment) {
    this.experiment = experiment;
    this.kernel = new ControllerKernel(experiment.layout);
    const { control } = experiment.config;
    this.servo = control.actuation === 'servo' ? new ServoActuator(experiment.skeleton, control.servoGain) : undefined;
    const critic = experiment.config.fitness.critic;
    this.critic = critic ? new CriticScorer(critic) : undefined;
    this.frames = new Float32Array((Math.floor(experiment.steps / STEPS_PER_FRAME) + 1) * experiment.skeleton.bodies.length * 3);
  }

  run(genome: Genome, options: EpisodeOptions = {}): EpisodeResult {
    const { skeleton, config, steps, layout } = this.experiment;
    checkGenome(genome, layout);
    this.kernel.load(genome);
    const recordClip = options.recordClip ?? true;
    // The critic judges the recorded motion, so its frames are kept even when no clip is wanted.
    const recordFrames = recordClip || this.critic !== undefined;
    const terminate = this.experiment.terminate && !options.ignoreTermination;
    const world = new CharacterWorld(skeleton);
    const pelvis = world.bodies[world.pelvisIndex]!;
    const pelvisSpawnAngle = world.spawnAngles[world.pelvisIndex]!;
    const feet = world.footIndices.map((i) => world.bodies[i]!);
    const footSpawnY = feet.map((f) => f.getWorldCenter().y);
    const jointCount = skeleton.joints.length;
    const applied = options.torqueLog ? new Float64Array(jointCount) : undefined;
    const kernel = this.kernel;
    const servo = this.servo;
    const { clockHz } = config.control;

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
    };
    let frameCount = 0;
    if (recordFrames) frameCount = this.recordFrame(world, frameCount);

    for (let s = 0; s < steps; s++) {
      writeObservation(world, config.observation, s * PHYSICS.timeStep, config.episodeSeconds, kernel.input, clockHz);
      const outputs = kernel.forward(genome);
      if (servo) {
        servo.drive(world, outputs);
        world.step();
        stats.effortSum += servo.effort(world, applied);
      } else {
        stats.effortSum += world.applyControls(outputs, applied);
        world.step();
      }
      if (applied) options.torqueLog!.set(applied, s * jointCount);
      stats.steps = s + 1;

      const centre = pelvis.getWorldCenter();
      if (centre.y > stats.pelvisMaxY) stats.pelvisMaxY = centre.y;
      stats.uprightSum += cos(pelvis.getAngle() - pelvisSpawnAngle);
      for (let f = 0; f < feet.length; f++) {
        const rise = feet[f]!.getWorldCenter().y - footSpawnY[f]!;
        if (rise > stats.footMaxRise) stats.footMaxRise = rise;
      }
      const standing = centre.y >= skeleton.pelvisMinHeight;
      if (standing) stats.standingSteps++;
      if (recordFrames && stats.steps % STEPS_PER_FRAME === 0) frameCount = this.recordFrame(world, frameCount);
      if (terminate && !standing) {
        stats.terminated = true;
        break;
      }
    }
    stats.pelvisEndX = pelvis.getWorldCenter().x;
    stats.seconds = stats.steps * PHYSICS.timeStep;
    if (this.critic) {
      stats.naturalness = this.critic.score(motionFeatures({ flat: this.frames, frameCount, fps: CLIP_FPS }, skeleton, config.episodeSeconds));
    }

    const terms = computeTerms(stats);
    const fitness = combineTerms(terms, this.experiment.weights);
    const bodyNames = skeleton.bodies.map((b) => b.name);
    return {
      fitness: Number.isFinite(fitness) ? fitness : INVALID_FITNESS,
      terms,
      clip: recordClip ? encodeClip(skeletonIdOf(config), bodyNames, CLIP_FPS, this.frames, frameCount) : new Uint8Array(0),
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
