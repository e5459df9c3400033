// Entry point @crowdanim/core/api: the HTTP API's contract (zod schemas of
// every request and answer, the route table, the OpenAPI document made of
// them, the answer check) and the typed client. A page that only calls the
// API imports @crowdanim/core/api-client instead (no schemas at run time).
export * from './api/enums.js';
export * from './api/errors.js';
export * from './api/requests.js';
export * from './api/responses.js';
export * from './api/routes.js';
export * from './api/answers.js';
export * from './api/openapi.js';
export * from './api/client.js';
export type * from './api/contract.js';
