import { beforeAll, describe, expect, it } from 'vitest';
import { z } from 'zod';
import { createRng, restoreRng } from '../rng/index.js';
import type { Rng, RngState } from '../rng/types.js';
import { de, deParamsSchema } from './de.js';
import { ga, gaParamsSchema } from './ga.js';
import { centredRanks, openAiEs, openAiEsParamsSchema } from './openai-es.js';
import type { OpenAiEsState } from './openai-es.js';
import { sepCmaEs, sepCmaEsConstants, sepCmaEsParamsSchema } from './sep-cma-es.js';
import { getOptimizer, optimizers, registerOptimizer } from './registry.js';
import type { AnyOptimizer } from './registry.js';
import type { Genome, JsonValue } from './types.js';

const DIMENSION = 20;
const POPULATION = 32;
const GENERATIONS = 100;
const INIT_RANGE = 5;
/** Generation after which the run is checkpointed through JSON and resumed. */
const CHECKPOINT_AT = 50;
/** Generation whose ask is checkpointed before its tell. */
const PENDING_CHECKPOINT_AT = 30;
/** Required shrink of the best sphere value over the run. */
const REQUIRED_RATIO = 0.1;

const sphere = (g: Genome): number => g.reduce((s, v) => s + v * v, 0);
const fitnessOf = (g: Genome): number => -sphere(g);

function initialPopulation(rng: Rng): Genome[] {
  return Array.from({ length: POPULATION }, () =>
    Float32Array.from({ length: DIMENSION }, () => (2 * rng.next() - 1) * INIT_RANGE),
  );
}

const roundTrip = <T>(value: T): T => JSON.parse(JSON.stringify(value)) as T;

type Trajectory = {
  /** Best fitness so far after each tell; index 0 is the scored initial population. */
  best: number[];
  finalState: string;
  finalRng: RngState;
};

type Checkpoints = { afterTell?: number; betweenAskAndTell?: number };

/** Generation 0 scores the initial population, then GENERATIONS generations follow. */
function run(alg: AnyOptimizer, seed: number, checkpoints: Checkpoints = {}): Trajectory {
  let rng = createRng('seeded', seed);
  const params = alg.paramsSchema.parse({});
  let state: JsonValue = alg.init({
    params,
    dimension: DIMENSION,
    populationSize: POPULATION,
    initialPopulation: initialPopulation(rng),
    rng,
  });
  const best: number[] = [];
  for (let gen = 0; gen <= GENERATIONS; gen++) {
    let asked = alg.ask(state, params, rng);
    if (gen === checkpoints.betweenAskAndTell) {
      // Resume after a crash during evaluation: ask again on the restored state.
      rng = restoreRng(roundTrip(rng.getState()));
      asked = alg.ask(roundTrip(asked.state), params, rng);
    }
    const fitness = asked.candidates.map(fitnessOf);
    state = alg.tell(asked.state, params, asked.candidates, fitness, rng);
    best.push(alg.best(state)!.fitness);
    if (gen === checkpoints.afterTell) {
      state = roundTrip(state);
      rng = restoreRng(roundTrip(rng.getState()));
    }
  }
  return { best, finalState: JSON.stringify(state), finalRng: rng.getState() };
}

