import { builtInSkeletons, parseExperimentConfig } from '@crowdanim/core/schema';
import { render, screen, within } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { useState } from 'react';
import { describe, expect, it } from 'vitest';
import { ConfigForm } from './ConfigForm';
import { defaultDraft, draftFromConfig, evaluateDraft, type Evaluated, type FormDraft } from './form-model';

function Harness({ initial, onEvaluated }: { initial: FormDraft; onEvaluated(e: Evaluated): void }) {
  const [draft, setDraft] = useState(initial);
  const evaluated = evaluateDraft(draft);
  onEvaluated(evaluated);
  return <ConfigForm draft={draft} errors={evaluated.errors} onChange={setDraft} />;
}

function setup(initial: FormDraft = defaultDraft()) {
  let last: Evaluated | undefined;
  render(<Harness initial={initial} onEvaluated={(e) => (last = e)} />);
  return { user: userEvent.setup(), last: () => last! };
}

const scenario = (n: number) => within(screen.getByRole('group', { name: `Scenario ${n}` }));
const errorOf = (field: HTMLElement) =>
  (field.getAttribute('aria-describedby') ?? '')
    .split(' ')
    .map((id) => document.getElementById(id))
    .filter((el) => el?.getAttribute('role') === 'alert')
    .map((el) => el!.textContent)
    .join(' ');
const preview = (n: number) => screen.getByRole('img', { name: `Terrain preview of scenario ${n}` });

