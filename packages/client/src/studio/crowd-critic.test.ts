import { describe, expect, it } from 'vitest';
import { criticModel } from '../../test/fixtures';
import { ageInWords, criticIdOf, sameCritic, withCrowdCritic, withoutCritic } from './crowd-critic';
import { defaultDraft, evaluateDraft } from './form-model';

describe('crowd critic helpers', () => {
  it('says how long ago in words', () => {
    const now = Date.parse('2026-12-20T12:00:00Z');
    const ago = (ms: number) => ageInWords(new Date(now - ms).toISOString(), now);
    expect(ago(3_000)).toBe('just now');
    expect(ago(-5_000)).toBe('just now');
    expect(ago(42_000)).toBe('42 seconds ago');
    expect(ago(60_000)).toBe('1 minute ago');
    expect(ago(4 * 60_000 + 59_000)).toBe('4 minutes ago');
    expect(ago(2 * 3_600_000)).toBe('2 hours ago');
    expect(ago(3 * 86_400_000)).toBe('3 days ago');
    expect(ageInWords('not a date', now)).toBe('at an unknown time');
  });

  it('compares critics by id and content, whatever the order of their keys', () => {
    const model = criticModel('critic-7');
    const reordered = Object.fromEntries(Object.entries(model).reverse());
    expect(sameCritic(reordered, model)).toBe(true);
    expect(sameCritic({ ...model, id: 'critic-8' }, model)).toBe(false);
    expect(sameCritic({ ...model, mean: model.mean.map((m, i) => (i === 0 ? m + 1 : m)) }, model)).toBe(false);
    expect(sameCritic(undefined, model)).toBe(false);
    expect(sameCritic({ id: 'critic-7' }, model)).toBe(false);
    expect(criticIdOf(model)).toBe('critic-7');
    expect(criticIdOf('critic-7')).toBeUndefined();
  });

  it('puts the critic and the weight into the draft and takes both out', () => {
    const model = criticModel();
    const on = withCrowdCritic(defaultDraft(), model, '0.5');
    const config = evaluateDraft(on).config!;
    expect(config.fitness.critic).toEqual(model);
    expect(config.fitness.weights.naturalness).toBe(0.5);
    const off = evaluateDraft(withoutCritic(on)).config!;
    expect(off).toEqual(evaluateDraft(defaultDraft()).config);
  });
});