describe('every registered optimiser', () => {
  it('registry holds ga, de, openai-es and sep-cma-es', () => {
    expect([...optimizers.keys()]).toEqual(expect.arrayContaining(['ga', 'de', 'openai-es', 'sep-cma-es']));
  });

  for (const alg of optimizers.values()) {
    describe(alg.id, () => {
      let reference: Trajectory;
      beforeAll(() => {
        reference = run(alg, 1);
      });

      it('has a reference and valid defaults', () => {
        expect(alg.reference.length).toBeGreaterThan(10);
        expect(() => alg.paramsSchema.parse({})).not.toThrow();
        expect(alg.paramsSchema.safeParse({ notAParam: 1 }).success).toBe(false);
      });

      it(`improves the ${DIMENSION}-d sphere by > ${1 / REQUIRED_RATIO}x in ${GENERATIONS} generations`, () => {
        const before = -reference.best[0]!;
        const after = -reference.best[GENERATIONS]!;
        console.log(`${alg.id}: best sphere ${before.toFixed(3)} -> ${after.toExponential(3)} (ratio ${(after / before).toExponential(3)})`);
        expect(after / before).toBeLessThan(REQUIRED_RATIO);
        // Best-so-far never gets worse.
        reference.best.forEach((b, i) => i > 0 && expect(b).toBeGreaterThanOrEqual(reference.best[i - 1]!));
      });

      it('same seed, same trajectory bit for bit; other seed, other trajectory', () => {
        const again = run(alg, 1);
        expect(again.best).toEqual(reference.best);
        expect(again.finalState).toBe(reference.finalState);
        expect(again.finalRng).toEqual(reference.finalRng);
        const other = run(alg, 2);
        expect(other.best).not.toEqual(reference.best);
        expect(other.finalState).not.toBe(reference.finalState);
      });

      it('continues identically after a JSON round-trip of state and rng mid-run', () => {
        const resumed = run(alg, 1, { afterTell: CHECKPOINT_AT, betweenAskAndTell: PENDING_CHECKPOINT_AT });
        expect(resumed.best).toEqual(reference.best);
        expect(resumed.finalState).toBe(reference.finalState);
        expect(resumed.finalRng).toEqual(reference.finalRng);
      });

      it('returns null best before the first tell and the best candidate after', () => {
        const rng = createRng('seeded', 3);
        const params = alg.paramsSchema.parse({});
        const population = initialPopulation(rng);
        const state = alg.init({ params, dimension: DIMENSION, populationSize: POPULATION, initialPopulation: population, rng });
        expect(alg.best(state)).toBeNull();
        const asked = alg.ask(state, params, rng);
        // The first ask hands out the initial population unchanged.
        expect(asked.candidates).toEqual(population);
        const fitness = asked.candidates.map(fitnessOf);
        const told = alg.tell(asked.state, params, asked.candidates, fitness, rng);
        const best = alg.best(told)!;
        expect(best.fitness).toBe(Math.max(...fitness));
        expect(fitnessOf(best.genome)).toBe(best.fitness);
      });

      it('treats -Infinity as the worst fitness and rejects NaN', () => {
        const rng = createRng('seeded', 4);
        const params = alg.paramsSchema.parse({});
        let state = alg.init({ params, dimension: DIMENSION, populationSize: POPULATION, initialPopulation: initialPopulation(rng), rng });
        for (let gen = 0; gen < 5; gen++) {
          const asked = alg.ask(state, params, rng);
          const fitness = asked.candidates.map((g, i) => (i % 3 === 0 ? -Infinity : fitnessOf(g)));
          state = roundTrip(alg.tell(asked.state, params, asked.candidates, fitness, rng));
        }
        expect(alg.best(state)!.fitness).toBeGreaterThan(-Infinity);
        const asked = alg.ask(state, params, rng);
        const nanFitness = asked.candidates.map((_, i) => (i === 7 ? Number.NaN : 0));
        expect(() => alg.tell(asked.state, params, asked.candidates, nanFitness, rng)).toThrow(/fitness\[7\] is NaN/);
        const allWorst = asked.candidates.map(() => -Infinity);
        expect(() => alg.tell(asked.state, params, asked.candidates, allWorst, rng)).not.toThrow();
      });

      it('rejects mismatched tells and wrong init arguments', () => {
        const rng = createRng('seeded', 5);
        const params = alg.paramsSchema.parse({});
        const population = initialPopulation(rng);
        const base = { params, dimension: DIMENSION, populationSize: POPULATION, initialPopulation: population, rng };
        expect(() => alg.init({ ...base, populationSize: POPULATION + 1 })).toThrow(/initialPopulation/);
        expect(() => alg.init({ ...base, dimension: DIMENSION + 1 })).toThrow(/dimension/);
        const state = alg.init(base);
        const asked = alg.ask(state, params, rng);
        const fitness = asked.candidates.map(fitnessOf);
        expect(() => alg.tell(state, params, asked.candidates, fitness, rng)).toThrow(/without a pending ask/);
        expect(() => alg.tell(asked.state, params, asked.candidates, fitness.slice(1), rng)).toThrow(/fitness values/);
        const altered = asked.candidates.map((g) => new Float32Array(g));
        altered[3]![0] = 123;
        expect(() => alg.tell(asked.state, params, altered, fitness, rng)).toThrow(/candidates\[3\]/);
      });
    });
  }
});

