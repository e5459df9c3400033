import { decodeClip, parseExperimentConfig, skeletonSpecOf } from '@crowdanim/core/sim';
import { clipToBvh, clipToGltf } from '@crowdanim/core/export';
import { badRequest } from '../errors.js';
import type { SolutionService } from './solutions.js';

export const ANIMATION_FORMATS = ['gltf', 'bvh'] as const;
export type AnimationFormat = (typeof ANIMATION_FORMATS)[number];

const CONTENT_TYPES: Record<AnimationFormat, string> = { gltf: 'model/gltf+json', bvh: 'text/plain; charset=utf-8' };

/** A solution's stored clip as an animation file: glTF 2.0 or BVH (core/src/export). */
export class AnimationExportService {
  constructor(private readonly solutions: SolutionService) {}

  /** Checks the format first (400 naming the formats), then the solution (404). */
  async export(id: number, format: string): Promise<{ body: string; contentType: string; filename: string }> {
    if (!(ANIMATION_FORMATS as readonly string[]).includes(format)) {
      throw badRequest(`format: "${format}" is not an animation format; use one of ${ANIMATION_FORMATS.map((f) => `animation.${f}`).join(', ')}`);
    }
    const detail = await this.solutions.get(id);
    const clip = decodeClip(new Uint8Array(await this.solutions.clip(id)));
    const spec = skeletonSpecOf(parseExperimentConfig(detail.config));
    const chosen = format as AnimationFormat;
    const body = chosen === 'gltf' ? JSON.stringify(await clipToGltf(clip, spec, { name: `crowdanim solution ${id}` })) : clipToBvh(clip, spec);
    return { body, contentType: CONTENT_TYPES[chosen], filename: `crowdanim-${id}.${chosen}` };
  }
}
