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
export const ANIMATION_FORMATS = ['gltf', 'bvh'] as const;
export const EXPORT_FORMATS = ['json', 'csv'] as const;
