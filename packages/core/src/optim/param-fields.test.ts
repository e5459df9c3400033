import { z } from 'zod';
import { describe, expect, it } from 'vitest';
import { parseExperimentConfig } from '../config/experiment.js';
import { de } from './de.js';
import { ga } from './ga.js';
import { labelFromName, optimizerParamFields, optimizerSummaries } from './param-fields.js';
import { registerOptimizer, type AnyOptimizer } from './registry.js';

/** A do-nothing optimiser: only its id, reference and params schema matter here. */
function fakeOptimizer(id: string, paramsSchema: z.ZodType<unknown>, reference = 'Fake search with a made-up rule (Nobody 2024)'): AnyOptimizer {
  return {
    id,
    reference,
    paramsSchema,
    init: () => null,
    ask: (state) => ({ state, candidates: [] }),
    tell: (state) => state,
    best: () => null,
  };
}

describe('optimizerParamFields', () => {
  it("gives ga's parameters with their labels, bounds and defaults", () => {
    const fields = optimizerParamFields('ga');
    expect(fields.map((f) => [f.name, f.label, f.kind])).toEqual([
      ['tournamentSize', 'Tournament size', 'integer'],
      ['elitism', 'Elitism', 'integer'],
      ['crossoverRate', 'Crossover rate', 'number'],
      ['mutationRate', 'Mutation rate', 'number'],
      ['mutationSigma', 'Mutation sigma', 'number'],
    ]);
    const byName = Object.fromEntries(fields.map((f) => [f.name, f]));
    expect(byName.tournamentSize).toMatchObject({ min: 2, max: 64, default: 3 });
    // zod's safe-integer limit on an int is no bound worth showing.
    expect(byName.elitism).toMatchObject({ min: 0, default: 2 });
    expect(byName.elitism!.max).toBeUndefined();
    expect(byName.mutationSigma).toMatchObject({ exclusiveMin: 0, max: 10, default: 0.1 });
    expect(byName.mutationSigma!.min).toBeUndefined();
    for (const field of fields) expect(field.description).toMatch(/\w{3}/);
  });

  it("gives de's F and CR, and their defaults are the ones core fills in", () => {
    const fields = optimizerParamFields('de');
    expect(fields).toEqual([
      expect.objectContaining({ name: 'F', label: 'F', kind: 'number', exclusiveMin: 0, max: 2, default: 0.5 }),
      expect.objectContaining({ name: 'CR', label: 'CR', kind: 'number', min: 0, max: 1, default: 0.9 }),
    ]);
    expect(fields[0]!.description).toMatch(/^Differential weight/);
    for (const id of ['ga', 'de']) {
      const filled = parseExperimentConfig({ optimizer: { id } }).optimizer.params;
      expect(Object.fromEntries(optimizerParamFields(id).map((f) => [f.name, f.default]))).toEqual(filled);
    }
  });

  it('is empty for an unknown optimiser', () => {
    expect(optimizerParamFields('no-such-optimiser')).toEqual([]);
  });

  it("shows a newly registered optimiser's fields, of every kind, without a title falling back to the name", () => {
    registerOptimizer(
      fakeOptimizer(
        'fake-fields',
        z
          .strictObject({
            learningRate: z.number().positive().lt(1).default(0.01).meta({ title: 'Learning rate', description: 'step size of each update' }),
            popSizeHint: z.int().min(1).max(100).default(8),
            antithetic: z.boolean().default(true),
            schedule: z.enum(['constant', 'cosine']).default('cosine'),
            momentum: z.number().min(0).max(1).nullable().optional(),
            // Not a field a form can offer: left out, it keeps its default.
            weights: z.array(z.number()).default([]),
          })
          .meta({ title: 'Fake search' }),
      ),
    );
    expect(optimizerParamFields('fake-fields')).toEqual([
      { name: 'learningRate', label: 'Learning rate', description: 'step size of each update', kind: 'number', exclusiveMin: 0, exclusiveMax: 1, default: 0.01 },
      { name: 'popSizeHint', label: 'Pop size hint', kind: 'integer', min: 1, max: 100, default: 8 },
      { name: 'antithetic', label: 'Antithetic', kind: 'boolean', default: true },
      { name: 'schedule', label: 'Schedule', kind: 'enum', options: ['constant', 'cosine'], default: 'cosine' },
      { name: 'momentum', label: 'Momentum', kind: 'number', min: 0, max: 1 },
    ]);
    expect(optimizerSummaries().find((s) => s.id === 'fake-fields')).toEqual({
      id: 'fake-fields',
      label: 'Fake search',
      reference: 'Fake search with a made-up rule (Nobody 2024)',
    });
  });

  it('gives an optimiser whose schema JSON Schema cannot express no fields, rather than failing', () => {
    registerOptimizer(fakeOptimizer('fake-opaque', z.custom<{ a: number }>(() => true)));
    expect(optimizerParamFields('fake-opaque')).toEqual([]);
  });
});

describe('optimizerSummaries', () => {
  it('lists ga and de first, labelled from their references', () => {
    expect(optimizerSummaries().slice(0, 2)).toEqual([
      { id: 'ga', label: 'Generational GA', reference: ga.reference },
      { id: 'de', label: 'Differential evolution DE/rand/1/bin', reference: de.reference },
    ]);
  });
});

describe('labelFromName', () => {
  it('splits names into words and keeps acronyms', () => {
    expect(labelFromName('tournamentSize')).toBe('Tournament size');
    expect(labelFromName('sigma_init')).toBe('Sigma init');
    expect(labelFromName('CR')).toBe('CR');
    expect(labelFromName('F')).toBe('F');
    expect(labelFromName('useESNoise')).toBe('Use ES noise');
  });
});