/** The zod issue for `input`, which must be rejected at `field` with a message naming it. */
function expectRejected(schema: AnyOptimizer['paramsSchema'], input: Record<string, unknown>, field: string): void {
  const result = schema.safeParse(input);
  expect(result.success, `${JSON.stringify(input)} should be rejected`).toBe(false);
  const issue = result.error!.issues[0]!;
  expect(issue.path).toEqual([field]);
  expect(issue.message).toContain(field);
}

describe('parameter validation', () => {
  it('DE: F in (0, 2], CR in [0, 1]', () => {
    for (const F of [0, -0.5, 2.01, Number.NaN, Infinity, 'big']) expectRejected(deParamsSchema, { F }, 'F');
    for (const CR of [-0.01, 1.01]) expectRejected(deParamsSchema, { CR }, 'CR');
    expect(deParamsSchema.parse({})).toEqual({ F: 0.5, CR: 0.9 });
    expect(deParamsSchema.parse({ F: 2, CR: 0 })).toEqual({ F: 2, CR: 0 });
  });

  it('GA: tournamentSize, elitism, rates and sigma', () => {
    for (const tournamentSize of [1, 65, 2.5]) expectRejected(gaParamsSchema, { tournamentSize }, 'tournamentSize');
    for (const elitism of [-1, 0.5]) expectRejected(gaParamsSchema, { elitism }, 'elitism');
    for (const crossoverRate of [-0.1, 1.1]) expectRejected(gaParamsSchema, { crossoverRate }, 'crossoverRate');
    for (const mutationRate of [-0.1, 1.5]) expectRejected(gaParamsSchema, { mutationRate }, 'mutationRate');
    for (const mutationSigma of [0, -1, 10.5]) expectRejected(gaParamsSchema, { mutationSigma }, 'mutationSigma');
    expect(gaParamsSchema.parse({})).toEqual({
      tournamentSize: 3,
      elitism: 2,
      crossoverRate: 0.9,
      mutationRate: 0.05,
      mutationSigma: 0.1,
    });
  });

  it('OpenAI-ES: sigma, learning rate, Adam betas and weight decay', () => {
    for (const sigma of [0, -0.1, 10.5, Number.NaN, 'big']) expectRejected(openAiEsParamsSchema, { sigma }, 'sigma');
    for (const learningRate of [0, -0.01, 1.5, Infinity]) expectRejected(openAiEsParamsSchema, { learningRate }, 'learningRate');
    for (const beta1 of [-0.1, 1, 0.99999]) expectRejected(openAiEsParamsSchema, { beta1 }, 'beta1');
    for (const beta2 of [-0.1, 1]) expectRejected(openAiEsParamsSchema, { beta2 }, 'beta2');
    for (const weightDecay of [-0.001, 1.5]) expectRejected(openAiEsParamsSchema, { weightDecay }, 'weightDecay');
    expect(openAiEsParamsSchema.parse({})).toEqual({ sigma: 0.1, learningRate: 0.04, beta1: 0.9, beta2: 0.999, weightDecay: 0.005 });
    expect(openAiEsParamsSchema.parse({ sigma: 10, learningRate: 1, beta1: 0, beta2: 0.9999, weightDecay: 0 })).toEqual({
      sigma: 10,
      learningRate: 1,
      beta1: 0,
      beta2: 0.9999,
      weightDecay: 0,
    });
  });

  it('sep-CMA-ES: sigma in (0, 10]', () => {
    for (const sigma of [0, -1, 10.01, Number.NaN, '0.1']) expectRejected(sepCmaEsParamsSchema, { sigma }, 'sigma');
    expect(sepCmaEsParamsSchema.parse({})).toEqual({ sigma: 0.1 });
    expect(sepCmaEsParamsSchema.parse({ sigma: 10 })).toEqual({ sigma: 10 });
  });

  it('OpenAI-ES and sep-CMA-ES describe every parameter for a form (title, description, bounds, default)', () => {
    for (const schema of [openAiEsParamsSchema, sepCmaEsParamsSchema]) {
      const json = z.toJSONSchema(schema, { io: 'input' }) as { properties: Record<string, Record<string, unknown>> };
      const defaults = schema.parse({}) as Record<string, number>;
      expect(Object.keys(json.properties)).toEqual(Object.keys(defaults));
      for (const [name, property] of Object.entries(json.properties)) {
        expect(property.type, name).toBe('number');
        expect(property.title, name).toMatch(/\w{3}/);
        expect(property.description, name).toMatch(/\w{3} \w{3}/);
        expect(property.default, name).toBe(defaults[name]);
        expect(property.minimum ?? property.exclusiveMinimum, name).toEqual(expect.any(Number));
        expect(property.maximum, name).toEqual(expect.any(Number));
      }
    }
  });

  it('OpenAI-ES: populationSize must be even', () => {
    const rng = createRng('seeded', 9);
    const population = initialPopulation(rng).slice(0, 5);
    const params = openAiEsParamsSchema.parse({});
    expect(() => openAiEs.init({ params, dimension: DIMENSION, populationSize: 5, initialPopulation: population, rng })).toThrow(
      /openai-es: populationSize must be even/,
    );
  });

  it('GA: elitism must be below the population size', () => {
    const rng = createRng('seeded', 6);
    const population = initialPopulation(rng).slice(0, 4);
    const params = gaParamsSchema.parse({ elitism: 4 });
    expect(() => ga.init({ params, dimension: DIMENSION, populationSize: 4, initialPopulation: population, rng })).toThrow(
      /elitism \(4\) must be less than populationSize \(4\)/,
    );
  });

  it('DE: needs at least four individuals', () => {
    const rng = createRng('seeded', 7);
    const population = initialPopulation(rng).slice(0, 3);
    const params = deParamsSchema.parse({});
    expect(() => de.init({ params, dimension: DIMENSION, populationSize: 3, initialPopulation: population, rng })).toThrow(
      /populationSize must be an integer >= 4/,
    );
  });
});

