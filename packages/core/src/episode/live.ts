import { Box, Vec2, type Body } from 'planck';
import type { ResolvedExperiment } from '../config/experiment.js';
import { ServoActuator } from '../controller/actuation.js';
import { advanceClock } from '../controller/clock.js';
import { checkGenome, type Genome } from '../controller/genome.js';
import { ControllerKernel } from '../controller/kernel.js';
import { writeObservation } from '../observation/observation.js';
import { PHYSICS } from '../physics/constants.js';
import { CharacterWorld } from '../physics/world.js';
import { schedulePushes, type ScheduledPush } from '../scenario/pushes.js';
import { FLAT_SCENARIO, SCENARIO_LIMITS, type Terrain } from '../scenario/scenario.js';
import { buildGround } from '../scenario/terrain.js';

/**
 * One genome's controller driving one CharacterWorld, one physics step at a
 * time, with the arithmetic of EpisodeRunner's episodes (observation, the
 * same kernel, the adaptive clock, torque or servo actuation): a character
 * driven by it moves exactly as in the episode that recorded its clip.
 */
export class CharacterDriver {
  readonly experiment: ResolvedExperiment;
  private readonly genome: Genome;
  private readonly kernel: ControllerKernel;
  private readonly servo: ServoActuator | undefined;
  private readonly applied: Float64Array;
  private phase = 0;

  constructor(experiment: ResolvedExperiment, genome: Genome) {
    checkGenome(genome, experiment.layout);
    this.experiment = experiment;
    this.genome = genome;
    this.kernel = new ControllerKernel(experiment.layout);
    this.kernel.load(genome);
    const { control } = experiment.config;
    this.servo = control.actuation === 'servo' ? new ServoActuator(experiment.skeleton, control.servoGain) : undefined;
    this.applied = new Float64Array(experiment.skeleton.joints.length);
  }

  /** Back to the start of an episode (the adaptive clock's phase at 0). */
  reset(): void {
    this.phase = 0;
  }

  /**
   * Sets the joints' torques (or motors) for the next world step, the
   * `step`-th from the character's spawn (0 first): the controller's
   * observation time is step · 1/60 s.
   */
  act(world: CharacterWorld, step: number): void {
    const { config, skeleton } = this.experiment;
    const { clockHz } = config.control;
    const adaptive = config.control.clock === 'adaptive';
    const kernel = this.kernel;
    writeObservation(world, config.observation, step * PHYSICS.timeStep, config.episodeSeconds, kernel.input, clockHz, adaptive ? this.phase : undefined);
    const outputs = kernel.forward(this.genome);
    if (adaptive) this.phase = advanceClock(this.phase, clockHz, outputs[skeleton.joints.length]!, PHYSICS.timeStep);
    if (this.servo) this.servo.drive(world, outputs);
    else world.applyControls(outputs, this.applied);
  }
}

/** What a person did to a live run, at the physics step before which it happened. */
export type LiveEvent =
  /** An impulse (N·s) at a body's centre of mass; body by index in the skeleton's order. */
  | { step: number; kind: 'push'; body: number; x: number; y: number }
  /** A box of `size` m a side dropped with its centre at (x, y) m, at rest. */
  | { step: number; kind: 'box'; x: number; y: number; size: number };

/** Everything a live run depends on besides the config and genome: replaying it gives the same motion, bit for bit. */
export interface LiveSession {
  terrain: Terrain;
  /** Whether the config's first scenario's pushes (and its seeded random ones) are applied. */
  scenarioPushes: boolean;
  events: LiveEvent[];
}

export interface LiveOptions {
  /** The ground. Default: the config's first scenario's terrain (flat without scenarios), as in its clip. */
  terrain?: Terrain;
  /** Apply the first scenario's pushes. Default: true with the scenario's own terrain, false with another one. */
  scenarioPushes?: boolean;
  /** Events to apply at their steps (a recorded session's, to replay it); sorted by step. Default none. */
  events?: readonly LiveEvent[];
  /** Seconds the character must stay up after a push for the push to count as survived. Default 2. */
  recoverSeconds?: number;
}

