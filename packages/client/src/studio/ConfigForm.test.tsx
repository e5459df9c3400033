import { builtInSkeletons, CONFIG_PRESETS, CONFIG_VERSION, optimizers, parseExperimentConfig, resolveExperiment } from '@crowdanim/core/schema';
import { registerOptimizer } from '@crowdanim/core/sim';
import { fireEvent, render, screen } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { useState } from 'react';
import { describe, expect, it } from 'vitest';
import { z } from 'zod';
import { ConfigForm } from './ConfigForm';
import { defaultDraft, draftFromConfig, evaluateDraft, type Evaluated, type FormDraft } from './form-model';

/** The form as the studio uses it: a draft in state, evaluated on every change. */
function Harness({ initial = defaultDraft(), onEvaluated }: { initial?: FormDraft; onEvaluated(e: Evaluated): void }) {
  const [draft, setDraft] = useState(initial);
  const evaluated = evaluateDraft(draft);
  onEvaluated(evaluated);
  return <ConfigForm draft={draft} errors={evaluated.errors} onChange={setDraft} />;
}

function setup(initial?: FormDraft) {
  let last: Evaluated | undefined;
  render(<Harness {...(initial ? { initial } : {})} onEvaluated={(e) => (last = e)} />);
  return { user: userEvent.setup(), last: () => last! };
}

/** The elements linked to a field by aria-describedby. */
function describedBy(field: HTMLElement): HTMLElement[] {
  const ids = (field.getAttribute('aria-describedby') ?? '').split(' ').filter(Boolean);
  return ids.map((id) => document.getElementById(id)).filter((el): el is HTMLElement => el !== null);
}

/** The error text linked to a field by aria-describedby. */
function errorOf(field: HTMLElement): string {
  return describedBy(field)
    .filter((el) => el.getAttribute('role') === 'alert')
    .map((el) => el.textContent)
    .join(' ');
}

/** The help text (not the errors) linked to a field by aria-describedby. */
function hintOf(field: HTMLElement): string {
  return describedBy(field)
    .filter((el) => el.getAttribute('role') !== 'alert')
    .map((el) => el.textContent)
    .join(' ');
}

