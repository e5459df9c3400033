import { describe, expect, it } from 'vitest';
import { parseSkeletonSpec } from '../config/experiment.js';
import { builtInSkeletons, getBuiltInSkeleton } from './registry.js';
import { skeletonTemplates } from './templates.js';
import { walkerV1 } from './walker.js';

const clone = <T>(value: T): T => JSON.parse(JSON.stringify(value)) as T;

function problems(input: unknown): string {
  try {
    parseSkeletonSpec(input);
  } catch (error) {
    return (error as Error).message;
  }
  return 'valid';
}

describe('built-in skeletons', () => {
  it('walker-v1 is the paper\'s 5 limbs and 4 joints with the contract\'s body names', () => {
    const walker = getBuiltInSkeleton('walker');
    expect(walker.id).toBe('walker-v1');
    expect(walker.bodies.map((b) => b.name)).toEqual(['torso', 'thigh_left', 'shin_left', 'thigh_right', 'shin_right']);
    expect(walker.joints.map((j) => j.name)).toEqual(['hip_left', 'knee_left', 'hip_right', 'knee_right']);
    expect(walker.pelvis).toBe('torso');
  });

  it('every built-in is valid, versioned and starts above the ground', () => {
    expect(Object.keys(builtInSkeletons).sort()).toEqual(['dinosaur-v1', 'hopper-v1', 'walker-v1']);
    for (const spec of Object.values(builtInSkeletons)) {
      expect(spec.id).toMatch(/-v\d+$/);
      expect(problems(spec)).toBe('valid');
      for (const body of spec.bodies) {
        const halfHeight = body.shape === 'box' ? body.height / 2 : body.length / 2 + body.radius;
        expect(body.position.y - halfHeight).toBeGreaterThan(0);
      }
    }
    expect(getBuiltInSkeleton('dinosaur').bodies.map((b) => b.name)).toEqual(
      expect.arrayContaining(['tail', 'body', 'neck', 'head', 'thigh_left', 'shin_right']),
    );
  });

  it('the templates are valid new layouts, not built-ins, each with mirrored legs and feet', () => {
    expect(Object.keys(skeletonTemplates).sort()).toEqual(['bird-v1', 'footed_biped-v1', 'humanoid-v1', 'quadruped-v1']);
    for (const spec of Object.values(skeletonTemplates)) {
      expect(problems(spec)).toBe('valid');
      expect(builtInSkeletons[spec.id]).toBeUndefined();
      expect(spec.feet.length).toBeGreaterThanOrEqual(2);
      for (const body of spec.bodies) {
        const halfHeight = body.shape === 'box' ? body.height / 2 : body.length / 2 + body.radius;
        expect(body.position.y - halfHeight, `${spec.id} ${body.name}`).toBeGreaterThan(0);
      }
      for (const foot of spec.feet) expect(spec.bodies.some((b) => b.name === foot.replace(/left|right/, (s) => (s === 'left' ? 'right' : 'left')))).toBe(true);
    }
    // A foot is the body at the end of its leg: the footed biped's shins are not feet, so kneeling on them is a contact.
    expect(skeletonTemplates['footed_biped-v1']!.feet).toEqual(['foot_left', 'foot_right']);
  });

  it('checks a declared mirror pairing: known bodies, each in one pair', () => {
    const spec = { ...clone(walkerV1), mirror: [['thigh_left', 'femur']] };
    expect(problems(spec)).toMatch(/mirror\[0\]\[1\]: unknown body "femur"/);
    const twice = { ...clone(walkerV1), mirror: [['thigh_left', 'shin_left'], ['shin_left', 'torso']] };
    expect(problems(twice)).toMatch(/mirror\[1\]\[0\]: body "shin_left" is already in a mirrored pair/);
    expect(problems({ ...clone(walkerV1), mirror: [['torso', 'shin_left']] })).toBe('valid');
  });

  it('an unknown name lists the built-ins', () => {
    expect(() => getBuiltInSkeleton('spider')).toThrow(/unknown skeleton "spider".*walker/);
  });
});

describe('SkeletonSpec validation names the field', () => {
  it('unknown parent', () => {
    const spec = clone(walkerV1);
    spec.joints[1]!.parent = 'femur';
    expect(problems(spec)).toMatch(/joints\[1\]\.parent: unknown body "femur"/);
  });

  it('non-positive size', () => {
    const spec = clone(walkerV1) as { bodies: { width?: number }[] };
    spec.bodies[0]!.width = 0;
    expect(problems(spec)).toMatch(/bodies\[0\]\.width: width must be greater than 0/);
  });

  it('no pelvis', () => {
    const spec = clone(walkerV1) as Record<string, unknown>;
    delete spec.pelvis;
    expect(problems(spec)).toMatch(/^pelvis: /m);
    expect(problems({ ...clone(walkerV1), pelvis: 'hips' })).toMatch(/pelvis: unknown body "hips"/);
  });

  it('joint anchor outside both bodies', () => {
    const spec = clone(walkerV1);
    spec.joints[0]!.anchor = { x: 3, y: 3 };
    expect(problems(spec)).toMatch(/joints\[0\]\.anchor: anchor \(3, 3\) lies outside both "torso" and "thigh_left"/);
  });

  it('a joint cycle', () => {
    const spec = clone(walkerV1);
    // torso hangs from shin_left, which hangs (through thigh_left) from torso.
    spec.joints.push({ name: 'loop', parent: 'shin_left', child: 'torso', anchor: { x: 0, y: 0.9 }, lowerAngle: 0, upperAngle: 0, maxTorque: 1 });
    expect(problems(spec)).toMatch(/joint cycle/);
  });

  it('a body with two parents and a disconnected body', () => {
    const spec = clone(walkerV1);
    spec.joints[3]!.child = 'shin_left';
    expect(problems(spec)).toMatch(/joints\[3\]\.child: body "shin_left" already has a parent joint/);
    expect(problems(spec)).toMatch(/"shin_right" is not connected to the pelvis/);
  });

  it('unknown fields are rejected rather than ignored', () => {
    expect(problems({ ...clone(walkerV1), gravity: 3 })).toMatch(/gravity/);
  });
});
