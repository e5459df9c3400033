import { describe, expect, it } from 'vitest';
import { compileDotWat } from '../../../scripts/wasm-compile.js';
import { base64ToBytes } from '../genome.js';
import { DOT_WASM_BASE64 } from './dot-wasm.js';

describe('dot-wasm.ts', () => {
  it('holds the compilation of dot.wat (run pnpm --filter @crowdanim/core wasm:build after editing it)', async () => {
    expect(Array.from(base64ToBytes(DOT_WASM_BASE64))).toEqual(Array.from(await compileDotWat()));
  });
});
