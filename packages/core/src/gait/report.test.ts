import { describe, expect, it } from 'vitest';
import { decodeClip } from '../clip/codec.js';
import { parseExperimentConfig } from '../config/experiment.js';
import { randomGenome } from '../controller/genome.js';
import { resolveExperiment } from '../config/experiment.js';
import { runEpisode } from '../episode/episode.js';
import { createRng } from '../rng/factory.js';
import { getBuiltInSkeleton } from '../skeleton/registry.js';
import { bodyOutline } from '../skeleton/outline.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import { skeletonTemplates } from '../skeleton/templates.js';
import { bodyPlan, mirrorName } from './body-plan.js';
import { describeGait } from './report.js';
import { describeGaitInWords, naturalWalkProblems } from './verdict.js';

const walker = getBuiltInSkeleton('walker');
const FPS = 30;

/**
 * A kinematic clip: each body's world angle per frame from `angles(t)`, the
 * bodies placed by the joint tree from the pelvis, and the whole character
 * moved forward at `speed` and lowered or raised so its lowest point rests
 * `rest` metres above the ground (a body that walks, exactly on its feet).
 */
function kinematicClip(spec: SkeletonSpec, seconds: number, speed: number, angles: (t: number) => Record<string, number>, rest = 0.005) {
  const index = new Map(spec.bodies.map((b, i) => [b.name, i]));
  const frames: [number, number, number][][] = [];
  for (let f = 0; f <= seconds * FPS; f++) {
    const t = f / FPS;
    const theta = spec.bodies.map((b) => angles(t)[b.name] ?? 0);
    const pos: [number, number][] = spec.bodies.map(() => [0, 0]);
    const placed = new Set([spec.pelvis]);
    const pelvis = index.get(spec.pelvis)!;
    pos[pelvis] = [spec.bodies[pelvis]!.position.x, spec.bodies[pelvis]!.position.y];
    while (placed.size < spec.bodies.length) {
      for (const joint of spec.joints) {
        if (!placed.has(joint.parent) || placed.has(joint.child)) continue;
        const p = index.get(joint.parent)!;
        const c = index.get(joint.child)!;
        const rot = (a: number, [x, y]: [number, number]): [number, number] => [Math.cos(a) * x - Math.sin(a) * y, Math.sin(a) * x + Math.cos(a) * y];
        const inParent = rot(theta[p]!, [joint.anchor.x - spec.bodies[p]!.position.x, joint.anchor.y - spec.bodies[p]!.position.y]);
        const inChild = rot(theta[c]!, [joint.anchor.x - spec.bodies[c]!.position.x, joint.anchor.y - spec.bodies[c]!.position.y]);
        pos[c] = [pos[p]![0] + inParent[0] - inChild[0], pos[p]![1] + inParent[1] - inChild[1]];
        placed.add(joint.child);
      }
    }
    let lowest = Infinity;
    spec.bodies.forEach((body, b) => {
      for (const [px, py] of bodyOutline(body)) lowest = Math.min(lowest, pos[b]![1] + Math.sin(theta[b]!) * px + Math.cos(theta[b]!) * py);
    });
    frames.push(spec.bodies.map((_, b) => [pos[b]![0] + speed * t, pos[b]![1] - lowest + rest, theta[b]!]));
  }
  return { fps: FPS, frames };
}

/** walker-v1 walking at `hz` strides per second, the right leg `phase` of a stride behind the left; the swinging leg bends its knee. */
const walk = (hz: number, phase: number, extra: (t: number) => Record<string, number> = () => ({})) => (t: number) => {
  const leg = (offset: number) => {
    const a = 2 * Math.PI * (hz * t - offset);
    const thigh = 0.4 * Math.sin(a);
    return { thigh, shin: thigh - 0.9 * Math.max(0, Math.cos(a)) };
  };
  const l = leg(0);
  const r = leg(phase);
  return { thigh_left: l.thigh, shin_left: l.shin, thigh_right: r.thigh, shin_right: r.shin, ...extra(t) };
};

