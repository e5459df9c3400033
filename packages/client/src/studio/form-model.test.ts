import { parseExperimentConfig } from '@crowdanim/core/schema';
import { describe, expect, it } from 'vitest';
import { draftFromConfig, evaluateDraft, optimizerChoices, optimizerParams, paramStep, rangeText, withOptimizer } from './form-model';

describe('optimiser parameters in the form model', () => {
  it('offers the registered optimisers', () => {
    expect(optimizerChoices().map((o) => o.id)).toEqual(expect.arrayContaining(['ga', 'de']));
  });

  it("derives ga's inputs: integer steps of 1, others a power of ten about a tenth of the default", () => {
    const ga = optimizerParams('ga');
    expect(ga.map((p) => [p.name, p.step, p.placeholder])).toEqual([
      ['tournamentSize', '1', '3'],
      ['elitism', '1', '2'],
      ['crossoverRate', '0.01', '0.9'],
      ['mutationRate', '0.001', '0.05'],
      ['mutationSigma', '0.01', '0.1'],
    ]);
    expect(ga.find((p) => p.name === 'crossoverRate')?.hint).toMatch(/^The chance that a child mixes .+\. Default 0\.9; from 0 to 1\.$/);
    expect(optimizerParams('no-such-optimiser')).toEqual([]);
  });

  it('writes steps as exact powers of ten, from the default, else the range', () => {
    const base = { name: 'x', label: 'X', kind: 'number' as const };
    // 10 ** -4 would be 0.00009999999999999999.
    expect(paramStep({ ...base, default: 0.005 })).toBe('0.0001');
    expect(paramStep({ ...base, default: -20 })).toBe('1');
    expect(paramStep({ ...base, default: 0, min: 0, max: 10 })).toBe('0.1');
    expect(paramStep(base)).toBe('0.01');
    expect(paramStep({ ...base, kind: 'integer', default: 500 })).toBe('1');
  });

  it('says ranges in words', () => {
    const base = { name: 'x', label: 'X', kind: 'number' as const };
    expect(rangeText({ ...base, min: 2, max: 64 })).toBe('from 2 to 64');
    expect(rangeText({ ...base, exclusiveMin: 0, max: 10 })).toBe('more than 0, at most 10');
    expect(rangeText({ ...base, min: 0 })).toBe('at least 0');
    expect(rangeText({ ...base, exclusiveMax: 1 })).toBe('less than 1');
    expect(rangeText(base)).toBeUndefined();
  });

  it("starts a newly picked optimiser's parameters at their defaults", () => {
    const draft = withOptimizer(draftFromConfig({}), 'ga');
    expect(draft.params).toEqual({ tournamentSize: '3', elitism: '2', crossoverRate: '0.9', mutationRate: '0.05', mutationSigma: '0.1' });
    expect(evaluateDraft(draft).config?.optimizer).toEqual(parseExperimentConfig({ optimizer: { id: 'ga' } }).optimizer);
  });

  it('leaves a blank parameter to its default and reports a parameter the optimiser does not have at the optimiser', () => {
    const blank = draftFromConfig({ optimizer: { id: 'de' } });
    expect(evaluateDraft({ ...blank, params: { ...blank.params, F: ' ' } }).config?.optimizer.params).toEqual({ F: 0.5, CR: 0.9 });
    const extra = evaluateDraft(draftFromConfig({ optimizer: { id: 'de', params: { sigma: 'wide' } } }));
    expect(extra.config).toBeNull();
    expect(extra.errors.optimizer?.join(' ')).toMatch(/sigma/);
  });
});
