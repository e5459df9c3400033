import { base64ToBytes } from './genome.js';
import type { NetworkLayout } from './layout.js';
import { DOT_WASM_BASE64 } from './wasm/dot-wasm.js';

type DotFunction = (x: number, w: number, out: number, k0: number, kEnd: number, pairs: number, inputs: number) => void;

/** What this file uses of the WebAssembly API (core is built without the DOM's and Node's type libraries). */
interface WasmModule {
  readonly kind?: 'module';
}
interface WasmApi {
  validate(bytes: Uint8Array): boolean;
  Module: new (bytes: Uint8Array) => WasmModule;
  Memory: new (descriptor: { initial: number }) => { buffer: ArrayBuffer };
  Instance: new (module: WasmModule, imports: Record<string, Record<string, unknown>>) => { exports: Record<string, unknown> };
}
const wasm = (globalThis as { WebAssembly?: WasmApi }).WebAssembly;

let compiled: WasmModule | null | undefined;

/**
 * The module of wasm/dot.wat, compiled once per thread; null where
 * WebAssembly or its SIMD is missing or a content security policy forbids
 * compiling (the kernel then sums in JavaScript, to the same bits).
 */
function dotModule(): WasmModule | null {
  if (compiled !== undefined) return compiled;
  try {
    const bytes = base64ToBytes(DOT_WASM_BASE64);
    compiled = wasm && wasm.validate(bytes) ? new wasm.Module(bytes) : null;
  } catch {
    compiled = null;
  }
  return compiled;
}

/**
 * A layout's weights and activations in WebAssembly memory, and the SIMD
 * sums over them (two lanes of doubles, four units side by side): the
 * walker controller's sums take about 2 µs instead of 3.8 in the
 * JavaScript loop, which pays a bounds check per load. Byte offsets into
 * the memory: each layer's pair-interleaved kernel, then the input doubles,
 * then the sums. One memory per kernel (a kernel holds one genome's
 * weights).
 */
export class SimdDot {
  readonly f64: Float64Array;
  readonly weightOffsets: number[];
  readonly inputOffset: number;
  readonly sumOffset: number;
  readonly dot: DotFunction;

  private constructor(api: WasmApi, module: WasmModule, layout: NetworkLayout) {
    let bytes = 0;
    this.weightOffsets = layout.layers.map((layer) => {
      const offset = bytes;
      bytes += ((layer.units + 1) >> 1) * layer.inputs * 16;
      return offset;
    });
    // Whole f64x2 slots (16 bytes), so every v128 access is 16-byte aligned; an odd layer's last pair has a second, unused lane.
    const slots = (Math.max(...layout.sizes) + 1) >> 1;
    this.inputOffset = bytes;
    bytes += slots * 16;
    this.sumOffset = bytes;
    bytes += slots * 16;
    const memory = new api.Memory({ initial: Math.max(1, Math.ceil(bytes / 65536)) });
    const instance = new api.Instance(module, { env: { memory } });
    this.dot = instance.exports.dot as DotFunction;
    this.f64 = new Float64Array(memory.buffer);
  }

  /** Undefined where the module cannot run here. */
  static create(layout: NetworkLayout): SimdDot | undefined {
    const module = dotModule();
    if (!module || !wasm) return undefined;
    try {
      return new SimdDot(wasm, module, layout);
    } catch {
      return undefined;
    }
  }
}
