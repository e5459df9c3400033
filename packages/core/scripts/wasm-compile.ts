import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import wabtInit from 'wabt';

/** The WebAssembly text of the kernel's sums, and the generated module file. */
export const DOT_WAT = fileURLToPath(new URL('../src/controller/wasm/dot.wat', import.meta.url));
export const DOT_WASM_TS = fileURLToPath(new URL('../src/controller/wasm/dot-wasm.ts', import.meta.url));

/** dot.wat compiled with wabt (a development tool: Node only, never bundled). */
export async function compileDotWat(): Promise<Uint8Array> {
  const wabt = await wabtInit();
  const module = wabt.parseWat(DOT_WAT, readFileSync(DOT_WAT, 'utf8'), { simd: true });
  try {
    module.validate();
    return new Uint8Array(module.toBinary({}).buffer);
  } finally {
    module.destroy();
  }
}
