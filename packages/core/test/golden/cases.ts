/**
 * The cross-engine determinism cases: seeded episodes and short runs whose
 * bytes must be identical in Node and in Chromium. Their SHA-256 hashes are
 * committed in golden.json (regenerate with `pnpm --filter @crowdanim/core
 * golden:update` after a deliberate change of motion, which also needs new
 * skeleton ids).
 *
 * This module only imports what a browser page can load: core's episode and
 * run code, no Node APIs.
 */
import { parseExperimentConfig, resolveExperiment } from '../../src/config/experiment.js';
import { randomGenome } from '../../src/controller/genome.js';
import { EpisodeRunner } from '../../src/episode/episode.js';
import { FITNESS_TERM_IDS, type FitnessTermId } from '../../src/fitness/terms.js';
import { skeletonTemplates } from '../../src/skeleton/templates.js';
import { runExperiment } from '../../src/run/local.js';
import { createRng } from '../../src/rng/factory.js';

export interface GoldenCase {
  name: string;
  /** The bytes that must match: a clip, or a run's history and best genome. */
  bytes: () => Uint8Array;
}

/**
 * The terms an episode case hashes: those that existed when its hash was
 * made, in that order. A term added later is checked by cases of its own,
 * so adding one leaves every stored hash as it was.
 */
const HASHED_TERMS = ['distance', 'uprightness', 'footHeight', 'energy', 'jumpHeight', 'timeStanding', 'naturalness', 'fell'] as const;

const episodeCase = (name: string, config: object, genomeSeed: number, terms: readonly FitnessTermId[] = HASHED_TERMS): GoldenCase => ({
  name,
  bytes: () => {
    const experiment = resolveExperiment(parseExperimentConfig(config));
    const genome = randomGenome(experiment.layout, createRng('seeded', genomeSeed));
    // Scaled-up weights make violent motions, which expose any rounding difference fastest.
    for (let i = 0; i < genome.length; i++) genome[i] = genome[i]! * 2.5;
    const result = new EpisodeRunner(experiment).run(genome);
    const fitness = new Float64Array([result.fitness, ...terms.map((id) => result.terms[id])]);
    return concat(result.clip, new Uint8Array(fitness.buffer));
  },
});

const runCase = (name: string, config: object): GoldenCase => ({
  name,
  bytes: () => {
    const run = runExperiment(config);
    const history = new Float64Array(run.history.flatMap((h) => [h.best, h.mean, h.std, h.diversity]));
    return concat(new Uint8Array(history.buffer), new TextEncoder().encode(run.best?.genome ?? ''));
  },
});

function concat(...parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.length;
  }
  return out;
}

/** The paper's setting and everything stored before version 2: these cases pin version 1's meaning. */
const v1 = (config: object): object => ({ version: 1, ...config });
/** Everything stored before version 3: these cases pin version 2's meaning (they were written without a version, when 2 was the newest). */
const v2 = (config: object): object => ({ version: 2, ...config });

