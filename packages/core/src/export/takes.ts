import { CYCLE_VARIANTS, type CycleVariant } from '../api/enums.js';
import type { DecodedClip } from '../clip/codec.js';
import { cycleClip, type GaitCycle } from '../gait/cycle.js';

/** The animation of one part of a clip, as a file that holds several (glTF, DragonBones) names it. */
export interface AnimationTake {
  /** The animation's name in the file (TAKE_NAMES). */
  name: string;
  variant: CycleVariant;
  /** The frames it plays, from time 0 at the clip's rate. */
  clip: DecodedClip;
}

/**
 * The animations' names in the files: `whole` (the clip as recorded, played
 * once), `cycle_root` (the gait cycle, the pelvis travelling by one stride
 * per period) and `cycle_inplace` (the cycle with the forward travel
 * removed); the cycles loop.
 */
export const TAKE_NAMES: Readonly<Record<CycleVariant, string>> = { whole: 'whole', root: 'cycle_root', inplace: 'cycle_inplace' };

/** Thrown by animationTakes when the animation asked to come first is a cycle the clip does not have. */
export class NoCycleError extends Error {
  constructor(
    readonly variant: CycleVariant,
    readonly cycle: Extract<GaitCycle, { found: false }>,
  ) {
    super(`cycle=${variant}: the motion has no gait cycle (${cycle.reason}): ${cycle.message}`);
    this.name = 'NoCycleError';
  }
}

/**
 * What a file with several animations holds: the whole clip, and, when the
 * clip has a gait cycle (findCycle's answer), its root-motion and in-place
 * variants (cycleClip). `first` (default `whole`) comes first, the others
 * follow in the order whole, root, inplace: a viewer plays the first one
 * when it opens the file. A `first` cycle that the clip lacks throws a
 * NoCycleError (the reason in its message), never a file without it.
 */
export function animationTakes(clip: DecodedClip, cycle: GaitCycle, first: CycleVariant = 'whole'): AnimationTake[] {
  if (first !== 'whole' && !cycle.found) throw new NoCycleError(first, cycle);
  const variants = cycle.found ? CYCLE_VARIANTS : (['whole'] as const);
  const ordered = [first, ...variants.filter((v) => v !== first)];
  return ordered.map((variant) => ({
    name: TAKE_NAMES[variant],
    variant,
    clip: variant === 'whole' || !cycle.found ? clip : cycleClip(clip, cycle, variant),
  }));
}
