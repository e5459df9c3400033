import { tanhFloat32 } from '../math/tanh32.js';
import type { Genome } from './genome.js';
import type { NetworkLayout } from './layout.js';
import { SimdDot } from './simd-dot.js';

/**
 * tfjs's cpu BatchMatMul sums products in doubles over blocks of this many
 * shared-dimension entries and adds each block's sum into a float32 result.
 * Reproducing that rounding exactly is what makes this kernel bit-identical
 * to the tfjs model.
 */
export const TFJS_CPU_BLOCK_SIZE = 48;

/**
 * A forward pass in plain TypeScript, bit-identical to the tfjs Dense stack
 * of tfjs-model.ts (matMul, then bias add, then tanh, each rounded to
 * float32 as the tfjs cpu backend does), and about twenty times faster for
 * these small networks because it has no per-call overhead.
 *
 * The sums run in WebAssembly SIMD where it is available (simd-dot.ts,
 * the same additions in the same order, lane by lane), else in JavaScript;
 * both give the same bits, and the tests check both against tfjs.
 *
 * One instance per layout; it owns its scratch buffers, so it allocates
 * nothing per call and is not re-entrant.
 */
export class ControllerKernel {
  readonly layout: NetworkLayout;
  private readonly activations: Float32Array[];
  /** Each layer's kernel, unit-major (unit u's weights contiguous), as doubles; rebuilt when the genome changes (JavaScript sums only). */
  private readonly transposed: Float64Array[];
  private readonly simd: SimdDot | undefined;
  private transposedFrom: Genome | undefined;

  /** `simd: false` sums in JavaScript even where WebAssembly SIMD runs (default true: use it when it does). */
  constructor(layout: NetworkLayout, options: { simd?: boolean } = {}) {
    this.layout = layout;
    this.activations = layout.sizes.map((size) => new Float32Array(size));
    this.simd = options.simd === false ? undefined : SimdDot.create(layout);
    this.transposed = this.simd ? [] : layout.layers.map((layer) => new Float64Array(layer.inputs * layer.units));
  }

  /** Whether the sums run in WebAssembly SIMD. */
  get usesSimd(): boolean {
    return this.simd !== undefined;
  }

  /**
   * Lays the genome's weights out unit-major (pair-interleaved in
   * WebAssembly memory on the SIMD path), so each unit's sum runs over
   * contiguous memory in a register. An episode calls this once (a genome
   * array may be refilled in place between episodes); forward does it when
   * handed another array.
   */
  load(genome: Genome): void {
    const layers = this.layout.layers;
    if (this.simd) {
      this.loadSimd(genome, this.simd);
      return;
    }
    for (let l = 0; l < layers.length; l++) {
      const { inputs, units, kernelOffset } = layers[l]!;
      const t = this.transposed[l]!;
      for (let k = 0; k < inputs; k++) {
        const row = kernelOffset + k * units;
        for (let u = 0; u < units; u++) t[u * inputs + k] = genome[row + u]!;
      }
    }
    this.transposedFrom = genome;
  }

  /** Unit pairs interleaved (simd-dot.ts): pair p's entry k holds units 2p and 2p+1; an odd layer's last lane is 0. */
  private loadSimd(genome: Genome, simd: SimdDot): void {
    const { f64, weightOffsets } = simd;
    const layers = this.layout.layers;
    for (let l = 0; l < layers.length; l++) {
      const { inputs, units, kernelOffset } = layers[l]!;
      const base = weightOffsets[l]! / 8;
      const pairs = (units + 1) >> 1;
      for (let p = 0; p < pairs; p++) {
        for (let k = 0; k < inputs; k++) {
          const row = kernelOffset + k * units;
          const at = base + (p * inputs + k) * 2;
          f64[at] = genome[row + 2 * p]!;
          f64[at + 1] = 2 * p + 1 < units ? genome[row + 2 * p + 1]! : 0;
        }
      }
    }
    this.transposedFrom = genome;
  }

  /** The input buffer to fill before `forward` (values are rounded to float32 on write). */
  get input(): Float32Array {
    return this.activations[0]!;
  }

