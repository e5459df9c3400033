import { describe, expect, it } from 'vitest';
import { formatDateTime, plural, pluralWord } from './plural';

describe('plural', () => {
  it('uses the singular for exactly one and the plural otherwise', () => {
    expect(plural(1, 'vote')).toBe('1 vote');
    expect(plural(0, 'vote')).toBe('0 votes');
    expect(plural(2, 'vote')).toBe('2 votes');
    expect(plural(1.5, 'second')).toBe('1.5 seconds');
  });

  it('groups thousands and takes an irregular plural', () => {
    expect(plural(1204, 'vote')).toBe('1,204 votes');
    expect(plural(3, 'person', 'people')).toBe('3 people');
    expect(plural(1, 'person', 'people')).toBe('1 person');
  });

  it('gives the bare word for verbs and nouns whose number is said elsewhere', () => {
    expect(pluralWord(1, 'needs', 'need')).toBe('needs');
    expect(pluralWord(4, 'needs', 'need')).toBe('need');
  });
});

describe('formatDateTime', () => {
  it('writes a UTC time the same way whatever the machine', () => {
    expect(formatDateTime('2026-12-17T09:05:00.000Z')).toBe('17 Dec 2026, 09:05 UTC');
    expect(formatDateTime('2026-01-02T23:59:59Z')).toBe('2 Jan 2026, 23:59 UTC');
  });

  it('says so for a string that is not a date', () => {
    expect(formatDateTime('yesterday-ish')).toBe('unknown date');
  });
});
