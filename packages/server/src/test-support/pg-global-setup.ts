/**
 * vitest globalSetup of the `postgres` project: one PostgreSQL server for
 * the whole run (each test app gets a schema of its own on it), stopped at
 * the end. Its URL reaches the test files as inject('pgUrl').
 */
import type { TestProject } from 'vitest/node';
import { startPostgres } from './postgres-server.js';

declare module 'vitest' {
  export interface ProvidedContext {
    pgUrl: string;
  }
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  const server = await startPostgres();
  project.provide('pgUrl', server.url);
  return () => server.stop();
}
