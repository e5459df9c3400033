import { builtInSkeletons, parseExperimentConfig } from '@crowdanim/core/schema';
import { fireEvent, render, screen } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { useState } from 'react';
import { describe, expect, it } from 'vitest';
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

/** The error text linked to a field by aria-describedby. */
function errorOf(field: HTMLElement): string {
  const ids = (field.getAttribute('aria-describedby') ?? '').split(' ').filter(Boolean);
  return ids
    .map((id) => document.getElementById(id))
    .filter((el): el is HTMLElement => el?.getAttribute('role') === 'alert')
    .map((el) => el.textContent)
    .join(' ');
}

describe('ConfigForm', () => {
  it('starts valid with the default config', () => {
    const { last } = setup();
    expect(last().config).toEqual(parseExperimentConfig({}));
    expect(screen.queryAllByRole('alert')).toHaveLength(0);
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
    const spec = { ...builtInSkeletons['hopper-v1']!, id: 'uploaded-v1' };
    const file = new File([JSON.stringify(spec)], 'spec.json', { type: 'application/json' });
    await user.upload(screen.getByLabelText('Upload skeleton JSON'), file);
    await screen.findByDisplayValue(/uploaded-v1/);
    expect(last().config?.skeleton).toMatchObject({ id: 'uploaded-v1' });
  });

  it('maps optimiser parameter errors to their fields', async () => {
    const { user } = setup();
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
      { skeleton: 'dinosaur', optimizer: { id: 'ga', params: { elitism: 1 } }, fitness: { preset: 'stand', terminate: false }, noise: 'builtin' },
      { skeleton: { ...builtInSkeletons['hopper-v1']!, id: 'my_hopper-v1' }, network: { hidden: [] }, fitness: { weights: { distance: 2 } } },
    ];
    for (const input of configs) {
      const config = parseExperimentConfig(input);
      expect(evaluateDraft(draftFromConfig(config)).config).toEqual(config);
    }
  });
});
