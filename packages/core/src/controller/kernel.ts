import { tanh } from '../math/detmath.js';
import type { Genome } from './genome.js';
import type { NetworkLayout } from './layout.js';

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
 * One instance per layout; it owns its scratch buffers, so it allocates
 * nothing per call and is not re-entrant.
 */
export class ControllerKernel {
  readonly layout: NetworkLayout;
  private readonly activations: Float32Array[];
  private readonly sums: Float64Array;

  constructor(layout: NetworkLayout) {
    this.layout = layout;
    this.activations = layout.sizes.map((size) => new Float32Array(size));
    this.sums = new Float64Array(Math.max(...layout.sizes));
  }

  /** The input buffer to fill before `forward` (values are rounded to float32 on write). */
  get input(): Float32Array {
    return this.activations[0]!;
  }

  /** Runs the network on `input`; returns the output buffer (reused by the next call). */
  forward(genome: Genome): Float32Array {
    const sums = this.sums;
    const layers = this.layout.layers;
    for (let l = 0; l < layers.length; l++) {
      const { inputs, units, kernelOffset, biasOffset } = layers[l]!;
      const x = this.activations[l]!;
      const y = this.activations[l + 1]!;
      y.fill(0);
      for (let k0 = 0; k0 < inputs; k0 += TFJS_CPU_BLOCK_SIZE) {
        const kEnd = Math.min(k0 + TFJS_CPU_BLOCK_SIZE, inputs);
        sums.fill(0, 0, units);
        for (let k = k0; k < kEnd; k++) {
          const xk = x[k]!;
          const row = kernelOffset + k * units;
          for (let u = 0; u < units; u++) sums[u] = sums[u]! + xk * genome[row + u]!;
        }
        for (let u = 0; u < units; u++) y[u] = y[u]! + sums[u]!;
      }
      for (let u = 0; u < units; u++) {
        // y is a Float32Array: each store rounds, as tfjs's add and tanh kernels do.
        y[u] = y[u]! + genome[biasOffset + u]!;
        y[u] = tanh(y[u]!);
      }
    }
    return this.activations[layers.length]!;
  }
}
