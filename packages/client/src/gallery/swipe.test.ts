import { describe, expect, it } from 'vitest';
import { swipeDistance, swipeProgress, swipeVerdict } from './swipe';

const at = (x: number, y: number, t: number) => ({ x, y, t });

describe('swipeVerdict', () => {
  it('a slow drag far enough to the right is Yes, to the left No', () => {
    expect(swipeVerdict(at(100, 300, 0), at(230, 310, 1000), 390)).toBe('yes');
    expect(swipeVerdict(at(300, 300, 0), at(170, 290, 1000), 390)).toBe('no');
  });

  it('a short slow drag casts nothing', () => {
    expect(swipeVerdict(at(100, 300, 0), at(160, 300, 1000), 390)).toBeNull();
  });

  it('a quick flick counts even when short', () => {
    expect(swipeVerdict(at(100, 300, 0), at(150, 302, 50), 390)).toBe('yes');
    expect(swipeVerdict(at(100, 300, 0), at(70, 300, 20), 390)).toBeNull();
  });

  it('a mostly vertical drag is a scroll, not a vote', () => {
    expect(swipeVerdict(at(100, 300, 0), at(230, 400, 300), 390)).toBeNull();
    expect(swipeVerdict(at(100, 300, 0), at(250, 390, 300), 390)).toBe('yes');
  });

  it('the distance needed follows the stage width, between the flick minimum and 120 px', () => {
    expect(swipeDistance(390)).toBe(120);
    expect(swipeDistance(300)).toBe(100);
    expect(swipeDistance(60)).toBe(40);
    expect(swipeVerdict(at(0, 0, 0), at(101, 0, 2000), 300)).toBe('yes');
    expect(swipeVerdict(at(0, 0, 0), at(99, 0, 2000), 300)).toBeNull();
  });
});

describe('swipeProgress', () => {
  it('grows with the sideways distance and stops at ±1', () => {
    expect(swipeProgress(at(0, 0, 0), at(60, 0, 10), 390)).toBeCloseTo(0.5);
    expect(swipeProgress(at(0, 0, 0), at(-300, 0, 10), 390)).toBe(-1);
  });

  it('is 0 while the drag is a scroll', () => {
    expect(swipeProgress(at(0, 0, 0), at(30, 80, 10), 390)).toBe(0);
  });
});

describe('the y axis (a pair stacked on a phone)', () => {
  it('a drag down is toward the bottom clip (yes, +y), up toward the top one; sideways drags cast nothing', () => {
    expect(swipeVerdict(at(200, 100, 0), at(205, 230, 1000), 450, 'y')).toBe('yes');
    expect(swipeVerdict(at(200, 400, 0), at(195, 270, 1000), 450, 'y')).toBe('no');
    expect(swipeVerdict(at(100, 300, 0), at(300, 310, 1000), 450, 'y')).toBeNull();
    // The distance follows the stage's height there: 60 px of a 150 px tall stage (50 px needed) counts, slowly.
    expect(swipeVerdict(at(0, 0, 0), at(0, 60, 2000), 150, 'y')).toBe('yes');
    expect(swipeVerdict(at(0, 0, 0), at(0, 45, 2000), 150, 'y')).toBeNull();
    expect(swipeProgress(at(0, 0, 0), at(2, -60, 10), 450, 'y')).toBeCloseTo(-0.5);
    expect(swipeProgress(at(0, 0, 0), at(60, 2, 10), 450, 'y')).toBe(0);
  });
});
