import { describe, expect, it } from 'vitest';
import { choiceWord, pairKeyChoice, pairLayout } from './pair';

describe('pairLayout', () => {
  it('names the sides by where they are: left and right side by side, top and bottom stacked', () => {
    expect([pairLayout(false).left, pairLayout(false).right]).toEqual(['Left', 'Right']);
    expect([pairLayout(true).left, pairLayout(true).right]).toEqual(['Top', 'Bottom']);
    expect(choiceWord('left', pairLayout(true))).toBe('Top');
    expect(choiceWord('right', pairLayout(false))).toBe('Right');
    expect(choiceWord('tie', pairLayout(true))).toBe("Can't tell");
  });
});

describe('pairKeyChoice', () => {
  const wide = pairLayout(false);
  const stacked = pairLayout(true);

  it('side by side: ← and L pick the left clip, → and R the right, C can not tell (either case)', () => {
    expect(['ArrowLeft', 'l', 'L', 'ArrowRight', 'r', 'R', 'c', 'C'].map((k) => pairKeyChoice(k, wide))).toEqual(['left', 'left', 'left', 'right', 'right', 'right', 'tie', 'tie']);
  });

  it('stacked: ↑ and T pick the top clip (the API\'s left), ↓ and B the bottom one', () => {
    expect(['ArrowUp', 't', 'ArrowDown', 'b', 'c'].map((k) => pairKeyChoice(k, stacked))).toEqual(['left', 'left', 'right', 'right', 'tie']);
    // The other layout's keys do not answer: a key means what its button says.
    expect(['ArrowLeft', 'L', 'ArrowRight', 'R'].map((k) => pairKeyChoice(k, stacked))).toEqual([null, null, null, null]);
    expect(['ArrowUp', 'T', 'ArrowDown', 'B'].map((k) => pairKeyChoice(k, wide))).toEqual([null, null, null, null]);
  });

  it('leaves the single task\'s keys and everything else alone', () => {
    expect(['y', 'n', 'g', 'u', 'Enter', ' ', 'Shift'].map((k) => pairKeyChoice(k, wide))).toEqual([null, null, null, null, null, null, null]);
  });
});
