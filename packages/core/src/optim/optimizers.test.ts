import { beforeAll, describe, expect, it } from 'vitest';
import { createRng, restoreRng } from '../rng/index.js';
import type { Rng, RngState } from '../rng/types.js';
import { de, deParamsSchema } from './de.js';
import { ga, gaParamsSchema } from './ga.js';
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
  it('registry holds ga and de', () => {
    expect([...optimizers.keys()]).toEqual(expect.arrayContaining(['ga', 'de']));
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

describe('registry', () => {
  it('getOptimizer names the known ids when the id is unknown', () => {
    expect(getOptimizer('ga')).toBe(ga);
    expect(() => getOptimizer('cma')).toThrow(/unknown optimiser "cma"; known optimisers: ga, de/);
  });

  it('registerOptimizer refuses a duplicate id', () => {
    expect(() => registerOptimizer(de)).toThrow(/already registered/);
  });
});
