import { dinosaurV1 } from '@crowdanim/core-src/skeleton/dinosaur.js';
import { hopperV1 } from '@crowdanim/core-src/skeleton/hopper.js';
import { walkerV1 } from '@crowdanim/core-src/skeleton/walker.js';

/**
 * What a player needs of a skeleton to draw a clip: each body's shape and
 * spawn angle, the pelvis the camera follows, the height below which the
 * pelvis counts as fallen. Both core's parsed SkeletonSpec and its raw
 * built-in inputs have this shape.
 *
 * The built-ins come from core's source files rather than
 * `@crowdanim/core/schema`: that entry validates them with zod when it loads
 * (about 25 kB gzipped), which the rating route must not carry. The raw
 * inputs are the same data before validation (core's own tests check them);
 * the only default the players read is a body's angle (0).
 */
export interface SkeletonLook {
  id: string;
  /** What the character is called (the gallery and players name it so); optional in a SkeletonSpec. */
  description?: string | undefined;
  pelvis: string;
  pelvisMinHeight: number;
  bodies: readonly SkeletonLookBody[];
}

export type SkeletonLookBody =
  | { name: string; shape: 'box'; width: number; height: number; angle?: number | undefined }
  | { name: string; shape: 'capsule'; radius: number; length: number; angle?: number | undefined };

const BUILT_IN: readonly SkeletonLook[] = [walkerV1, hopperV1, dinosaurV1];

export const builtInLooks: ReadonlyMap<string, SkeletonLook> = new Map(BUILT_IN.map((s) => [s.id, s]));

/** A built-in by id ("walker-v1") or short name ("walker": the newest version). */
export function builtInLook(nameOrId: string): SkeletonLook | undefined {
  const exact = builtInLooks.get(nameOrId);
  if (exact) return exact;
  const versions = BUILT_IN.filter((s) => s.id.replace(/-v\d+$/, '') === nameOrId);
  return versions.sort((a, b) => version(b.id) - version(a.id))[0];
}

const version = (id: string): number => Number(/-v(\d+)$/.exec(id)?.[1] ?? 0);
