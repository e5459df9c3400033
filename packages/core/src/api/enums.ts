/**
 * The contract's enums as plain constants (no zod), so that a page that
 * only calls the API can name them without loading a schema.
 */

/** The gallery's orders: Wilson lower bound of the crowd's average, the optimiser's fitness, newest first, the Bradley–Terry score from pair votes. */
export const SOLUTION_SORTS = ['rating', 'fitness', 'recent', 'comparison'] as const;
export type SolutionSort = (typeof SOLUTION_SORTS)[number];

/** Where an uploaded solution comes from; `demo` is the server's own seeded set. */
export const UPLOAD_SOURCES = ['browser', 'batch', 'api'] as const;
export const SOLUTION_SOURCES = [...UPLOAD_SOURCES, 'demo'] as const;
export type SolutionSource = (typeof SOLUTION_SOURCES)[number];

export const GOLD_LABELS = ['good', 'poor'] as const;
/** The animation files a solution exports (GET /api/solutions/:id/animation.<format>, pnpm clip:export --format): skinned glTF 2.0, BVH, DragonBones JSON 5.5. */
export const ANIMATION_FORMATS = ['gltf', 'bvh', 'dragonbones'] as const;
export type AnimationFormat = (typeof ANIMATION_FORMATS)[number];
/** What an animation export carries: the whole clip, the gait's cycle with its root motion, or the cycle in place (gait/cycle.ts). */
export const CYCLE_VARIANTS = ['whole', 'root', 'inplace'] as const;
export type CycleVariant = (typeof CYCLE_VARIANTS)[number];
/** Why a clip has no gait cycle (gait/cycle.ts, NoCycleReason). */
export const NO_CYCLE_REASONS = ['too_short', 'fell', 'still', 'stands', 'aperiodic', 'seam'] as const;
export const EXPORT_FORMATS = ['json', 'csv'] as const;