describe('bodyPlan', () => {
  it('reads leg length, standing height, mirrored pairs and the Froude speed from any skeleton', () => {
    const plan = bodyPlan(walker);
    expect(plan.legLength).toBeCloseTo(0.9, 2);
    expect(plan.standingHeight).toBeCloseTo(1.2, 2);
    expect(plan.froudeSpeed).toBeCloseTo(Math.sqrt(0.25 * 9.81 * plan.legLength), 10);
    expect(plan.bodyPairs.map(([l, r]) => [walker.bodies[l]!.name, walker.bodies[r]!.name])).toEqual([
      ['thigh_left', 'thigh_right'],
      ['shin_left', 'shin_right'],
    ]);
    expect(plan.jointPairs.map(([l, r]) => [walker.joints[l]!.name, walker.joints[r]!.name])).toEqual([
      ['hip_left', 'hip_right'],
      ['knee_left', 'knee_right'],
    ]);
    expect(plan.nonFeet.map((b) => walker.bodies[b]!.name)).toEqual(['torso', 'thigh_left', 'thigh_right']);
    expect(bodyPlan(getBuiltInSkeleton('hopper')).bodyPairs).toEqual([]);
    const quadruped = bodyPlan(skeletonTemplates['quadruped-v1']!);
    expect(quadruped.bodyPairs).toHaveLength(4);
    expect(quadruped.legLength).toBeGreaterThan(0.5);
    expect(quadruped.legLength).toBeLessThan(0.7);
  });

  it('pairs names by their side token and takes a declared mirror for the rest', () => {
    expect(mirrorName('front_thigh_left')).toBe('front_thigh_right');
    expect(mirrorName('right')).toBe('left');
    expect(mirrorName('torso')).toBeUndefined();
    expect(mirrorName('leftover')).toBeUndefined();
    const spec = structuredClone(getBuiltInSkeleton('dinosaur')) as SkeletonSpec;
    const declared = { ...spec, mirror: [['tail', 'neck']] as [string, string][] };
    expect(bodyPlan(declared).bodyPairs).toHaveLength(3);
  });
});