export const goldenCases: GoldenCase[] = [
  ...[1, 2, 3, 4, 5, 6].map((seed) => episodeCase(`walker-episode-${seed}`, v1({ episodeSeconds: 8, fitness: { terminate: false } }), seed)),
  episodeCase('walker-extended-episode', v1({ observation: 'extended', episodeSeconds: 8, fitness: { terminate: false } }), 11),
  episodeCase('hopper-episode', v1({ skeleton: 'hopper', episodeSeconds: 8, fitness: { preset: 'jump', terminate: false } }), 12),
  episodeCase('dinosaur-episode', v1({ skeleton: 'dinosaur', observation: 'extended', episodeSeconds: 8, fitness: { terminate: false } }), 13),
  runCase('walker-de-seeded-run', v1({ population: 8, generations: 3, episodeSeconds: 2, optimizer: { id: 'de' }, noise: 'seeded', seed: 5 })),
  runCase('walker-ga-chaos-run', v1({ population: 8, generations: 3, episodeSeconds: 2, optimizer: { id: 'ga' }, noise: 'chaos', seed: 6 })),
  runCase('hopper-ga-seeded-run', v1({ skeleton: 'hopper', population: 8, generations: 3, episodeSeconds: 2, optimizer: { id: 'ga' }, seed: 7 })),
  // Version 2: the clocked observation and servo actuation, and the evolution strategies.
  ...[21, 22].map((seed) => episodeCase(`walker-gait-servo-episode-${seed}`, v2({ episodeSeconds: 8, fitness: { terminate: false } }), seed)),
  episodeCase('hopper-gait-servo-episode', v2({ skeleton: 'hopper', episodeSeconds: 8, network: { hidden: [8] }, fitness: { terminate: false } }), 23),
  episodeCase('dinosaur-gait-servo-episode', v2({ skeleton: 'dinosaur', episodeSeconds: 8, fitness: { terminate: false } }), 24),
  runCase('walker-sep-cma-es-run', v2({ population: 8, generations: 3, episodeSeconds: 3, seed: 8 })),
  runCase('walker-openai-es-chaos-run', v2({ population: 8, generations: 3, episodeSeconds: 3, optimizer: { id: 'openai-es' }, noise: 'chaos', seed: 9 })),
  // Scenarios: every terrain kind, pushes explicit and seeded, and a run over several scenarios.
  episodeCase('walker-stairs-up-episode', v2({ episodeSeconds: 6, fitness: { terminate: false }, scenarios: [{ terrain: { kind: 'stairs', start: 0.6 } }] }), 31),
  episodeCase('walker-stairs-down-episode', v2({ episodeSeconds: 6, fitness: { terminate: false }, scenarios: [{ terrain: { kind: 'stairs', direction: 'down', start: 0.6 } }] }), 32),
  episodeCase('walker-slope-rough-gaps-episode', v2({
    episodeSeconds: 6,
    fitness: { terminate: false },
    scenarios: [{ terrain: { kind: 'slope', angle: -6, start: 0.5 } }, { terrain: { kind: 'rough', amplitude: 0.08, seed: 5, start: 0.5 } }, { terrain: { kind: 'gaps', start: 0.8, spacing: 1 } }],
  }), 33),
  episodeCase('walker-pushed-episode', v2({
    episodeSeconds: 6,
    fitness: { terminate: false },
    scenarios: [{ pushes: [{ time: 1, body: 'torso', impulse: { x: 30, y: 5 } }], randomPushes: { count: 4, seed: 3, from: 1.5, to: 5, maxImpulse: { x: 40, y: 10 } } }],
  }), 34),
  // Version 3: the natural priors (every term hashed), the adaptive clock, the symmetric network and the templates.
  episodeCase('walker-natural-episode', { episodeSeconds: 6, fitness: { terminate: false } }, 41, FITNESS_TERM_IDS),
  episodeCase('quadruped-natural-episode', { skeleton: skeletonTemplates['quadruped-v1'], episodeSeconds: 4, fitness: { terminate: false } }, 42, FITNESS_TERM_IDS),
  episodeCase('bird-natural-episode', { skeleton: skeletonTemplates['bird-v1'], episodeSeconds: 4, fitness: { terminate: false, terminateOnContact: true } }, 43, FITNESS_TERM_IDS),
  runCase('walker-natural-symmetric-run', { population: 8, generations: 3, episodeSeconds: 3, seed: 11 }),
  runCase('walker-scenarios-worst-run', v2({
    population: 8,
    generations: 3,
    episodeSeconds: 3,
    seed: 10,
    fitness: { acrossScenarios: 'worst' },
    scenarios: [{ terrain: { kind: 'stairs', start: 0.6 } }, { pushes: [{ time: 1, body: 'torso', impulse: { x: -30 } }] }],
  })),
];

/** Hex SHA-256 with Web Crypto, available in Node 20 and every browser. */
export async function sha256Hex(bytes: Uint8Array): Promise<string> {
  const digest = await crypto.subtle.digest('SHA-256', bytes as Uint8Array<ArrayBuffer>);
  return Array.from(new Uint8Array(digest), (b) => b.toString(16).padStart(2, '0')).join('');
}

export async function computeGoldenHashes(): Promise<Record<string, string>> {
  const hashes: Record<string, string> = {};
  for (const c of goldenCases) hashes[c.name] = await sha256Hex(c.bytes());
  return hashes;
}