describe('draw accounting', () => {
  it(`DE draws exactly populationSize * (4 + dimension) numbers per generation`, () => {
    let draws = 0;
    const inner = createRng('seeded', 8);
    const counting: Rng = { kind: 'seeded', next: () => (draws++, inner.next()), getState: () => inner.getState() };
    const params = deParamsSchema.parse({});
    let state = de.init({ params, dimension: DIMENSION, populationSize: POPULATION, initialPopulation: initialPopulation(inner), rng: counting });
    for (let gen = 0; gen < 3; gen++) {
      const before = draws;
      const asked = de.ask(state, params, counting);
      state = de.tell(asked.state, params, asked.candidates, asked.candidates.map(fitnessOf), counting);
      expect(draws - before).toBe(gen === 0 ? 0 : POPULATION * (4 + DIMENSION));
    }
  });
});

describe('OpenAI-ES', () => {
  it('shapes fitness by centred ranks in [-0.5, 0.5], ties sharing their average rank', () => {
    expect(centredRanks([3, 1, 2])).toEqual([0.5, -0.5, 0]);
    expect(centredRanks([5, -Infinity, 5, 0, -Infinity])).toEqual([0.375, -0.375, 0.375, 0, -0.375]);
    expect(centredRanks([-Infinity, -Infinity, -Infinity, -Infinity])).toEqual([0, 0, 0, 0]);
  });

  it('starts from the best genome of generation 0 and hands out mirrored pairs around it', () => {
    const rng = createRng('seeded', 10);
    const params = openAiEsParamsSchema.parse({});
    const population = initialPopulation(rng);
    let state = openAiEs.init({ params, dimension: DIMENSION, populationSize: POPULATION, initialPopulation: population, rng });
    const first = openAiEs.ask(state, params, rng);
    const fitness = first.candidates.map(fitnessOf);
    state = openAiEs.tell(first.state, params, first.candidates, fitness, rng);
    const best = population[fitness.indexOf(Math.max(...fitness))]!;
    const { candidates } = openAiEs.ask(state, params, rng);
    expect(candidates).toHaveLength(POPULATION);
    const half = POPULATION / 2;
    for (let k = 0; k < half; k++) {
      const plus = candidates[k]!;
      const minus = candidates[k + half]!;
      for (let j = 0; j < DIMENSION; j++) {
        // centre +- sigma eps, each rounded to float32 once.
        expect(Math.abs((plus[j]! + minus[j]!) / 2 - best[j]!)).toBeLessThan(1e-5);
        expect(plus[j]).not.toBe(minus[j]);
      }
    }
  });

  it('takes a zero step when all fitness values are equal (here all -Infinity, then all 7) and weightDecay is 0', () => {
    const rng = createRng('seeded', 11);
    const params = openAiEsParamsSchema.parse({ weightDecay: 0 });
    let state: OpenAiEsState = openAiEs.init({ params, dimension: DIMENSION, populationSize: POPULATION, initialPopulation: initialPopulation(rng), rng });
    for (let gen = 0; gen < 2; gen++) {
      const asked = openAiEs.ask(state, params, rng);
      state = openAiEs.tell(asked.state, params, asked.candidates, asked.candidates.map(() => -Infinity), rng);
    }
    const asked = openAiEs.ask(state, params, rng);
    const told = openAiEs.tell(asked.state, params, asked.candidates, asked.candidates.map(() => 7), rng);
    expect(told.strategy!.centre).toBe(state.strategy!.centre);
    expect(told.strategy!.steps).toBe(state.strategy!.steps + 1);
  });
});

