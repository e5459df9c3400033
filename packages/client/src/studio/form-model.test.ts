import { CONFIG_VERSION, parseExperimentConfig, resolveExperiment, type ExperimentConfig } from '@crowdanim/core/schema';
import { describe, expect, it } from 'vitest';
import { defaultDraft, draftFromConfig, evaluateDraft, optimizerChoices, optimizerParams, paramStep, presetDraft, rangeText, withOptimizer } from './form-model';

const resolveLayout = (config: ExperimentConfig) => resolveExperiment(config).layout.sizes;

describe('config versions in the form model', () => {
  it('evaluates the default draft to the default config, at the newest version', () => {
    const evaluated = evaluateDraft(defaultDraft());
    expect(evaluated.config).toEqual(parseExperimentConfig({}));
    expect(evaluated.input.version).toBe(CONFIG_VERSION);
    expect(evaluated.errors).toEqual({});
  });

  it("fills a version 1 config's draft with version 1's defaults and gives back a version 1 config of the same meaning", () => {
    const draft = draftFromConfig({ version: 1 });
    expect(draft).toMatchObject({
      version: 1,
      observation: 'paper',
      hidden: '30,30,30',
      optimizer: 'de',
      population: '64',
      generations: '100',
      fitnessPreset: 'walk',
      actuation: 'torque',
      servoGain: '10',
      clockHz: '0.8',
    });
    const evaluated = evaluateDraft(draft);
    expect(evaluated.config).toEqual(parseExperimentConfig({ version: 1 }));
    expect(evaluated.input.version).toBe(1);
    // What "Save configuration" writes, read again, means the same.
    expect(parseExperimentConfig(evaluated.input)).toEqual(parseExperimentConfig({ version: 1 }));
  });

  it("fills a versionless config's draft with the newest version's defaults", () => {
    const newest = parseExperimentConfig({});
    expect(draftFromConfig({ population: 10 })).toMatchObject({
      version: CONFIG_VERSION,
      observation: newest.observation,
      hidden: newest.network.hidden.join(','),
      optimizer: newest.optimizer.id,
      generations: String(newest.generations),
      fitnessPreset: newest.fitness.preset,
      actuation: newest.control.actuation,
    });
    expect(evaluateDraft(draftFromConfig({ population: 10 })).config).toEqual(parseExperimentConfig({ population: 10 }));
  });

  it('gives the presets as whole drafts', () => {
    expect(presetDraft('default')).toEqual(defaultDraft());
    expect(presetDraft('paper')).toEqual(draftFromConfig({ version: 1 }));
    expect(presetDraft('fast')).toEqual(draftFromConfig({ version: 2 }));
  });

  it('carries the clock speed, the symmetric network and ending on contact; a version 2 config keeps neither field', () => {
    const draft = defaultDraft();
    expect(draft).toMatchObject({ clock: 'adaptive', symmetric: 'yes', terminateOnContact: '' });
    const changed = evaluateDraft({ ...draft, clock: 'fixed', symmetric: 'no', terminateOnContact: 'yes' });
    expect(changed.config).toMatchObject({ control: { clock: 'fixed' }, network: { symmetric: false }, fitness: { terminateOnContact: true } });
    expect(resolveLayout(changed.config!)).toEqual([21, 8, 4]);
    const bad = evaluateDraft({ ...draft, clock: 'wobbly' });
    expect(bad.errors.clock?.join(' ')).toMatch(/fixed|adaptive/);
    expect(draft).toMatchObject({ startsCount: '2', startsTrial: '47' });
    const one = evaluateDraft({ ...draft, startsCount: '1', startsTrial: '1' });
    expect(one.config?.optimizer.starts).toEqual({ count: 1, trial: 1 });
    expect(evaluateDraft({ ...draft, startsTrial: '' }).errors.startsTrial).toEqual(['required with starts']);
    expect(evaluateDraft({ ...draft, startsCount: '12' }).errors.startsCount?.join(' ')).toMatch(/8/);
    const v2 = evaluateDraft(draftFromConfig({ version: 2 }));
    expect(v2.config).toEqual(parseExperimentConfig({ version: 2 }));
    expect(v2.input.control).not.toHaveProperty('clock');
    expect(v2.input.network).not.toHaveProperty('symmetric');
    expect(v2.input.optimizer).not.toHaveProperty('starts');
  });

  it('keeps a version core does not know and reports it, rather than reading it as another version', () => {
    const evaluated = evaluateDraft(draftFromConfig({ version: 4 }));
    expect(evaluated.input.version).toBe(4);
    expect(evaluated.config).toBeNull();
    expect(evaluated.errors.form?.join(' ')).toMatch(/^version: .*1, 2, 3/);
  });

  it('maps control errors to the control fields', () => {
    const draft = defaultDraft();
    expect(evaluateDraft({ ...draft, actuation: 'pd' }).errors.actuation?.join(' ')).toMatch(/torque|servo/);
    expect(evaluateDraft({ ...draft, servoGain: 'fast' }).errors.servoGain).toEqual(['must be a number']);
    expect(evaluateDraft({ ...draft, servoGain: '-1' }).errors.servoGain).toHaveLength(1);
    expect(evaluateDraft({ ...draft, clockHz: '' }).errors.clockHz).toEqual(['required']);
    expect(Object.keys(evaluateDraft({ ...draft, clockHz: '20' }).errors)).toEqual(['clockHz']);
  });
});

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
