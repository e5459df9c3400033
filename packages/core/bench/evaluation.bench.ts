/**
 * Evaluation speed of one walker generation (P = 64, 600 steps at 60 Hz,
 * network 21:30:30:30:4, one thread, no early termination), in
 * individual-steps per second:
 *
 *   physics   planck alone, replaying the very torques the full evaluation applied
 *   eval      the project's evaluation: observation, plain kernel, fitness, clip
 *   naive     the naive design: tfjs `model.predict` per individual per step
 *   stairs    the evaluation on stairs (scenario terrain, starting 0.5 m ahead,
 *             where the falling and stumbling walkers meet them)
 *
 * Prints a table, then the benchmark keys (docs/benchmarks.md) as `key: value` lines.
 */
import { parseExperimentConfig, resolveExperiment } from '../src/config/experiment.js';
import { randomGenome } from '../src/controller/genome.js';
import { buildTfjsModel, initTfjs, setTfjsWeights, tfjsForward } from '../src/controller/tfjs-model.js';
import { EpisodeRunner, replayTorques } from '../src/episode/episode.js';
import { writeObservation } from '../src/observation/observation.js';
import { PHYSICS } from '../src/physics/constants.js';
import { CharacterWorld } from '../src/physics/world.js';
import { createRng } from '../src/rng/factory.js';

const POPULATION = 64;
const NAIVE_POPULATION = 8;
const REPEATS = 3;

// The paper's network and torques (config version 1): the workload these figures have always measured, so they stay comparable.
const experiment = resolveExperiment(parseExperimentConfig({ version: 1, skeleton: 'walker', episodeSeconds: 10, population: POPULATION }));
const steps = experiment.steps;
const joints = experiment.skeleton.joints.length;
const rng = createRng('seeded', 2024);
const genomes = Array.from({ length: POPULATION }, () => randomGenome(experiment.layout, rng));
const runner = new EpisodeRunner(experiment);

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;
function rate(individualSteps: number, run: () => void): number {
  const times: number[] = [];
  for (let r = 0; r < REPEATS; r++) {
    const start = performance.now();
    run();
    times.push((performance.now() - start) / 1000);
  }
  return individualSteps / median(times);
}

// Untimed pass that captures the torques each individual applies.
const torqueLogs = genomes.map((genome) => {
  const log = new Float64Array(steps * joints);
  runner.run(genome, { ignoreTermination: true, torqueLog: log });
  return log;
});

const evalRate = rate(POPULATION * steps, () => {
  for (const genome of genomes) runner.run(genome, { ignoreTermination: true });
});
// The same workload on uneven ground: the fixtures and contacts of a terrain's pieces.
const stairsRunner = new EpisodeRunner(
  resolveExperiment(parseExperimentConfig({ ...experiment.config, scenarios: [{ terrain: { kind: 'stairs', start: 0.5, stepDepth: 0.3, count: 30 } }] })),
);
// Flat and stairs alternate, so that warm-up and the machine's drift weigh on both alike.
const flatTimes: number[] = [];
const stairsTimes: number[] = [];
for (let r = 0; r < REPEATS; r++) {
  for (const [times, which] of [[flatTimes, runner], [stairsTimes, stairsRunner]] as const) {
    const start = performance.now();
    for (const genome of genomes) which.run(genome, { ignoreTermination: true });
    times.push((performance.now() - start) / 1000);
  }
}
const stairsRate = (POPULATION * steps) / median(stairsTimes);
const flatBesideStairs = (POPULATION * steps) / median(flatTimes);
const physicsRate = rate(POPULATION * steps, () => {
  for (const log of torqueLogs) replayTorques(experiment, log, steps);
});

await initTfjs();
const model = buildTfjsModel(experiment.layout);
const naiveRate = rate(NAIVE_POPULATION * steps, () => {
  for (const genome of genomes.slice(0, NAIVE_POPULATION)) {
    setTfjsWeights(model, experiment.layout, genome);
    const world = new CharacterWorld(experiment.skeleton);
    const input = new Float32Array(experiment.layout.sizes[0]!);
    for (let s = 0; s < steps; s++) {
      writeObservation(world, experiment.config.observation, s * PHYSICS.timeStep, experiment.config.episodeSeconds, input);
      world.applyControls(tfjsForward(model, input));
      world.step();
    }
  }
});

const micro = (r: number) => (1e6 / r).toFixed(1);
console.log(`walker generation: P = ${POPULATION} (naive: ${NAIVE_POPULATION}), ${steps} steps, network ${experiment.layout.sizes.join(':')}, median of ${REPEATS}`);
console.log('| design | individual-steps/s | µs per individual-step |');
console.log('| --- | ---: | ---: |');
console.log(`| physics alone (replayed torques) | ${physicsRate.toFixed(0)} | ${micro(physicsRate)} |`);
console.log(`| full evaluation (plain kernel) | ${evalRate.toFixed(0)} | ${micro(evalRate)} |`);
console.log(`| naive (tfjs predict per step) | ${naiveRate.toFixed(0)} | ${micro(naiveRate)} |`);
console.log(`| full evaluation on stairs | ${stairsRate.toFixed(0)} | ${micro(stairsRate)} |`);
console.log(`physics_ind_steps_per_s: ${physicsRate.toFixed(0)}`);
console.log(`eval_ind_steps_per_s: ${evalRate.toFixed(0)}`);
console.log(`naive_ind_steps_per_s: ${naiveRate.toFixed(0)}`);
console.log(`ratio_eval_physics: ${(evalRate / physicsRate).toFixed(3)}`);
console.log(`eval_ind_steps_per_s_stairs: ${stairsRate.toFixed(0)}`);
console.log(`ratio_stairs_flat: ${(stairsRate / flatBesideStairs).toFixed(3)}`);