describe('the Scenarios group', () => {
  it('adds a stairs scenario with its fields at their defaults and a preview of its ground, and removes it again', async () => {
    const { user, last } = setup();
    const group = within(screen.getByRole('group', { name: 'Scenarios' }));
    expect(group.queryByRole('group', { name: 'Scenario 1' })).toBeNull();
    expect(group.queryByRole('combobox', { name: 'Across scenarios' })).toBeNull();
    expect('scenarios' in last().input).toBe(false);

    await user.click(group.getByRole('button', { name: 'Add scenario' }));
    expect(preview(1).dataset.terrain).toBe('flat');
    await user.selectOptions(scenario(1).getByRole('combobox', { name: 'Terrain' }), 'stairs');
    expect((scenario(1).getByRole('spinbutton', { name: 'Step height (m)' }) as HTMLInputElement).value).toBe('0.06');
    expect((scenario(1).getByRole('spinbutton', { name: 'Steps' }) as HTMLInputElement).value).toBe('10');
    expect((scenario(1).getByRole('combobox', { name: 'Direction' }) as HTMLSelectElement).value).toBe('up');
    expect(scenario(1).getByRole('textbox', { name: 'Name' }).getAttribute('placeholder')).toBe('stairs up');
    expect(preview(1).dataset.terrain).toBe('stairs');
    expect(preview(1).dataset.groundPieces).toBe('11');
    expect(last().config?.scenarios).toEqual(parseExperimentConfig({ scenarios: [{ terrain: { kind: 'stairs' } }] }).scenarios);
    expect((screen.getByRole('combobox', { name: 'Across scenarios' }) as HTMLSelectElement).value).toBe('mean');

    // The preview follows the edits, before any run.
    const steps = scenario(1).getByRole('spinbutton', { name: 'Steps' });
    await user.clear(steps);
    await user.type(steps, '3');
    expect(preview(1).dataset.groundPieces).toBe('4');

    await user.click(scenario(1).getByRole('button', { name: 'Remove scenario 1' }));
    expect(screen.queryByRole('group', { name: 'Scenario 1' })).toBeNull();
    expect(last().config).toEqual(parseExperimentConfig({}));
  });

  it("tunes pushes on the skeleton's bodies and seeded random pushes, and shows each error at its field", async () => {
    const { user, last } = setup();
    await user.click(screen.getByRole('button', { name: 'Add scenario' }));
    await user.click(scenario(1).getByRole('button', { name: 'Add push' }));
    const body = scenario(1).getByRole('combobox', { name: 'Push 1 body' }) as HTMLSelectElement;
    const walker = builtInSkeletons['walker-v1']!;
    expect([...body.options].map((o) => o.value)).toEqual(walker.bodies.map((b) => b.name));
    expect(body.value).toBe(walker.pelvis);
    await user.selectOptions(body, 'shin_left');
    const time = scenario(1).getByRole('spinbutton', { name: 'Push 1 time (s)' });
    await user.clear(time);
    await user.type(time, '12');
    expect(time.getAttribute('aria-invalid')).toBe('true');
    expect(errorOf(time)).toMatch(/the push at 12 s comes after the episode's end \(episodeSeconds 10\)/);
    expect(last().config).toBeNull();
    await user.clear(time);
    await user.type(time, '2');
    const y = scenario(1).getByRole('spinbutton', { name: 'Push 1 impulse y (N·s)' });
    await user.clear(y);
    await user.type(y, '-10');
    expect(time.getAttribute('aria-invalid')).toBeNull();
    expect(last().config?.scenarios?.[0]?.pushes).toEqual([{ time: 2, body: 'shin_left', impulse: { x: 30, y: -10 } }]);
    expect(preview(1).dataset.pushes).toBe('1');

    await user.click(scenario(1).getByRole('checkbox', { name: 'Seeded random pushes' }));
    expect(preview(1).dataset.pushes).toBe('4');
    const to = scenario(1).getByRole('spinbutton', { name: 'To (s)' });
    await user.clear(to);
    await user.type(to, '0.5');
    expect(errorOf(scenario(1).getByRole('spinbutton', { name: 'From (s)' }))).toBe('randomPushes.from must not be after randomPushes.to');
    await user.clear(to);
    await user.type(to, '6');
    await user.selectOptions(scenario(1).getByRole('combobox', { name: 'Random push body' }), 'thigh_right');
    expect(last().config?.scenarios?.[0]?.randomPushes).toEqual({ count: 3, seed: 1, from: 1, to: 6, maxImpulse: { x: 30, y: 0 }, body: 'thigh_right' });

    await user.click(scenario(1).getByRole('button', { name: 'Remove push 1' }));
    await user.click(scenario(1).getByRole('checkbox', { name: 'Seeded random pushes' }));
    expect(last().config?.scenarios?.[0]).toEqual({ terrain: { kind: 'flat' }, pushes: [] });
  });

  it('takes up to eight scenarios and their combination, and loads a config with scenarios into the fields', async () => {
    const config = parseExperimentConfig({
      fitness: { acrossScenarios: 'worst' },
      scenarios: [{ name: 'hill', terrain: { kind: 'slope', angle: 8 } }, { terrain: { kind: 'gaps', depth: 0.5 }, pushes: [{ time: 3, body: 'torso', impulse: { x: -15 } }] }],
    });
    const { user, last } = setup(draftFromConfig(config));
    expect(last().config).toEqual(config);
    expect((scenario(1).getByRole('textbox', { name: 'Name' }) as HTMLInputElement).value).toBe('hill');
    expect((scenario(1).getByRole('spinbutton', { name: 'Angle (°)' }) as HTMLInputElement).value).toBe('8');
    expect((scenario(2).getByRole('spinbutton', { name: 'Depth (m)' }) as HTMLInputElement).value).toBe('0.5');
    expect((scenario(2).getByRole('spinbutton', { name: 'Push 1 impulse x (N·s)' }) as HTMLInputElement).value).toBe('-15');
    expect(preview(2).dataset.terrain).toBe('gaps');
    const across = screen.getByRole('combobox', { name: 'Across scenarios' }) as HTMLSelectElement;
    expect(across.value).toBe('worst');
    await user.selectOptions(across, 'mean');
    expect(last().config?.fitness.acrossScenarios).toBe('mean');

    const add = screen.getByRole('button', { name: 'Add scenario' });
    for (let i = 2; i < 8; i++) await user.click(add);
    expect(screen.getAllByRole('group', { name: /^Scenario \d$/ })).toHaveLength(8);
    expect((add as HTMLButtonElement).disabled).toBe(true);
    expect(last().config?.scenarios).toHaveLength(8);
  });
});