describe('describeGait', () => {
  it('reads a walk: speed against the Froude speed, cadence, period, alternation, no crouch and only the feet down', () => {
    const report = describeGait(kinematicClip(walker, 6, 1.3, walk(1, 0.5)), walker);
    expect(report.distance).toBeCloseTo(7.8, 1);
    expect(report.speed).toBeCloseTo(1.3, 1);
    expect(report.speedRatio).toBeCloseTo(1.3 / report.froudeSpeed, 5);
    expect(report.periodS).toBeCloseTo(1, 1);
    expect(report.cadence).toBeGreaterThan(1.6);
    expect(report.cadence).toBeLessThan(2.4);
    expect(report.phase).toBeGreaterThan(0.4);
    expect(report.phase).toBeLessThan(0.6);
    expect(report.alternation).toBeGreaterThan(0.8);
    expect(report.symmetryError).toBeLessThan(0.05);
    expect(report.nonFootContacts).toEqual([]);
    expect(report.footClearance).toBeGreaterThan(0.04);
    expect(report.dutyFactor).toBeGreaterThan(0.3);
    expect(report.tilt.spread).toBeCloseTo(0, 6);
    expect(naturalWalkProblems(report, { minSpeed: 0.5 }, false)).toEqual([]);
    expect(describeGaitInWords(report).join(' ')).toMatch(/the legs taking turns.*Only the feet touch the ground/s);
  });

  it('tells legs in step from legs taking turns', () => {
    const hop = describeGait(kinematicClip(walker, 6, 1, walk(1, 0)), walker);
    expect(hop.alternation).toBeLessThan(0.3);
    expect(naturalWalkProblems(hop, { minSpeed: 0.5 }, false)).toEqual([expect.stringMatching(/legs do not take turns/)]);
    const limp = describeGait(kinematicClip(walker, 6, 1, walk(1, 0.2)), walker);
    expect(limp.phase).toBeGreaterThan(0.1);
    expect(limp.phase).toBeLessThan(0.3);
  });

  it('sees a pitching torso, a crouch and a body other than the feet on the ground', () => {
    const pitching = describeGait(kinematicClip(walker, 6, 1.3, walk(1, 0.5, (t) => ({ torso: 0.5 * Math.sin(4 * Math.PI * t) }))), walker);
    expect(pitching.tilt.spread).toBeCloseTo(0.5 / Math.SQRT2, 1);
    expect(pitching.tilt.angularSpeed).toBeGreaterThan(3);
    expect(describeGaitInWords(pitching).join(' ')).toMatch(/The body pitches/);
    expect(naturalWalkProblems(pitching, { minSpeed: 0.5 }, false)).toEqual([expect.stringMatching(/the torso pitches ± 20° with every step/)]);
    expect(naturalWalkProblems(pitching, { minSpeed: 0.5, torso: false }, false)).toEqual([]);
    const leaning = describeGait(kinematicClip(walker, 6, 1.3, walk(1, 0.5, () => ({ torso: -0.5 }))), walker);
    expect(naturalWalkProblems(leaning, { minSpeed: 0.5 }, false)).toEqual([expect.stringMatching(/the torso leans 29° forward/)]);

    // Sunk 40 cm into the ground: the feet are 40 cm below it, the thighs and torso on it.
    const crouched = describeGait(kinematicClip(walker, 6, 1, walk(1, 0.5), -0.4), walker);
    expect(crouched.pelvisHeight.mean).toBeLessThan(0.8);
    expect(crouched.nonFootContacts.map((c) => c.body)).toEqual(expect.arrayContaining(['thigh_left', 'thigh_right']));
    expect(crouched.nonFootContactSeconds).toBeGreaterThan(1);
    const problems = naturalWalkProblems(crouched, { minSpeed: 0.5 }, false);
    expect(problems.join('; ')).toMatch(/touch the ground.*crouches/);
  });

  it('reports a fall from the terms and no rhythm for a motionless clip', () => {
    const still = describeGait(kinematicClip(walker, 4, 0, () => ({})), walker, { terms: { fell: 1, costOfTransport: 0.7 } });
    expect(still.periodS).toBeNull();
    expect(still.phase).toBeNull();
    expect(still.cadence).toBe(0);
    expect(still.fell).toBe(true);
    expect(still.costOfTransport).toBe(0.7);
    expect(naturalWalkProblems(still).join('; ')).toMatch(/falls.*covers 0\.0 m/);
  });

  it('measures heights above the ground of a clip with terrain', () => {
    const clip = kinematicClip(walker, 4, 1, walk(1, 0.5));
    const raised = { ...clip, frames: clip.frames.map((frame) => frame.map(([x, y, a]) => [x, y + 0.5, a] as [number, number, number])) };
    const ground = [{ x0: -50, y0: 0.5, x1: 2000, y1: 0.5, bottom: -1 }];
    const onTerrain = describeGait({ ...raised, world: { terrain: 'rough', ground, pushes: [] } }, walker);
    const flat = describeGait(clip, walker);
    expect(onTerrain.pelvisHeight.mean).toBeCloseTo(flat.pelvisHeight.mean, 6);
    expect(onTerrain.cadence).toBe(flat.cadence);
  });

  it('gives the same report for an episode\'s clip everywhere, and describes any skeleton', () => {
    const config = parseExperimentConfig({ episodeSeconds: 4, fitness: { terminate: false } });
    const genome = randomGenome(resolveExperiment(config).layout, createRng('seeded', 3));
    const episode = runEpisode(config, genome);
    const a = describeGait(decodeClip(episode.clip), walker, { terms: episode.terms });
    const b = describeGait(decodeClip(runEpisode(config, genome).clip), walker, { terms: episode.terms });
    expect(b).toEqual(a);
    expect(a.costOfTransport).toBe(episode.terms.costOfTransport);
    for (const spec of Object.values(skeletonTemplates)) {
      const report = describeGait(kinematicClip(spec, 3, 0.5, () => ({})), spec);
      expect(report.distance).toBeCloseTo(1.5, 5);
      expect(report.nonFootContacts).toEqual([]);
    }
  });
});
