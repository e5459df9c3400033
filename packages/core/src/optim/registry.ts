/**
 * The optimisers a configuration can name, by id. Plug-ins add theirs with
 * registerOptimizer before a run starts.
 */
import { de } from './de.js';
import { ga } from './ga.js';
import { openAiEs } from './openai-es.js';
import { sepCmaEs } from './sep-cma-es.js';
import type { JsonValue, OptimizerAlgorithm } from './types.js';

/**
 * Parameters and state are opaque at the registry level; each algorithm
 * validates its own params with paramsSchema and checks its own state.
 */
export type AnyOptimizer = OptimizerAlgorithm<unknown, JsonValue>;

const registry = new Map<string, AnyOptimizer>();

/** Live, read-only view of the registered optimisers, in registration order. */
export const optimizers: ReadonlyMap<string, AnyOptimizer> = registry;

/** Adds an optimiser; an id can be registered only once. */
export function registerOptimizer(alg: AnyOptimizer): void {
  if (typeof alg.id !== 'string' || alg.id.length === 0) throw new Error('registerOptimizer: optimiser id must be a non-empty string');
  if (registry.has(alg.id)) throw new Error(`registerOptimizer: optimiser "${alg.id}" is already registered`);
  registry.set(alg.id, alg);
}

/** The optimiser with this id; the error lists the known ids. */
export function getOptimizer(id: string): AnyOptimizer {
  const alg = registry.get(id);
  if (alg === undefined) {
    throw new Error(`unknown optimiser "${id}"; known optimisers: ${[...registry.keys()].join(', ')}`);
  }
  return alg;
}

registerOptimizer(ga);
registerOptimizer(de);
registerOptimizer(openAiEs);
registerOptimizer(sepCmaEs);
