/// <reference lib="webworker" />
// The play page's live run, off the page's thread: core's LiveEpisode stepped
// at 60 Hz of simulated time (slower in slow motion), its poses streamed to
// the page after each tick.
import { bytesToGenome, LiveEpisode, parseExperimentConfig, resolveExperiment, terrainSchema, type Genome, type LiveOptions, type ResolvedExperiment } from '@crowdanim/core/sim';
import { fromPlayWorkerSchema, toPlayWorkerSchema, type FromPlayWorker, type ToPlayWorker } from './protocol';

const scope = self as unknown as DedicatedWorkerGlobalScope;

/** Physics steps per simulated second. */
const HZ = 60;
/** At most this many steps per tick: after a stall the run slows down rather than freezing the worker to catch up. */
const MAX_STEPS_PER_TICK = 4;
const TICK_MS = 1000 / HZ;

let experiment: ResolvedExperiment | undefined;
let genome: Genome | undefined;
let live: LiveEpisode | undefined;
let run = 0;
let rate = 1;
let paused = false;
let budget = 0;
let last = 0;
/** The recorded run's pose hash after each step, to check a replay against. */
let recorded: number[] = [];
let replaying: { matches: boolean } | undefined;
const stepTimes: number[] = [];
let timer: ReturnType<typeof setInterval> | undefined;

function post(message: FromPlayWorker, transfer: Transferable[] = []): void {
  scope.postMessage(fromPlayWorkerSchema.parse(message), transfer);
}

/** FNV-1a over the float32 bits of a pose: equal poses, equal hashes. */
function hashPose(pose: Float32Array): number {
  const bits = new Uint32Array(pose.buffer, pose.byteOffset, pose.length);
  let h = 0x811c9dc5;
  for (let i = 0; i < bits.length; i++) h = Math.imul(h ^ bits[i]!, 0x01000193) >>> 0;
  return h;
}

function begin(options: LiveOptions, replay: boolean): void {
  if (!experiment || !genome) return;
  live = new LiveEpisode(experiment, genome, options);
  run++;
  budget = 0;
  last = performance.now();
  replaying = replay ? { matches: true } : undefined;
  if (!replay) recorded = [];
  post({ type: 'started', run, replaying: replay, events: live.session.events.length });
  sendFrame();
  timer ??= setInterval(tick, TICK_MS);
}

function sendFrame(): void {
  if (!live) return;
  const poses = live.pose();
  const boxes = live.boxPoses();
  const now = performance.now();
  while (stepTimes.length > 0 && stepTimes[0]! < now - 1000) stepTimes.shift();
  const message: Extract<FromPlayWorker, { type: 'frame' }> = { type: 'frame', run, poses, boxes, status: live.status(), stepsPerSecond: stepTimes.length };
  if (replaying) message.replayMatches = replaying.matches;
  post(message, [poses.buffer, boxes.buffer]);
}

function tick(): void {
  const now = performance.now();
  const elapsed = (now - last) / 1000;
  last = now;
  if (!live || paused) return;
  budget = Math.min(budget + elapsed * rate * HZ, MAX_STEPS_PER_TICK);
  let stepped = false;
  while (budget >= 1) {
    budget -= 1;
    live.step();
    stepTimes.push(now);
    stepped = true;
    const hash = hashPose(live.pose());
    const step = live.stepCount;
    if (replaying) {
      if (step <= recorded.length && recorded[step - 1] !== hash) replaying.matches = false;
    } else recorded[step - 1] = hash;
  }
  if (stepped) sendFrame();
}

function handle(message: ToPlayWorker): void {
  switch (message.type) {
    case 'start': {
      experiment = resolveExperiment(parseExperimentConfig(message.config));
      genome = bytesToGenome(message.genome);
      const terrain = message.terrain === undefined ? undefined : terrainSchema.parse(message.terrain);
      begin(terrain ? { terrain } : {}, false);
      return;
    }
    case 'push':
      if (live && message.body < live.world.bodies.length) {
        // A push during a replay branches it: what follows is a new recording.
        if (replaying) branch();
        live.push(message.body, message.x, message.y);
      }
      return;
    case 'box': {
      if (!live) return;
      if (replaying) branch();
      const pelvis = live.world.bodies[live.world.pelvisIndex]!.getWorldCenter();
      if (message.where === 'on') live.dropBox(pelvis.x, pelvis.y + 1.6, 0.3);
      else {
        const x = pelvis.x + 1.2;
        live.dropBox(x, live.world.groundHeight(x) + 0.2, 0.35);
      }
      return;
    }
    case 'reset':
      if (live) begin({ terrain: live.session.terrain, scenarioPushes: live.session.scenarioPushes }, false);
      return;
    case 'replay':
      if (live) begin({ terrain: live.session.terrain, scenarioPushes: live.session.scenarioPushes, events: [...live.session.events] }, true);
      return;
    case 'speed':
      rate = message.rate;
      return;
    case 'pause':
      paused = message.paused;
      last = performance.now();
      return;
  }
}

/** The replayed steps so far become the recording; the run continues as a new one. */
function branch(): void {
  recorded.length = live?.stepCount ?? 0;
  replaying = undefined;
}

scope.addEventListener('message', (event: MessageEvent<unknown>) => {
  const parsed = toPlayWorkerSchema.safeParse(event.data);
  if (!parsed.success) {
    post({ type: 'error', message: `bad message to the play worker: ${parsed.error.issues[0]?.message ?? 'invalid'}` });
    return;
  }
  try {
    handle(parsed.data);
  } catch (e) {
    post({ type: 'error', message: e instanceof Error ? e.message : String(e) });
  }
});
