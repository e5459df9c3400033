// Genome and the genome base64 codec are exported from controller/genome.ts; not repeated here.
export type { JsonValue, OptimizerAlgorithm, OptimizerInit } from './types.js';
export { optimizers, getOptimizer, registerOptimizer } from './registry.js';
export type { AnyOptimizer } from './registry.js';
export { ga, gaParamsSchema } from './ga.js';
export type { GaParams, GaState } from './ga.js';
export { de, deParamsSchema } from './de.js';
export type { DeParams, DeState } from './de.js';
export { openAiEs, openAiEsParamsSchema } from './openai-es.js';
export type { OpenAiEsParams, OpenAiEsState, OpenAiEsStrategy } from './openai-es.js';
export { sepCmaEs, sepCmaEsParamsSchema } from './sep-cma-es.js';
export type { SepCmaEsParams, SepCmaEsState, SepCmaEsStrategy } from './sep-cma-es.js';
export type { JsonFitness, PopulationState } from './encoding.js';