describe('sep-CMA-ES', () => {
  it("has pycma's recombination weights and cumulation constant, and the learning rates scaled by (n + 2) / 3", () => {
    // pycma 4: cma.CMAEvolutionStrategy(20 * [0.1], 1).sp, lambda = 12 (its doctest in options_parameters.py).
    const k = sepCmaEsConstants(20, 12);
    expect(k.mu).toBe(6);
    const pycmaWeights = [0.4024029428, 0.253389084, 0.1662215645, 0.1043752252, 0.05640347757, 0.01720770576];
    k.weights.forEach((w, i) => expect(w).toBeCloseTo(pycmaWeights[i]!, 9));
    expect(k.cc).toBeCloseTo(0.171767, 6);
    // pycma's c1 (0.00437235...) is the full-covariance rate; the separable one is (n + 2) / 3 times it.
    expect((k.c1 * 3) / 22).toBeCloseTo(0.00437235, 8);
    expect(k.c1 + k.cMu).toBeLessThanOrEqual(1);
    // Large populations in few dimensions: the rates are clipped so that C stays positive.
    const clipped = sepCmaEsConstants(2, 4096);
    expect(clipped.c1 + clipped.cMu).toBeLessThanOrEqual(1);
    expect(clipped.cMu).toBeGreaterThanOrEqual(0);
  });

  it('starts from the best genome of generation 0 with sigma from the params, then adapts it', () => {
    const rng = createRng('seeded', 12);
    const params = sepCmaEsParamsSchema.parse({ sigma: 0.5 });
    const population = initialPopulation(rng);
    let state = sepCmaEs.init({ params, dimension: DIMENSION, populationSize: POPULATION, initialPopulation: population, rng });
    const first = sepCmaEs.ask(state, params, rng);
    const fitness = first.candidates.map(fitnessOf);
    state = sepCmaEs.tell(first.state, params, first.candidates, fitness, rng);
    expect(state.strategy!.sigma).toBe(0.5);
    const asked = sepCmaEs.ask(state, params, rng);
    const best = population[fitness.indexOf(Math.max(...fitness))]!;
    const spread = asked.candidates.map((c) => Math.sqrt(c.reduce((s, v, j) => s + (v - best[j]!) ** 2, 0) / DIMENSION));
    for (const s of spread) {
      expect(s).toBeGreaterThan(0.2);
      expect(s).toBeLessThan(1);
    }
    state = sepCmaEs.tell(asked.state, params, asked.candidates, asked.candidates.map(fitnessOf), rng);
    expect(state.strategy!.sigma).not.toBe(0.5);
    expect(state.strategy!.updates).toBe(1);
  });
});

describe('registry', () => {
  it('getOptimizer names the known ids when the id is unknown', () => {
    expect(getOptimizer('ga')).toBe(ga);
    expect(getOptimizer('openai-es')).toBe(openAiEs);
    expect(getOptimizer('sep-cma-es')).toBe(sepCmaEs);
    expect(() => getOptimizer('cma')).toThrow(/unknown optimiser "cma"; known optimisers: ga, de, openai-es, sep-cma-es$/);
  });

  it('registerOptimizer refuses a duplicate id', () => {
    expect(() => registerOptimizer(de)).toThrow(/already registered/);
  });
});