/** How a live run is going, after its latest step. */
export interface LiveStatus {
  /** Physics steps taken. */
  step: number;
  /** Whether the pelvis is at or above the skeleton's pelvisMinHeight over the ground (what an episode's termination tests). */
  standing: boolean;
  /** Seconds from the start to the first step that ended with the pelvis down; undefined while it never was. */
  fellAt: number | undefined;
  /** Pushes given by a person (scenario pushes not counted). */
  pushes: number;
  /** Of those, the ones it stayed up for recoverSeconds after. */
  survived: number;
  /** The latest push's outcome: none yet, pending (within recoverSeconds), recovered, or fell. */
  lastPush: 'none' | 'pending' | 'recovered' | 'fell';
}

/** Bounds of what a person may do (the page and replays validate against them). */
export const LIVE_LIMITS = {
  /** |impulse| per axis, N·s, as a scenario's pushes. */
  maxImpulse: SCENARIO_LIMITS.maxImpulse,
  /** Box edge (m). */
  minBox: 0.05,
  maxBox: 1,
  /** Boxes in one run; dropping another removes the oldest. */
  maxBoxes: 12,
} as const;

/** A dropped box's density (kg/m², planck's 2D density): a 0.3 m box is 9 kg, a third of the walker. */
export const BOX_DENSITY = 100;
const BOX_FRICTION = 0.8;

/**
 * A genome's character running live: one CharacterWorld on a terrain, its
 * controller stepped by CharacterDriver (the episode's arithmetic), never
 * ending, with what a person does (pushes, dropped boxes) recorded at its
 * step. Without events and on the config's own terrain, its poses equal the
 * frames of the solution's clip bit for bit (episode/live.test.ts); a
 * session (its terrain and events) replays identically.
 */
export class LiveEpisode {
  readonly experiment: ResolvedExperiment;
  readonly world: CharacterWorld;
  readonly session: LiveSession;
  private readonly driver: CharacterDriver;
  private readonly scheduled: ScheduledPush[];
  private nextScheduled = 0;
  private nextEvent = 0;
  private readonly boxes: { body: Body; size: number }[] = [];
  private readonly recoverSteps: number;
  private readonly pending: number[] = [];
  private steps = 0;
  private standing = true;
  private fellAtStep: number | undefined;
  private pushCount = 0;
  private survivedCount = 0;
  private lastPush: LiveStatus['lastPush'] = 'none';

  constructor(experiment: ResolvedExperiment, genome: Genome, options: LiveOptions = {}) {
    this.experiment = experiment;
    const scenario = experiment.config.scenarios?.[0] ?? FLAT_SCENARIO;
    const terrain = options.terrain ?? scenario.terrain;
    const scenarioPushes = options.scenarioPushes ?? options.terrain === undefined;
    this.session = { terrain, scenarioPushes, events: [...(options.events ?? [])] };
    this.world = new CharacterWorld(experiment.skeleton, terrain.kind === 'flat' ? undefined : buildGround(terrain));
    this.driver = new CharacterDriver(experiment, genome);
    this.scheduled = scenarioPushes ? schedulePushes(scenario, experiment.skeleton) : [];
    this.recoverSteps = Math.round((options.recoverSeconds ?? 2) / PHYSICS.timeStep);
  }

  /** Physics steps taken. */
  get stepCount(): number {
    return this.steps;
  }

  /** Pushes a body (index in the skeleton's order) with an impulse (N·s, clamped to ±LIVE_LIMITS.maxImpulse per axis) before the next step. */
  push(body: number, x: number, y: number): LiveEvent {
    if (!Number.isInteger(body) || body < 0 || body >= this.world.bodies.length) throw new RangeError(`no body ${body}`);
    const m = LIVE_LIMITS.maxImpulse;
    return this.record({ step: this.steps, kind: 'push', body, x: clamp(x, -m, m), y: clamp(y, -m, m) });
  }

  /** Drops a box (edge `size` m, clamped to the limits) with its centre at (x, y) before the next step. */
  dropBox(x: number, y: number, size = 0.3): LiveEvent {
    return this.record({ step: this.steps, kind: 'box', x, y, size: clamp(size, LIVE_LIMITS.minBox, LIVE_LIMITS.maxBox) });
  }

  private record(event: LiveEvent): LiveEvent {
    // Events land at the current step, so the list stays sorted. In a replay a new event branches the
    // timeline: the recorded events not yet applied are dropped.
    this.session.events.length = this.nextEvent;
    this.session.events.push(event);
    return event;
  }