  /**
   * Runs the network on `input`; returns the output buffer (reused by the
   * next call). The weights laid out by load() are reused while `genome` is
   * the same array: after changing an array in place, call load() again.
   */
  forward(genome: Genome): Float32Array {
    if (this.transposedFrom !== genome) this.load(genome);
    if (this.simd) return this.forwardSimd(genome, this.simd);
    const layers = this.layout.layers;
    for (let l = 0; l < layers.length; l++) {
      const { inputs, units, biasOffset } = layers[l]!;
      const x = this.activations[l]!;
      const y = this.activations[l + 1]!;
      const t = this.transposed[l]!;
      y.fill(0);
      // tfjs's order: per block of the shared dimension, a double sum from 0
      // with k ascending, added into the float32 result (each store rounds).
      // Four units run side by side: four independent addition chains, each
      // in exactly that order, so the result is the same and twice as fast.
      for (let k0 = 0; k0 < inputs; k0 += TFJS_CPU_BLOCK_SIZE) {
        const kEnd = k0 + TFJS_CPU_BLOCK_SIZE < inputs ? k0 + TFJS_CPU_BLOCK_SIZE : inputs;
        let u = 0;
        for (; u + 3 < units; u += 4) {
          const w0 = u * inputs;
          const w1 = w0 + inputs;
          const w2 = w1 + inputs;
          const w3 = w2 + inputs;
          let s0 = 0;
          let s1 = 0;
          let s2 = 0;
          let s3 = 0;
          for (let k = k0; k < kEnd; k++) {
            const xk = x[k]!;
            s0 += xk * t[w0 + k]!;
            s1 += xk * t[w1 + k]!;
            s2 += xk * t[w2 + k]!;
            s3 += xk * t[w3 + k]!;
          }
          y[u] = y[u]! + s0;
          y[u + 1] = y[u + 1]! + s1;
          y[u + 2] = y[u + 2]! + s2;
          y[u + 3] = y[u + 3]! + s3;
        }
        for (; u < units; u++) {
          const w = u * inputs;
          let sum = 0;
          for (let k = k0; k < kEnd; k++) sum += x[k]! * t[w + k]!;
          y[u] = y[u]! + sum;
        }
      }
      addBiasAndSquash(y, genome, biasOffset, units);
    }
    return this.activations[layers.length]!;
  }

  private forwardSimd(genome: Genome, simd: SimdDot): Float32Array {
    const { f64, dot, weightOffsets, inputOffset, sumOffset } = simd;
    const inputAt = inputOffset / 8;
    const sumAt = sumOffset / 8;
    const layers = this.layout.layers;
    for (let l = 0; l < layers.length; l++) {
      const { inputs, units, biasOffset } = layers[l]!;
      const x = this.activations[l]!;
      const y = this.activations[l + 1]!;
      for (let k = 0; k < inputs; k++) f64[inputAt + k] = x[k]!;
      y.fill(0);
      const pairs = (units + 1) >> 1;
      // The same blocks as above: each block's double sums added into the float32 result.
      for (let k0 = 0; k0 < inputs; k0 += TFJS_CPU_BLOCK_SIZE) {
        dot(inputOffset, weightOffsets[l]!, sumOffset, k0, k0 + TFJS_CPU_BLOCK_SIZE < inputs ? k0 + TFJS_CPU_BLOCK_SIZE : inputs, pairs, inputs);
        for (let u = 0; u < units; u++) y[u] = y[u]! + f64[sumAt + u]!;
      }
      addBiasAndSquash(y, genome, biasOffset, units);
    }
    return this.activations[layers.length]!;
  }
}

/** tfjs's bias add, then tanh, each rounded to float32 on store. */
function addBiasAndSquash(y: Float32Array, genome: Genome, biasOffset: number, units: number): void {
  for (let u = 0; u < units; u++) {
    y[u] = y[u]! + genome[biasOffset + u]!;
    y[u] = tanhFloat32(y[u]!);
  }
}
