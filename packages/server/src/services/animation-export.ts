import { cycleClip, decodeClip, findCycle, parseExperimentConfig, skeletonSpecOf, type CycleVariant, type DecodedClip, type GaitCycle } from '@crowdanim/core/sim';
import { clipToBvh, clipToGltf } from '@crowdanim/core/export';
import { badRequest, unprocessable } from '../errors.js';
import type { SolutionService } from './solutions.js';

export const ANIMATION_FORMATS = ['gltf', 'bvh'] as const;
export type AnimationFormat = (typeof ANIMATION_FORMATS)[number];

const CONTENT_TYPES: Record<AnimationFormat, string> = { gltf: 'model/gltf+json', bvh: 'text/plain; charset=utf-8' };

/**
 * The part of a clip an export carries (`?cycle=`, `--cycle`): the whole
 * clip, or its gait cycle (core's findCycle) with root motion or in place.
 * A cycle that is not there is 422 `no_cycle` with the reason, never a bad
 * loop. The episode's own `fell` term decides a fall.
 */
export function clipPart(clip: DecodedClip, config: unknown, terms: Readonly<Record<string, number>>, variant: CycleVariant): DecodedClip {
  if (variant === 'whole') return clip;
  const cycle = findCycle(clip, skeletonSpecOf(parseExperimentConfig(config)), { fell: (terms.fell ?? 0) > 0 });
  if (!cycle.found) throw unprocessable('no_cycle', `cycle=${variant}: the motion has no gait cycle (${cycle.reason}): ${cycle.message}`);
  return cycleClip(clip, cycle, variant);
}

/** A solution's stored clip as an animation file: glTF 2.0 or BVH (core/src/export), whole or its cycle. */
export class AnimationExportService {
  constructor(private readonly solutions: SolutionService) {}

  /** Checks the format first (400 naming the formats), then the solution (404), then the cycle (422 no_cycle). */
  async export(id: number, format: string, variant: CycleVariant = 'whole'): Promise<{ body: string; contentType: string; filename: string }> {
    if (!(ANIMATION_FORMATS as readonly string[]).includes(format)) {
      throw badRequest(`format: "${format}" is not an animation format; use one of ${ANIMATION_FORMATS.map((f) => `animation.${f}`).join(', ')}`);
    }
    const detail = await this.solutions.get(id);
    const whole = decodeClip(new Uint8Array(await this.solutions.clip(id)));
    const spec = skeletonSpecOf(parseExperimentConfig(detail.config));
    const clip = clipPart(whole, detail.config, detail.terms, variant);
    const chosen = format as AnimationFormat;
    const name = variant === 'whole' ? `crowdanim solution ${id}` : `crowdanim solution ${id} cycle (${variant})`;
    const body = chosen === 'gltf' ? JSON.stringify(await clipToGltf(clip, spec, { name })) : clipToBvh(clip, spec);
    const suffix = variant === 'whole' ? '' : `-cycle-${variant}`;
    return { body, contentType: CONTENT_TYPES[chosen], filename: `crowdanim-${id}${suffix}.${chosen}` };
  }

  /** The gait cycle of a solution's stored clip (GET /api/solutions/:id/cycle). */
  async cycle(id: number): Promise<GaitCycle & { solutionId: number }> {
    const detail = await this.solutions.get(id);
    const clip = decodeClip(new Uint8Array(await this.solutions.clip(id)));
    const cycle = findCycle(clip, skeletonSpecOf(parseExperimentConfig(detail.config)), { fell: (detail.terms.fell ?? 0) > 0 });
    return { solutionId: id, ...cycle };
  }
}