  /** One physics step (1/60 s): the step's pushes and boxes, the controller, the world. */
  step(): LiveStatus {
    const s = this.steps;
    const world = this.world;
    while (this.nextScheduled < this.scheduled.length && this.scheduled[this.nextScheduled]!.step <= s) {
      const push = this.scheduled[this.nextScheduled++]!;
      if (push.step === s) world.push(push.body, push.x, push.y);
    }
    const events = this.session.events;
    while (this.nextEvent < events.length && events[this.nextEvent]!.step <= s) {
      const event = events[this.nextEvent++]!;
      if (event.step < s) continue;
      if (event.kind === 'push') {
        world.push(event.body, event.x, event.y);
        this.pushCount++;
        this.pending.push(s);
        this.lastPush = this.fellAtStep === undefined ? 'pending' : 'fell';
      } else this.addBox(event.x, event.y, event.size);
    }
    this.driver.act(world, s);
    world.step();
    this.steps = s + 1;

    const pelvis = world.bodies[world.pelvisIndex]!.getWorldCenter();
    this.standing = pelvis.y - world.groundHeight(pelvis.x) >= this.experiment.skeleton.pelvisMinHeight;
    if (!this.standing && this.fellAtStep === undefined) {
      this.fellAtStep = this.steps;
      if (this.pending.length > 0) this.lastPush = 'fell';
      this.pending.length = 0;
    }
    while (this.pending.length > 0 && this.pending[0]! + this.recoverSteps <= this.steps) {
      this.pending.shift();
      this.survivedCount++;
      if (this.pending.length === 0) this.lastPush = 'recovered';
    }
    return this.status();
  }

  status(): LiveStatus {
    return {
      step: this.steps,
      standing: this.standing,
      fellAt: this.fellAtStep === undefined ? undefined : this.fellAtStep * PHYSICS.timeStep,
      pushes: this.pushCount,
      survived: this.survivedCount,
      lastPush: this.lastPush,
    };
  }

  /**
   * Writes each body's pose, as a clip frame holds it: x, y (m) and the
   * angle from its spawn orientation (rad), body after body, rounded to
   * float32. `out` needs 3 entries per body; returns it.
   */
  pose(out: Float32Array = new Float32Array(this.world.bodies.length * 3)): Float32Array {
    const { bodies, spawnAngles } = this.world;
    let o = 0;
    for (let b = 0; b < bodies.length; b++) {
      const body = bodies[b]!;
      const p = body.getPosition();
      out[o++] = p.x;
      out[o++] = p.y;
      out[o++] = body.getAngle() - spawnAngles[b]!;
    }
    return out;
  }

  /** The boxes: x, y (m), angle (rad) and edge (m) each, oldest first. */
  boxPoses(): Float32Array {
    const out = new Float32Array(this.boxes.length * 4);
    this.boxes.forEach(({ body, size }, i) => {
      const p = body.getPosition();
      out.set([p.x, p.y, body.getAngle(), size], i * 4);
    });
    return out;
  }

  private addBox(x: number, y: number, size: number): void {
    if (this.boxes.length >= LIVE_LIMITS.maxBoxes) this.world.world.destroyBody(this.boxes.shift()!.body);
    const body = this.world.world.createBody({ type: 'dynamic', position: new Vec2(x, y) });
    body.createFixture({ shape: new Box(size / 2, size / 2), density: BOX_DENSITY, friction: BOX_FRICTION });
    this.boxes.push({ body, size });
  }
}

/** A recorded session run again for `steps` steps; `onStep` sees the run after each one. */
export function replaySession(experiment: ResolvedExperiment, genome: Genome, session: LiveSession, steps: number, onStep?: (live: LiveEpisode) => void): LiveEpisode {
  const live = new LiveEpisode(experiment, genome, { terrain: session.terrain, scenarioPushes: session.scenarioPushes, events: session.events });
  for (let s = 0; s < steps; s++) {
    live.step();
    onStep?.(live);
  }
  return live;
}

const clamp = (v: number, lo: number, hi: number): number => (v < lo ? lo : v > hi ? hi : Number.isFinite(v) ? v : 0);
