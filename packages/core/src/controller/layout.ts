/**
 * The network's shape and the Genome's layout.
 *
 * A controller is a fully connected feed-forward network with tanh on every
 * layer (the outputs, in [-1, 1], are scaled by each joint's torque limit).
 * Its Genome is one Float32Array holding, layer after layer from the input
 * side, first the kernel then the bias:
 *
 *   for layer l with `inputs` rows and `units` columns:
 *     kernel[l]  inputs * units values, row-major: kernel[i * units + u]
 *                is the weight from input i to unit u (tfjs Dense kernel order)
 *     bias[l]    units values
 *
 * so genome length = sum over layers of (inputs + 1) * units. The order is
 * exactly tfjs's `model.getWeights()` order, which lets the tfjs model and
 * the plain kernel share one genome.
 */
export interface LayerLayout {
  readonly inputs: number;
  readonly units: number;
  /** Offset of kernel[0] in the genome. */
  readonly kernelOffset: number;
  /** Offset of bias[0] in the genome. */
  readonly biasOffset: number;
}

export interface NetworkLayout {
  /** [inputs, ...hidden, outputs]. */
  readonly sizes: readonly number[];
  readonly layers: readonly LayerLayout[];
  readonly genomeLength: number;
}

export function networkLayout(sizes: readonly number[]): NetworkLayout {
  if (sizes.length < 2) throw new Error('a network needs at least an input and an output size');
  for (const size of sizes) {
    if (!Number.isInteger(size) || size < 1) throw new Error(`layer sizes must be positive integers, got ${size}`);
  }
  const layers: LayerLayout[] = [];
  let offset = 0;
  for (let l = 1; l < sizes.length; l++) {
    const inputs = sizes[l - 1]!;
    const units = sizes[l]!;
    layers.push({ inputs, units, kernelOffset: offset, biasOffset: offset + inputs * units });
    offset += (inputs + 1) * units;
  }
  return { sizes: [...sizes], layers, genomeLength: offset };
}

/** "21:30:30:30:4", the paper's notation. */
export function describeLayout(layout: NetworkLayout): string {
  return layout.sizes.join(':');
}
