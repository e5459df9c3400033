// Vitest setup (vitest.config.ts): a test fails when an answer it got broke the contract (contract-check.ts).
import { afterEach, expect } from 'vitest';
import { takeContractViolations } from './contract-check.js';

afterEach(() => {
  expect(takeContractViolations(), 'answers that break the HTTP contract (core/src/api)').toEqual([]);
});
