import { FITNESS_TERM_IDS, parseExperimentConfig, PHYSICS, type FitnessTerms } from '@crowdanim/core/schema';
import { describe, expect, it } from 'vitest';
import { bestEpisodeFacts, bestSummary, scenarioLines, type BestEpisodeFacts } from './best-summary';

const walk = (facts: Partial<BestEpisodeFacts>): BestEpisodeFacts => ({
  preset: 'walk',
  distance: 0,
  timeStanding: 10,
  jumpHeight: 0,
  seconds: 10,
  terminated: false,
  ...facts,
});

function terms(values: Partial<FitnessTerms>): FitnessTerms {
  return { ...(Object.fromEntries(FITNESS_TERM_IDS.map((t) => [t, 0])) as FitnessTerms), ...values };
}

describe('bestSummary', () => {
  it('says how far a walker went without falling, in one decimal', () => {
    expect(bestSummary(walk({ distance: 12.44 }))).toBe('Walked 12.4 m in 10 s without falling.');
    expect(bestSummary(walk({ distance: 0.96, seconds: 2.5, timeStanding: 2.5 }))).toBe('Walked 1.0 m in 2.5 s without falling.');
    expect(bestSummary(walk({ distance: -1.23 }))).toBe('Walked 1.2 m backwards in 10 s without falling.');
    // A step back too small to show is no "backwards".
    expect(bestSummary(walk({ distance: -0.04 }))).toBe('Walked 0.0 m in 10 s without falling.');
  });

  it('says when it fell and where', () => {
    expect(bestSummary(walk({ distance: 1.43, seconds: 2.3, timeStanding: 2.28, terminated: true }))).toBe('Fell after 2.3 s, 1.4 m from the start.');
    expect(bestSummary(walk({ distance: -0.6, seconds: 0.9, timeStanding: 0.88, terminated: true }))).toBe('Fell after 0.9 s, 0.6 m behind the start.');
    expect(bestSummary(walk({ seconds: 1 / 60, timeStanding: 0, terminated: true }))).toBe('Fell after 0.02 s, 0.0 m from the start.');
    expect(bestSummary(walk({ distance: 1.43, seconds: 2.3, terminated: true }))).not.toMatch(/Walked/);
  });

  it('says how long it was down when the episode ran on after a fall (no termination)', () => {
    expect(bestSummary(walk({ distance: 3.21, timeStanding: 6 }))).toBe('Moved 3.2 m in 10 s, but was down for 4 s of it.');
    expect(bestSummary(walk({ preset: 'stand', distance: 0.3, timeStanding: 6.5 }))).toBe('Was up for 6.5 s of the 10 s and moved 0.3 m.');
  });

  it('leads with staying up for the stand and jump presets', () => {
    expect(bestSummary(walk({ preset: 'stand', distance: 0.31 }))).toBe('Stayed up for the whole 10 s. Walked 0.3 m.');
    expect(bestSummary(walk({ preset: 'jump', jumpHeight: 0.423, distance: 0.1 }))).toBe('Jumped 0.42 m high and stayed up for the whole 10 s. Walked 0.1 m.');
    expect(bestSummary(walk({ preset: 'jump', jumpHeight: 0.2, distance: 0.5, seconds: 1.5, terminated: true }))).toBe(
      'Jumped 0.20 m high, then fell after 1.5 s, 0.5 m from the start.',
    );
    expect(bestSummary(walk({ preset: 'stand', seconds: 4, timeStanding: 3.98, terminated: true }))).toBe('Fell after 4 s, 0.0 m from the start.');
  });

  it('leads with the distance for steady-walk, as for walk', () => {
    expect(bestSummary(walk({ preset: 'steady-walk', distance: 3.14 }))).toBe('Walked 3.1 m in 10 s without falling.');
    expect(bestSummary(walk({ preset: 'steady-walk', distance: 1.43, seconds: 2.3, timeStanding: 2.28, terminated: true }))).toBe('Fell after 2.3 s, 1.4 m from the start.');
  });

  it('does not make up figures from invalid ones', () => {
    expect(bestSummary(walk({ distance: Number.NaN }))).toBe('The best’s episode gave no valid figures.');
  });
});

describe('bestEpisodeFacts', () => {
  const config = parseExperimentConfig({ episodeSeconds: 10 });
  const step = PHYSICS.timeStep;

  it("takes the run worker's outcome when it has one", () => {
    const facts = bestEpisodeFacts({ terms: terms({ distance: 2, timeStanding: 3 }) }, { genome: 'g', seconds: 3 + step, terminated: true }, config);
    expect(facts).toEqual({ preset: config.fitness.preset, distance: 2, timeStanding: 3, jumpHeight: 0, seconds: 3 + step, terminated: true });
    const walkConfig = parseExperimentConfig({ episodeSeconds: 10, fitness: { preset: 'walk' } });
    expect(bestEpisodeFacts({ terms: terms({ distance: 2 }) }, { genome: 'g', seconds: 10, terminated: false }, walkConfig).preset).toBe('walk');
  });

  it('infers the outcome from the terms without one: up the whole episode, or fallen on the step after the last one up', () => {
    const whole = 600 * step;
    expect(bestEpisodeFacts({ terms: terms({ distance: 4, timeStanding: whole }) }, null, config)).toMatchObject({ seconds: whole, terminated: false });
    expect(bestEpisodeFacts({ terms: terms({ distance: 1, timeStanding: 120 * step }) }, null, config)).toMatchObject({ seconds: 121 * step, terminated: true });
    // Without termination the episode always runs its whole length.
    const noTermination = parseExperimentConfig({ episodeSeconds: 10, fitness: { terminate: false } });
    expect(bestEpisodeFacts({ terms: terms({ timeStanding: 2 }) }, null, noTermination)).toMatchObject({ seconds: whole, terminated: false });
  });
});

describe('scenarioLines', () => {
  const config = parseExperimentConfig({
    scenarios: [{ terrain: { kind: 'stairs' } }, { name: 'shoved', pushes: [{ time: 2, body: 'torso', impulse: { x: 30 } }] }, { terrain: { kind: 'slope', angle: -3 } }],
  });
  const results = {
    genome: 'g',
    scenarios: [
      { fitness: 1.23456, terms: terms({ distance: 3.21 }), steps: 600, terminated: false },
      { fitness: 0.5, terms: terms({ distance: 1.04 }), steps: 252, terminated: true },
      { fitness: -0.25, terms: terms({ distance: -0.3 }), steps: 600, terminated: false },
    ],
  };

  it("says the best's fitness and distance in each scenario, by core's label", () => {
    expect(scenarioLines(config, { genome: 'g' }, results)).toEqual(['stairs up: fitness 1.235, 3.2 m', 'shoved: fitness 0.500, 1.0 m, fell after 4.2 s', 'slope -3°: fitness -0.250, -0.3 m']);
  });

  it('says nothing without scenarios, or for results of another genome than the best', () => {
    expect(scenarioLines(parseExperimentConfig({}), { genome: 'g' }, results)).toBeNull();
    expect(scenarioLines(config, { genome: 'h' }, results)).toBeNull();
    expect(scenarioLines(config, null, results)).toBeNull();
    expect(scenarioLines(config, { genome: 'g' }, null)).toBeNull();
  });
});