describe('ConfigForm', () => {
  it('starts valid with the default config', () => {
    const { last } = setup();
    expect(last().config).toEqual(parseExperimentConfig({}));
    expect(last().input.version).toBe(CONFIG_VERSION);
    expect(screen.getByText(`Config version ${CONFIG_VERSION}`)).toBeTruthy();
    expect(screen.queryAllByRole('alert')).toHaveLength(0);
  });

  it("offers the new observation, fitness preset and term, and the control fields at the newest version's defaults", () => {
    setup();
    const defaults = parseExperimentConfig({});
    const observation = screen.getByRole('combobox', { name: 'Observation' }) as HTMLSelectElement;
    expect([...observation.options].map((o) => o.value)).toContain('gait');
    expect(observation.value).toBe(defaults.observation);
    const preset = screen.getByRole('combobox', { name: 'Fitness preset' }) as HTMLSelectElement;
    expect([...preset.options].map((o) => o.value)).toContain('steady-walk');
    expect(preset.value).toBe(defaults.fitness.preset);
    expect(screen.getByRole('spinbutton', { name: 'Weight fell' })).toBeTruthy();
    const actuation = screen.getByRole('combobox', { name: 'Actuation' }) as HTMLSelectElement;
    expect([...actuation.options].map((o) => o.value)).toEqual(['torque', 'servo']);
    expect(actuation.value).toBe(defaults.control.actuation);
    expect(hintOf(actuation)).toBe("torque: the paper's raw joint torques; servo: outputs are target angles held by joint motors");
    expect(screen.getByRole('spinbutton', { name: 'Servo gain' })).toHaveProperty('value', String(defaults.control.servoGain));
    expect(screen.getByRole('spinbutton', { name: 'Clock (Hz)' })).toHaveProperty('value', String(defaults.control.clockHz));
    expect(screen.getByRole('textbox', { name: 'Hidden layers' })).toHaveProperty('value', defaults.network.hidden.join(','));
  });

  it("the paper preset gives exactly the paper's setting, and the default preset the default config", async () => {
    const { user, last } = setup();
    // Edits are replaced by the preset, not merged into it.
    const population = screen.getByRole('spinbutton', { name: 'Population' });
    await user.clear(population);
    await user.type(population, '12');
    const paperButton = screen.getByRole('button', { name: "Preset: The paper's setting" });
    expect(hintOf(paperButton)).toBe(CONFIG_PRESETS.paper.description);
    await user.click(paperButton);
    const paper = last().config!;
    expect(paper).toEqual(parseExperimentConfig({ version: 1 }));
    expect(last().input.version).toBe(1);
    expect(resolveExperiment(paper).layout.sizes.join(':')).toBe('21:30:30:30:4');
    expect(paper).toMatchObject({
      version: 1,
      observation: 'paper',
      network: { hidden: [30, 30, 30] },
      control: { actuation: 'torque' },
      optimizer: { id: 'de' },
      population: 64,
      generations: 100,
      fitness: { preset: 'walk' },
    });
    expect(screen.getByRole('textbox', { name: 'Hidden layers' })).toHaveProperty('value', '30,30,30');
    expect(screen.getByRole('combobox', { name: 'Actuation' })).toHaveProperty('value', 'torque');
    expect(screen.getByText('Config version 1')).toBeTruthy();

    const defaultButton = screen.getByRole('button', { name: 'Preset: Walks naturally (default)' });
    expect(hintOf(defaultButton)).toBe(CONFIG_PRESETS.default.description);
    await user.click(defaultButton);
    expect(last().config).toEqual(parseExperimentConfig({}));
    expect(screen.getByText(`Config version ${CONFIG_VERSION}`)).toBeTruthy();
  });

  it('keeps a loaded version 1 config at version 1, with version 1 defaults in the fields', () => {
    const { last } = setup(draftFromConfig({ version: 1, population: 10 }));
    expect(last().config).toEqual(parseExperimentConfig({ version: 1, population: 10 }));
    expect(last().input.version).toBe(1);
    expect(screen.getByText('Config version 1')).toBeTruthy();
    expect(screen.getByRole('combobox', { name: 'Observation' })).toHaveProperty('value', 'paper');
    expect(screen.getByRole('combobox', { name: 'Optimizer' })).toHaveProperty('value', 'de');
    expect(screen.getByRole('combobox', { name: 'Fitness preset' })).toHaveProperty('value', 'walk');
    expect(screen.getByRole('spinbutton', { name: 'Generations' })).toHaveProperty('value', '100');
  });

  it('gives the control fields to the config and shows their errors at those fields', async () => {
    const { user, last } = setup();
    await user.selectOptions(screen.getByRole('combobox', { name: 'Actuation' }), 'torque');
    const gain = screen.getByRole('spinbutton', { name: 'Servo gain' });
    await user.clear(gain);
    await user.type(gain, '25');
    const clock = screen.getByRole('spinbutton', { name: 'Clock (Hz)' });
    await user.clear(clock);
    await user.type(clock, '1.5');
    expect(last().config?.control).toEqual({ actuation: 'torque', servoGain: 25, clockHz: 1.5, clock: 'adaptive' });
    expect(evaluateDraft(draftFromConfig(last().config)).config).toEqual(last().config);

    await user.clear(gain);
    await user.type(gain, '0');
    expect(gain.getAttribute('aria-invalid')).toBe('true');
    expect(errorOf(gain)).toMatch(/>\s*0|too small/i);
    expect(last().config).toBeNull();
    expect(clock.getAttribute('aria-invalid')).toBeNull();
    expect(screen.getByRole('combobox', { name: 'Actuation' }).getAttribute('aria-invalid')).toBeNull();
    await user.clear(gain);
    await user.type(gain, '150');
    expect(errorOf(gain)).toMatch(/100/);
    await user.clear(gain);
    expect(errorOf(gain)).toBe('required');
    await user.type(gain, '5');
    expect(gain.getAttribute('aria-invalid')).toBeNull();

    await user.clear(clock);
    await user.type(clock, '11');
    expect(clock.getAttribute('aria-invalid')).toBe('true');
    expect(errorOf(clock)).toMatch(/10/);
    expect(gain.getAttribute('aria-invalid')).toBeNull();
  });

  it('shows a bad population at the Population field as the user types', async () => {
    const { user, last } = setup();
    const population = screen.getByRole('spinbutton', { name: 'Population' });
    await user.clear(population);
    await user.type(population, '2');
    expect(population.getAttribute('aria-invalid')).toBe('true');
    expect(errorOf(population)).toMatch(/>=\s*4|too small/i);
    expect(last().config).toBeNull();
    // Other fields stay valid.
    expect(screen.getByRole('spinbutton', { name: 'Seed' }).getAttribute('aria-invalid')).toBeNull();
    await user.type(population, '0');
    expect(population.getAttribute('aria-invalid')).toBeNull();
    expect(last().config?.population).toBe(20);
  });

  it('says a cleared required number is required', async () => {
    const { user } = setup();
    const generations = screen.getByRole('spinbutton', { name: 'Generations' });
    await user.clear(generations);
    expect(errorOf(generations)).toBe('required');
  });

  it('points a broken custom skeleton error at the field path', async () => {
    const { user, last } = setup();
    await user.selectOptions(screen.getByRole('combobox', { name: 'Skeleton' }), 'Custom…');
    await user.click(screen.getByRole('radio', { name: 'JSON' }));
    const field = screen.getByRole('textbox', { name: 'Custom skeleton JSON' });
    // Selecting Custom… starts from the current built-in skeleton, which is valid.
    expect(field.getAttribute('aria-invalid')).toBeNull();
    expect(last().config).not.toBeNull();
    const spec = {
      id: 'mine-v1',
      bodies: [
        { name: 'torso', shape: 'box', width: 0.3, height: 0.6, position: { x: 0, y: 1.2 }, density: 100 },
        { name: 'leg', shape: 'box', width: 0.1, height: 0.8, position: { x: 0, y: 0.45 }, density: 100 },
      ],
      joints: [
        { name: 'hip', parent: 'torso', child: 'leg', anchor: { x: 0, y: 0.88 }, lowerAngle: -1, upperAngle: 1, maxTorque: 100 },
        { name: 'knee', parent: 'femur', child: 'torso', anchor: { x: 0, y: 0.88 }, lowerAngle: -1, upperAngle: 1, maxTorque: 100 },
      ],
      pelvis: 'torso',
      pelvisMinHeight: 0.5,
    };
    fireEvent.change(field, { target: { value: JSON.stringify(spec) } });
    expect(field.getAttribute('aria-invalid')).toBe('true');
    expect(errorOf(field)).toContain('joints[1].parent: unknown body "femur"');
    expect(last().config).toBeNull();
    // The other fields are still checked.
    expect(screen.getByRole('textbox', { name: 'Hidden layers' }).getAttribute('aria-invalid')).toBeNull();

    fireEvent.change(field, { target: { value: '{"id": "mine-v1", ' } });
    expect(errorOf(field)).toMatch(/not valid JSON/);
  });

  it('takes an uploaded skeleton file', async () => {
    const { user, last } = setup();
    await user.selectOptions(screen.getByRole('combobox', { name: 'Skeleton' }), 'Custom…');
    await user.click(screen.getByRole('radio', { name: 'JSON' }));
    const spec = { ...builtInSkeletons['hopper-v1']!, id: 'uploaded-v1' };
    const file = new File([JSON.stringify(spec)], 'spec.json', { type: 'application/json' });
    await user.upload(screen.getByLabelText('Upload skeleton JSON'), file);
    await screen.findByDisplayValue(/uploaded-v1/);
    expect(last().config?.skeleton).toMatchObject({ id: 'uploaded-v1' });
  });

  it('maps optimiser parameter errors to their fields', async () => {
    const { user } = setup(draftFromConfig({ optimizer: { id: 'de' } }));
    const f = screen.getByRole('spinbutton', { name: 'F' });
    await user.clear(f);
    await user.type(f, '3');
    expect(errorOf(f)).toMatch(/F must be in \(0, 2\]/);
    await user.selectOptions(screen.getByRole('combobox', { name: 'Optimizer' }), 'ga');
    expect(screen.queryByRole('spinbutton', { name: 'F' })).toBeNull();
    const tournament = screen.getByRole('spinbutton', { name: 'Tournament size' });
    await user.clear(tournament);
    await user.type(tournament, '1');
    expect(errorOf(tournament)).toMatch(/tournamentSize must be at least 2/);
  });

  it('offers every registered optimiser by label and id, with its reference as the hint', async () => {
    const { user } = setup();
    const select = screen.getByRole('combobox', { name: 'Optimizer' });
    const options = [...select.querySelectorAll('option')];
    expect(options.map((o) => o.value)).toEqual([...optimizers.keys()]);
    expect(options.find((o) => o.value === 'ga')?.textContent).toBe('Generational GA (ga)');
    const defaultOptimizer = parseExperimentConfig({}).optimizer.id;
    expect(select).toHaveProperty('value', defaultOptimizer);
    expect(hintOf(select)).toBe(optimizers.get(defaultOptimizer)!.reference);
    await user.selectOptions(select, 'de');
    expect(hintOf(select)).toBe(optimizers.get('de')!.reference);
    await user.selectOptions(select, 'ga');
    expect(hintOf(select)).toBe(optimizers.get('ga')!.reference);
  });

  it("derives each parameter's input from the optimiser's params schema", async () => {
    const { user } = setup(draftFromConfig({ optimizer: { id: 'de' } }));
    const f = screen.getByRole('spinbutton', { name: 'F' });
    expect(f.getAttribute('max')).toBe('2');
    // F > 0 is exclusive, which an input's min cannot say; the hint does.
    expect(f.getAttribute('min')).toBeNull();
    expect(f.getAttribute('step')).toBe('0.01');
    expect(f.getAttribute('placeholder')).toBe('0.5');
    expect(hintOf(f)).toBe('Differential weight: the scale of the difference vector added to the base genome. Default 0.5; more than 0, at most 2.');
    await user.selectOptions(screen.getByRole('combobox', { name: 'Optimizer' }), 'ga');
    const tournament = screen.getByRole('spinbutton', { name: 'Tournament size' });
    expect([tournament.getAttribute('min'), tournament.getAttribute('max'), tournament.getAttribute('step')]).toEqual(['2', '64', '1']);
    expect(hintOf(tournament)).toMatch(/\. Default 3; from 2 to 64\.$/);
    expect(hintOf(screen.getByRole('spinbutton', { name: 'Elitism' }))).toMatch(/\. Default 2; at least 0\.$/);
    expect(screen.getByRole('spinbutton', { name: 'Mutation sigma' }).getAttribute('step')).toBe('0.01');
  });

  it("shows a newly registered optimiser's parameters and passes them to its schema", async () => {
    registerOptimizer({
      id: 'test-es',
      reference: 'Test evolution strategy with antithetic sampling (Nobody 2024)',
      paramsSchema: z.strictObject({
        sigmaInit: z.number().positive().max(5).default(0.2).meta({ description: 'the starting step size' }),
        lambdaScale: z.int().min(1).max(8).default(1).meta({ title: 'Offspring scale' }),
        antithetic: z.boolean().default(true).meta({ title: 'Mirrored samples' }),
        schedule: z.enum(['constant', 'decay']).default('constant'),
      }),
      init: () => null,
      ask: (state) => ({ state, candidates: [] }),
      tell: (state) => state,
      best: () => null,
    });
    const { user, last } = setup();
    const select = screen.getByRole('combobox', { name: 'Optimizer' });
    expect(screen.getByRole('option', { name: 'Test evolution strategy (test-es)' })).toBeTruthy();
    await user.selectOptions(select, 'test-es');
    expect(hintOf(select)).toMatch(/^Test evolution strategy with antithetic sampling/);
    const sigma = screen.getByRole('spinbutton', { name: 'Sigma init' });
    expect(sigma.getAttribute('step')).toBe('0.01');
    expect(hintOf(sigma)).toBe('The starting step size. Default 0.2; more than 0, at most 5.');
    expect(last().config?.optimizer).toEqual({ id: 'test-es', params: { sigmaInit: 0.2, lambdaScale: 1, antithetic: true, schedule: 'constant' }, starts: { count: 2, trial: 47 } });

    await user.clear(sigma);
    await user.type(sigma, '0.5');
    await user.selectOptions(screen.getByRole('combobox', { name: 'Mirrored samples' }), 'no');
    await user.selectOptions(screen.getByRole('combobox', { name: 'Schedule' }), 'decay');
    expect(last().config?.optimizer.params).toEqual({ sigmaInit: 0.5, lambdaScale: 1, antithetic: false, schedule: 'decay' });

    // Its schema's errors land at its fields, as ga's and de's do.
    const scale = screen.getByRole('spinbutton', { name: 'Offspring scale' });
    await user.clear(scale);
    await user.type(scale, '9');
    expect(scale.getAttribute('aria-invalid')).toBe('true');
    expect(errorOf(scale)).toMatch(/8/);
    expect(last().config).toBeNull();
  });

  it('a valid form yields exactly what parseExperimentConfig makes of its input', async () => {
    const { user, last } = setup();
    await user.selectOptions(screen.getByRole('combobox', { name: 'Skeleton' }), 'hopper-v1');
    await user.selectOptions(screen.getByRole('combobox', { name: 'Observation' }), 'extended');
    const hidden = screen.getByRole('textbox', { name: 'Hidden layers' });
    await user.clear(hidden);
    await user.type(hidden, '16, 8');
    await user.selectOptions(screen.getByRole('combobox', { name: 'Fitness preset' }), 'jump');
    await user.type(screen.getByRole('spinbutton', { name: 'Weight energy' }), '-0.5');
    await user.selectOptions(screen.getByRole('combobox', { name: 'Optimizer' }), 'ga');
    const sigma = screen.getByRole('spinbutton', { name: 'Mutation sigma' });
    await user.clear(sigma);
    await user.type(sigma, '0.2');
    await user.selectOptions(screen.getByRole('combobox', { name: 'Noise' }), 'chaos');
    for (const [name, value] of [
      ['Seed', '42'],
      ['Population', '12'],
      ['Generations', '7'],
      ['Episode seconds', '2.5'],
    ] as const) {
      const input = screen.getByRole('spinbutton', { name });
      await user.clear(input);
      await user.type(input, value);
    }
    expect(screen.queryAllByRole('alert')).toHaveLength(0);
    const expected = parseExperimentConfig({
      skeleton: 'hopper-v1',
      observation: 'extended',
      network: { hidden: [16, 8] },
      fitness: { preset: 'jump', weights: { energy: -0.5 } },
      optimizer: { id: 'ga', params: { mutationSigma: 0.2 } },
      noise: 'chaos',
      seed: 42,
      population: 12,
      generations: 7,
      episodeSeconds: 2.5,
    });
    expect(last().config).toEqual(expected);
    expect(parseExperimentConfig(last().input)).toEqual(expected);
  });

  it('loads any valid config into the form and gives it back unchanged', () => {
    const configs = [
      {},
      { version: 1 },
      { version: 1, skeleton: 'hopper', population: 10, control: { servoGain: 5 }, fitness: { preset: 'stand' } },
      { version: 2, observation: 'paper', control: { actuation: 'torque', clockHz: 2 } },
      { control: { actuation: 'servo', servoGain: 40, clockHz: 0.5 }, network: { hidden: [8] } },
      { skeleton: 'dinosaur', optimizer: { id: 'ga', params: { elitism: 1 } }, fitness: { preset: 'stand', terminate: false }, noise: 'builtin' },
      { skeleton: { ...builtInSkeletons['hopper-v1']!, id: 'my_hopper-v1' }, network: { hidden: [] }, fitness: { weights: { distance: 2 } } },
    ];
    for (const input of configs) {
      const config = parseExperimentConfig(input);
      expect(evaluateDraft(draftFromConfig(config)).config).toEqual(config);
      // The config as written (unset fields left to its version's defaults) reads the same as the parsed one.
      expect(evaluateDraft(draftFromConfig(input)).config).toEqual(config);
    }
  });
});
