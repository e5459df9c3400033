import { parseExperimentConfig } from '@crowdanim/core/schema';
import { describe, expect, it } from 'vitest';
import { compatible } from './crowd';

describe('compatible', () => {
  const config = parseExperimentConfig({});

  it('takes a solution of the same skeleton, observation, network and actuation, whatever its run settings', () => {
    expect(compatible(config, { population: 8, seed: 7, control: { servoGain: 20, clockHz: 1 } })).toBe(true);
  });

  it('refuses a genome whose outputs mean something else (torque against servo), though its length is the same', () => {
    expect(compatible(config, { control: { actuation: 'torque' } })).toBe(false);
    // The paper's setting is another network, observation and actuation altogether.
    expect(compatible(config, { version: 1 })).toBe(false);
    expect(compatible(parseExperimentConfig({ version: 1 }), { version: 1, population: 8 })).toBe(true);
  });

  it('refuses another skeleton, observation or layout, and a config that is not one', () => {
    expect(compatible(config, { skeleton: 'hopper' })).toBe(false);
    expect(compatible(config, { observation: 'extended' })).toBe(false);
    expect(compatible(config, { network: { hidden: [4] } })).toBe(false);
    expect(compatible(config, { population: 1 })).toBe(false);
  });
});
