import { describe, expect, it } from 'vitest';
import { parseExperimentConfig, resolveExperiment } from '../config/experiment.js';
import { runEpisode } from '../episode/episode.js';
import { CharacterWorld } from '../physics/world.js';
import { ServoActuator } from './actuation.js';

describe('servo actuation', () => {
  const experiment = resolveExperiment(parseExperimentConfig({}));
  const { skeleton } = experiment;

  it('maps an output to a target angle: 0 the spawn pose, +1 the upper limit, -1 the lower, clamped beyond', () => {
    const servo = new ServoActuator(skeleton, 10);
    const hip = skeleton.joints[0]!;
    expect(servo.targetOf(0, 0)).toBe(0);
    expect(servo.targetOf(0, 1)).toBe(hip.upperAngle);
    expect(servo.targetOf(0, -1)).toBe(hip.lowerAngle);
    expect(servo.targetOf(0, 0.5)).toBe(0.5 * hip.upperAngle);
    expect(servo.targetOf(0, -7)).toBe(hip.lowerAngle);
  });

  it('moves a joint smoothly to its target and holds it (no chatter), within the joint\'s torque', () => {
    const world = new CharacterWorld(skeleton);
    const servo = new ServoActuator(skeleton, 10);
    // Flex the left knee while the rest holds the spawn pose.
    const outputs = [0, -0.2, 0, 0];
    const target = servo.targetOf(1, -0.2);
    const knee: number[] = [];
    let maxEffort = 0;
    for (let s = 0; s < 60; s++) {
      servo.drive(world, outputs);
      world.step();
      maxEffort = Math.max(maxEffort, servo.effort(world));
      knee.push(world.joints[1]!.getJointAngle());
    }
    expect(Math.abs(knee.at(-1)! - target)).toBeLessThan(0.05);
    // Near-monotone approach: an explicit PD torque of useful stiffness flipped the knee by 0.2-0.4 rad every step.
    for (let s = 1; s < knee.length; s++) expect(knee[s]! - knee[s - 1]!).toBeLessThan(0.01);
    expect(maxEffort).toBeLessThanOrEqual(skeleton.joints.length + 1e-9);
  });

  it('a network of zero weights holds the spawn pose for a while; raw zero torques spend no effort', () => {
    const zero = new Float32Array(experiment.layout.genomeLength);
    const held = runEpisode({}, zero);
    expect(held.terms.timeStanding).toBeGreaterThan(0.5);
    expect(held.terms.energy).toBeGreaterThan(0);
    const limp = runEpisode({ control: { actuation: 'torque' } }, zero);
    expect(limp.terms.energy).toBe(0);
  });
});
