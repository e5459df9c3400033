import { ANIMATION_FORMATS, type AnimationFormat } from '@crowdanim/core/api';
import { animationTakes, clipToBvh, NoCycleError, TAKE_NAMES, takesToDragonBones, takesToGltf, type AnimationTake } from '@crowdanim/core/export';
import { cycleClip, decodeClip, findCycle, parseExperimentConfig, skeletonSpecOf, type CycleVariant, type DecodedClip, type GaitCycle, type SkeletonSpec } from '@crowdanim/core/sim';
import { badRequest, unprocessable } from '../errors.js';
import type { SolutionService } from './solutions.js';

export { ANIMATION_FORMATS, type AnimationFormat };

const CONTENT_TYPES: Record<AnimationFormat, string> = { gltf: 'model/gltf+json', bvh: 'text/plain; charset=utf-8', dragonbones: 'application/json; charset=utf-8' };

/** An animation file: its text, its media type, the name it is saved under, and whether a browser saves it (DragonBones) or may show it. */
export interface AnimationFile {
  body: string;
  contentType: string;
  filename: string;
  disposition: 'inline' | 'attachment';
  /** The animations it holds, in its order (BVH: the one part), and the first one's frame count. */
  animations: string[];
  frames: number;
}

/** A motion's gait cycle (core's findCycle); the episode's own `fell` term decides a fall. */
export function gaitCycleOf(clip: DecodedClip, spec: SkeletonSpec, terms: Readonly<Record<string, number>>): GaitCycle {
  return findCycle(clip, spec, { fell: (terms.fell ?? 0) > 0 });
}

/**
 * The part of a clip a single-animation export carries (BVH, `--format
 * json`; `?cycle=`, `--cycle`): the whole clip, or its gait cycle with root
 * motion or in place. A cycle that is not there is 422 `no_cycle` with the
 * reason, never a bad loop.
 */
export function clipPart(clip: DecodedClip, config: unknown, terms: Readonly<Record<string, number>>, variant: CycleVariant): DecodedClip {
  if (variant === 'whole') return clip;
  const cycle = gaitCycleOf(clip, skeletonSpecOf(parseExperimentConfig(config)), terms);
  if (!cycle.found) throw unprocessable('no_cycle', `cycle=${variant}: the motion has no gait cycle (${cycle.reason}): ${cycle.message}`);
  return cycleClip(clip, cycle, variant);
}

/** What a file with several animations holds (glTF, DragonBones): core's animationTakes, the one `first` names first; 422 `no_cycle` when that is a cycle the motion lacks. */
export function clipTakes(clip: DecodedClip, spec: SkeletonSpec, terms: Readonly<Record<string, number>>, first: CycleVariant): AnimationTake[] {
  try {
    return animationTakes(clip, gaitCycleOf(clip, spec, terms), first);
  } catch (error) {
    if (error instanceof NoCycleError) throw unprocessable('no_cycle', error.message);
    throw error;
  }
}

/**
 * A motion as an animation file (core/src/export): skinned glTF and
 * DragonBones hold the whole clip and its cycles, `variant` first; BVH holds
 * the part `variant` names. `name` names the scene (glTF) or the data
 * (DragonBones). Shared by the route and pnpm clip:export.
 */
export async function animationFile(
  format: AnimationFormat,
  clip: DecodedClip,
  spec: SkeletonSpec,
  source: { config: unknown; terms: Readonly<Record<string, number>>; name: string; filename: string },
  variant: CycleVariant,
): Promise<AnimationFile> {
  const suffix = variant === 'whole' ? '' : `-cycle-${variant}`;
  if (format === 'bvh') {
    const part = clipPart(clip, source.config, source.terms, variant);
    const body = clipToBvh(part, spec);
    return { body, contentType: CONTENT_TYPES.bvh, filename: `${source.filename}${suffix}.bvh`, disposition: 'inline', animations: [TAKE_NAMES[variant]], frames: part.frames.length };
  }
  const takes = clipTakes(clip, spec, source.terms, variant);
  const held = { animations: takes.map((t) => t.name), frames: takes[0]!.clip.frames.length };
  if (format === 'gltf') {
    const body = JSON.stringify(await takesToGltf(takes, spec, { name: source.name }));
    return { body, contentType: CONTENT_TYPES.gltf, filename: `${source.filename}${suffix}.gltf`, disposition: 'inline', ...held };
  }
  const body = JSON.stringify(takesToDragonBones(takes, spec, { name: source.filename }));
  return { body, contentType: CONTENT_TYPES.dragonbones, filename: `${source.filename}${suffix}_ske.json`, disposition: 'attachment', ...held };
}

/** A solution's stored clip as an animation file (animationFile), whole or its cycle. */
export class AnimationExportService {
  constructor(private readonly solutions: SolutionService) {}

  /** Checks the format first (400 naming the formats), then the solution (404), then the cycle (422 no_cycle). */
  async export(id: number, format: string, variant: CycleVariant = 'whole'): Promise<AnimationFile> {
    const chosen = ANIMATION_FORMATS.find((f) => f === format);
    if (chosen === undefined) {
      throw badRequest(`format: "${format}" is not an animation format; use one of ${ANIMATION_FORMATS.map((f) => `animation.${f}`).join(', ')}`);
    }
    const detail = await this.solutions.get(id);
    const clip = decodeClip(new Uint8Array(await this.solutions.clip(id)));
    const spec = skeletonSpecOf(parseExperimentConfig(detail.config));
    return animationFile(chosen, clip, spec, { config: detail.config, terms: detail.terms, name: `${detail.character} (crowdanim solution ${id})`, filename: `crowdanim-${id}` }, variant);
  }

  /** The gait cycle of a solution's stored clip (GET /api/solutions/:id/cycle). */
  async cycle(id: number): Promise<GaitCycle & { solutionId: number }> {
    const detail = await this.solutions.get(id);
    const clip = decodeClip(new Uint8Array(await this.solutions.clip(id)));
    return { solutionId: id, ...gaitCycleOf(clip, skeletonSpecOf(parseExperimentConfig(detail.config)), detail.terms) };
  }
}
