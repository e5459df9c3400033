import { formatIssues, skeletonSpecSchema, type SkeletonSpec, type SkeletonSpecInput } from './spec.js';
import { birdV1 } from './templates/bird.js';
import { footedBipedV1 } from './templates/footed-biped.js';
import { humanoidV1 } from './templates/humanoid.js';
import { quadrupedV1 } from './templates/quadruped.js';

/**
 * Skeletons with layouts the built-ins do not have, as starting points for a
 * character of one's own (the skeleton editor's templates) and as the test
 * of "any skeleton": nothing in the fitness, the gait report or the search
 * was tuned for them. A config uses one as a whole SkeletonSpec
 * (`skeleton: skeletonTemplates['quadruped-v1']`); they are not built-ins,
 * so they are not resolved by name.
 */
export const skeletonTemplates: Readonly<Record<string, SkeletonSpec>> = Object.freeze(
  Object.fromEntries(
    [quadrupedV1, footedBipedV1, birdV1, humanoidV1].map((input: SkeletonSpecInput) => {
      const parsed = skeletonSpecSchema.safeParse(input);
      if (!parsed.success) throw new Error(`skeleton template ${input.id} is invalid:\n${formatIssues(parsed.error)}`);
      return [input.id, Object.freeze(parsed.data) as SkeletonSpec];
    }),
  ),
);
