import { describe, expect, it } from 'vitest';
import { getBuiltInSkeleton } from '../skeleton/registry.js';
import { episodeClip, windowCycle } from '../test-support/export-clips.js';
import { boneGlobal, HeadlessDragonBonesFactory } from '../test-support/dragonbones-headless.js';
import { takesToDragonBones } from './dragonbones.js';
import { skeletonTree } from './hierarchy.js';
import { jointWorldPose } from './rig.js';
import { animationTakes } from './takes.js';

function exported(skeleton: string, first: 'whole' | 'root' | 'inplace' = 'whole') {
  const spec = getBuiltInSkeleton(skeleton);
  const clip = episodeClip(skeleton);
  const pelvis = spec.bodies.findIndex((b) => b.name === spec.pelvis);
  const takes = animationTakes(clip, windowCycle(clip, pelvis, Math.floor(clip.frames.length / 4), Math.floor((3 * clip.frames.length) / 4)), first);
  return { spec, takes, data: takesToDragonBones(takes, spec, { name: `crowdanim-${skeleton}` }) };
}

const PX = 100;

describe('DragonBones export', () => {
  it('is format 5.5: one armature with a bone per body in the hierarchy, a slot per body with a rectangle or polygon display, the takes as animations', () => {
    const { spec, data } = exported('dinosaur-v1');
    expect([data.version, data.compatibleVersion]).toEqual(['5.5', '5.5']);
    const [armature] = data.armature;
    expect(armature!.bone.map((b) => b.name)).toEqual(skeletonTree(spec).map((b) => b.name));
    for (const joint of spec.joints) expect(armature!.bone.find((b) => b.name === joint.child)!.parent).toBe(joint.parent);
    expect(armature!.slot.map((s) => s.name).sort()).toEqual(spec.bodies.map((b) => b.name).sort());
    for (const slot of armature!.skin[0]!.slot) {
      const body = spec.bodies.find((b) => b.name === slot.name)!;
      expect(slot.display[0]!.subType).toBe(body.shape === 'box' ? 'rectangle' : 'polygon');
    }
    expect(armature!.animation.map((a) => [a.name, a.playTimes])).toEqual([
      ['whole', 1],
      ['cycle_root', 0],
      ['cycle_inplace', 0],
    ]);
    expect(armature!.defaultActions).toEqual([{ gotoAndPlay: 'whole' }]);
    expect(exported('dinosaur-v1', 'inplace').data.armature[0]!.defaultActions).toEqual([{ gotoAndPlay: 'cycle_inplace' }]);
  });

  it('reads back in the DragonBones runtime: bone count, durations, default animation, and the bones\' poses against the clip at several frames', () => {
    const { spec, takes, data } = exported('walker-v1', 'root');
    const factory = new HeadlessDragonBonesFactory();
    const parsed = factory.parseDragonBonesData(JSON.parse(JSON.stringify(data)));
    expect(parsed).not.toBeNull();
    const armatureData = parsed!.getArmature(spec.id)!;
    expect(armatureData.sortedBones).toHaveLength(spec.bodies.length);
    expect(armatureData.animationNames).toEqual(['cycle_root', 'whole', 'cycle_inplace']);
    expect(armatureData.defaultAnimation!.name).toBe('cycle_root');
    const armature = factory.buildArmature(spec.id, `crowdanim-walker-v1`)!;
    expect(armature.getBones().map((b) => b.name)).toEqual(skeletonTree(spec).map((b) => b.name));
    expect(armature.getSlots()).toHaveLength(spec.bodies.length);

    const tree = skeletonTree(spec);
    for (const take of takes) {
      const last = take.clip.frames.length - 1;
      expect(armatureData.getAnimation(take.name)!.duration).toBeCloseTo(last / take.clip.fps, 9);
      for (const frame of [0, Math.floor(last / 3), Math.floor((2 * last) / 3), last]) {
        armature.animation.gotoAndStopByFrame(take.name, frame);
        armature.advanceTime(0);
        tree.forEach((body) => {
          const expected = jointWorldPose(take.clip, frame, body);
          const pose = boneGlobal(armature.getBone(body.name)!);
          const where = `${take.name}: ${body.name} at frame ${frame}`;
          expect(pose.x, where).toBeCloseTo(expected.x * PX, 1);
          expect(pose.y, where).toBeCloseTo(-expected.y * PX, 1);
          expect(Math.cos(pose.rotation + expected.angle), where).toBeCloseTo(1, 6);
        });
      }
    }
  });

  it('refuses takes of another skeleton', () => {
    const { takes } = exported('hopper-v1');
    expect(() => takesToDragonBones(takes, getBuiltInSkeleton('walker-v1'))).toThrow(/are not skeleton walker-v1's/);
  });
});
