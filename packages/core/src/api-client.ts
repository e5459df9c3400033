// Entry point @crowdanim/core/api-client: the typed API client alone, with no
// schema at run time (the rating page's bundle stays small).
export * from './api/client.js';
export type * from './api/contract.js';
export type { OperationId } from './api/routes.js';
export * from './api/enums.js';
