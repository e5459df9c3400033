import { dinosaurV1 } from './dinosaur.js';
import { hopperV1 } from './hopper.js';
import { formatIssues, skeletonSpecSchema, type SkeletonSpec, type SkeletonSpecInput } from './spec.js';
import { walkerV1 } from './walker.js';

function parseBuiltIn(input: SkeletonSpecInput): SkeletonSpec {
  const parsed = skeletonSpecSchema.safeParse(input);
  if (!parsed.success) throw new Error(`built-in skeleton ${input.id} is invalid:\n${formatIssues(parsed.error)}`);
  return Object.freeze(parsed.data) as SkeletonSpec;
}

/** The built-in skeletons by versioned id. */
export const builtInSkeletons: Readonly<Record<string, SkeletonSpec>> = Object.freeze(
  Object.fromEntries([walkerV1, hopperV1, dinosaurV1].map((s) => [s.id, parseBuiltIn(s)])),
);

/** Short names ("walker") resolve to the newest version of a built-in. */
export const skeletonAliases: Readonly<Record<string, string>> = Object.freeze({
  walker: 'walker-v1',
  hopper: 'hopper-v1',
  dinosaur: 'dinosaur-v1',
});

export function resolveSkeletonId(nameOrId: string): string | undefined {
  if (nameOrId in builtInSkeletons) return nameOrId;
  return skeletonAliases[nameOrId];
}

export function getBuiltInSkeleton(nameOrId: string): SkeletonSpec {
  const id = resolveSkeletonId(nameOrId);
  const spec = id === undefined ? undefined : builtInSkeletons[id];
  if (!spec) {
    throw new Error(
      `unknown skeleton "${nameOrId}" (built-in: ${[...Object.keys(skeletonAliases), ...Object.keys(builtInSkeletons)].join(', ')})`,
    );
  }
  return spec;
}
