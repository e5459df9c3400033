import { optimizerParamFields, optimizers, parseExperimentConfig } from '@crowdanim/core/schema';
import { describe, expect, it } from 'vitest';
import { z } from 'zod';
import { defaultDraft, draftFromConfig, evaluateDraft, type FormDraft } from './form-model';
import { fieldOfJsonSchema, isSchemaNode } from './param-input';
import { MAX_SCENARIOS, newPushDraft, newRandomDraft, newScenarioDraft, RANDOM_FIELDS, terrainFields, withTerrainKind } from './scenario-model';

const withScenarios = (draft: FormDraft, ...kinds: string[]): FormDraft => ({ ...draft, scenarios: kinds.map((kind) => newScenarioDraft(kind)) });

describe('scenarios in the form model', () => {
  it('round-trips a config with scenarios: draft, input and config mean the same', () => {
    const config = parseExperimentConfig({
      episodeSeconds: 9,
      fitness: { acrossScenarios: 'worst' },
      scenarios: [
        { name: 'down the stairs', terrain: { kind: 'stairs', direction: 'down', stepHeight: 0.1, count: 4 } },
        { terrain: { kind: 'gaps', width: 0.3 }, pushes: [{ time: 2.5, body: 'torso', impulse: { x: -20, y: 5 } }, { time: 1, body: 'thigh_left', impulse: { x: 10 } }] },
        { terrain: { kind: 'rough', seed: 7 }, randomPushes: { count: 2, seed: 9, from: 2, to: 6, maxImpulse: { x: 25, y: 4 }, body: 'torso' } },
        { terrain: { kind: 'slope', angle: -4 }, randomPushes: {} },
        {},
      ],
    });
    const draft = draftFromConfig(JSON.parse(JSON.stringify(config)));
    expect(draft.acrossScenarios).toBe('worst');
    expect(draft.scenarios.map((s) => s.kind)).toEqual(['stairs', 'gaps', 'rough', 'slope', 'flat']);
    expect(draft.scenarios[0]).toMatchObject({ name: 'down the stairs', terrain: { stepHeight: '0.1', stepDepth: '0.5', count: '4', direction: 'down', start: '1' } });
    expect(draft.scenarios[1]!.pushes).toEqual([
      { time: '2.5', body: 'torso', x: '-20', y: '5' },
      { time: '1', body: 'thigh_left', x: '10', y: '0' },
    ]);
    expect(draft.scenarios[2]!.random).toEqual({ count: '2', seed: '9', from: '2', to: '6', maxX: '25', maxY: '4', body: 'torso' });
    const evaluated = evaluateDraft(draft);
    expect(evaluated.errors).toEqual({});
    expect(evaluated.config).toEqual(config);
    // What "Save configuration" writes, read again, is the same config.
    expect(parseExperimentConfig(JSON.parse(JSON.stringify(evaluated.input)))).toEqual(config);
  });

  it('leaves `scenarios` out without any, and puts defaults in for a new scenario', () => {
    expect('scenarios' in evaluateDraft(defaultDraft()).input).toBe(false);
    expect(evaluateDraft(defaultDraft()).config).toEqual(parseExperimentConfig({}));
    const stairs = evaluateDraft(withScenarios(defaultDraft(), 'stairs'));
    expect(stairs.errors).toEqual({});
    expect(stairs.config?.scenarios).toEqual(parseExperimentConfig({ scenarios: [{ terrain: { kind: 'stairs' } }] }).scenarios);
    expect(stairs.config?.fitness.acrossScenarios).toBeUndefined();
    // Removing the last one gives the flat config back.
    expect(evaluateDraft({ ...withScenarios(defaultDraft(), 'stairs'), scenarios: [] }).config).toEqual(parseExperimentConfig({}));
  });

  it("offers each terrain's parameters from core's schema: titles, descriptions, bounds and defaults", () => {
    expect(terrainFields('flat')).toEqual([]);
    expect(terrainFields('stairs').map((f) => [f.name, f.label, f.kind, f.min, f.max, f.default])).toEqual([
      ['stepHeight', 'Step height (m)', 'number', 0.01, 0.4, 0.06],
      ['stepDepth', 'Step depth (m)', 'number', 0.1, 3, 0.5],
      ['count', 'Steps', 'integer', 1, 200, 10],
      ['direction', 'Direction', 'enum', undefined, undefined, 'up'],
      ['start', 'Starts at (m)', 'number', 0.5, 50, 1],
    ]);
    expect(terrainFields('stairs').find((f) => f.name === 'direction')?.options).toEqual(['up', 'down']);
    expect(terrainFields('slope').find((f) => f.name === 'angle')?.hint).toBe('Positive climbs, negative descends. Default 5; from -20 to 20.');
    expect(terrainFields('gaps').map((f) => f.name)).toEqual(['width', 'spacing', 'count', 'depth', 'start']);
    expect(terrainFields('rough').find((f) => f.name === 'seed')?.step).toBe('1');
    expect(RANDOM_FIELDS.map((f) => [f.name, f.default, f.min, f.max])).toEqual([
      ['count', 3, 1, 50],
      ['seed', 1, 0, 4294967295],
      ['from', 1, 0, 60],
      ['to', 8, 0, 60],
      ['maxX', 30, 0, 150],
      ['maxY', 0, 0, 150],
    ]);
  });

  it("reads a JSON Schema property as core reads an optimiser's parameter", () => {
    for (const id of ['ga', 'de']) {
      const schema = z.toJSONSchema(optimizers.get(id)!.paramsSchema, { io: 'input', unrepresentable: 'any' }) as { properties: Record<string, unknown> };
      const fields = Object.entries(schema.properties).map(([name, node]) => (isSchemaNode(node) ? fieldOfJsonSchema(name, node) : undefined));
      expect(fields).toEqual(optimizerParamFields(id));
    }
  });

  it('starts a newly picked terrain at its defaults, and leaves a blank parameter to its default', () => {
    const stairs = withTerrainKind(newScenarioDraft(), 'stairs');
    expect(stairs.terrain).toEqual({ stepHeight: '0.06', stepDepth: '0.5', count: '10', direction: 'up', start: '1' });
    const slope = withTerrainKind({ ...stairs, terrain: { ...stairs.terrain, stepHeight: '0.2' } }, 'slope');
    expect(slope.terrain).toEqual({ angle: '5', start: '1', length: '20' });
    const blank = evaluateDraft({ ...defaultDraft(), scenarios: [{ ...slope, terrain: { ...slope.terrain, angle: ' ' } }] });
    expect(blank.config?.scenarios?.[0]?.terrain).toEqual({ kind: 'slope', angle: 5, start: 1, length: 20 });
    const random = evaluateDraft({ ...defaultDraft(), scenarios: [{ ...newScenarioDraft(), random: { ...newRandomDraft(), maxY: '' } }] });
    expect(random.config?.scenarios?.[0]?.randomPushes).toEqual({ count: 3, seed: 1, from: 1, to: 8, maxImpulse: { x: 30, y: 0 } });
  });

  it("names the field of each of core's errors", () => {
    const base = defaultDraft();
    const one = (patch: (s: FormDraft['scenarios'][number]) => FormDraft['scenarios'][number], draft: FormDraft = base) =>
      evaluateDraft({ ...draft, scenarios: [patch(withTerrainKind(newScenarioDraft(), 'stairs'))] }).errors;

    expect(one((s) => ({ ...s, terrain: { ...s.terrain, stepHeight: '2' } }))).toEqual({ 'scenario.0.terrain.stepHeight': ['Too big: expected number to be <=0.4'] });
    expect(one((s) => ({ ...s, terrain: { ...s.terrain, count: 'many' } }))).toEqual({ 'scenario.0.terrain.count': ['must be a number'] });
    expect(one((s) => ({ ...s, kind: 'lava', terrain: {} }))['scenario.0.terrain']).toEqual(['terrain.kind must be one of flat, slope, stairs, rough, gaps']);
    expect(one((s) => ({ ...s, name: ' ' }))).toEqual({});
    expect(Object.keys(one((s) => ({ ...s, name: 'x'.repeat(41) })))).toEqual(['scenario.0.name']);

    const pushed = (push: Partial<ReturnType<typeof newPushDraft>>) => one((s) => ({ ...s, pushes: [{ ...newPushDraft('torso'), ...push }] }));
    expect(pushed({})).toEqual({});
    expect(pushed({ body: 'head' })['scenario.0.push.0.body']?.join(' ')).toMatch(/^no body "head" in skeleton walker-v1 \(its bodies: torso, /);
    expect(pushed({ time: '12' })['scenario.0.push.0.time']?.join(' ')).toMatch(/after the episode's end \(episodeSeconds 10\)/);
    expect(pushed({ time: '' })).toEqual({ 'scenario.0.push.0.time': ['required'] });
    expect(pushed({ x: 'hard' })).toEqual({ 'scenario.0.push.0.x': ['must be a number'] });
    expect(Object.keys(pushed({ y: '500' }))).toEqual(['scenario.0.push.0.y']);

    const random = (patch: Partial<ReturnType<typeof newRandomDraft>>) => one((s) => ({ ...s, random: { ...newRandomDraft(), ...patch } }));
    expect(random({})).toEqual({});
    expect(random({ to: '12', from: '2' })['scenario.0.random.to']?.join(' ')).toMatch(/after the episode's end/);
    expect(Object.keys(random({ maxX: '-1' }))).toEqual(['scenario.0.random.maxX']);
    expect(random({ from: '7', to: '3' })).toEqual({ 'scenario.0.random.from': ['randomPushes.from must not be after randomPushes.to'] });
    expect(random({ body: 'tail' })['scenario.0.random.body']?.join(' ')).toMatch(/no body "tail"/);

    // A key the form does not know (from a loaded file) is named with its path on the scenario.
    expect(evaluateDraft(draftFromConfig({ scenarios: [{ friction: 2 }] })).errors).toEqual({ 'scenario.0': ['Unrecognized key: "friction"'] });
    expect(evaluateDraft(draftFromConfig({ scenarios: [{ pushes: [{ time: 1, body: 'torso', impulse: {}, when: 2 }] }] })).errors).toEqual({
      'scenario.0.pushes': ['scenarios[0].pushes[0]: Unrecognized key: "when"'],
    });
    expect(evaluateDraft(draftFromConfig({ scenarios: [{ terrain: { kind: 'stairs', steps: 3 } }] })).errors).toEqual({ 'scenario.0.terrain': ['Unrecognized key: "steps"'] });
    expect(evaluateDraft({ ...withScenarios(base, 'flat'), acrossScenarios: 'best' }).errors.acrossScenarios?.join(' ')).toMatch(/mean.*worst/);
    const tooMany = evaluateDraft(withScenarios(base, ...Array.from({ length: MAX_SCENARIOS + 1 }, () => 'flat')));
    expect(tooMany.errors).toEqual({ scenarios: ['Too big: expected array to have <=8 items'] });
  });
});
