import { describe, expect, it } from 'vitest';
import { createRng } from '../rng/factory.js';
import { gaussian } from '../rng/gaussian.js';
import { randomGenome } from './genome.js';
import { ControllerKernel } from './kernel.js';
import { networkLayout } from './layout.js';
import { buildTfjsModel, exportController, initTfjs, setTfjsWeights, tfjsForward } from './tfjs-model.js';

describe('plain kernel = tfjs model, bit for bit', () => {
  it.each([
    ['paper walker', [21, 30, 30, 30, 4], true],
    ['wide layers cross tfjs\'s 48-entry matMul blocks', [33, 100, 256, 7], true],
    ['no hidden layer, odd unit counts', [9, 3], true],
    ['paper walker', [21, 30, 30, 30, 4], false],
    ['wide layers cross tfjs\'s 48-entry matMul blocks', [33, 100, 256, 7], false],
    ['no hidden layer, odd unit counts', [9, 3], false],
    ['a lone last pair with an empty lane, one output', [50, 5, 1], true],
    ['a lone last pair with an empty lane, one output', [50, 5, 1], false],
  ])('%s (%j), WebAssembly SIMD sums: %s', async (_name, sizes, simd) => {
    const tf = await initTfjs();
    const layout = networkLayout(sizes);
    const rng = createRng('seeded', 7);
    const kernel = new ControllerKernel(layout, { simd });
    // Node 20 runs WebAssembly SIMD: the fast path is the one under test here.
    expect(kernel.usesSimd).toBe(simd);
    const model = buildTfjsModel(layout);
    let compared = 0;
    for (let g = 0; g < 8; g++) {
      const genome = randomGenome(layout, rng);
      // Large weights drive tanh into saturation as well as its linear part.
      for (let i = 0; i < genome.length; i++) genome[i] = genome[i]! * (1 + 3 * rng.next()) + 0.1 * gaussian(rng);
      setTfjsWeights(model, layout, genome);
      for (let trial = 0; trial < 16; trial++) {
        const input = Float32Array.from({ length: layout.sizes[0]! }, () => rng.next());
        kernel.input.set(input);
        const plain = kernel.forward(genome);
        const reference = tfjsForward(model, input);
        expect(Array.from(plain)).toEqual(Array.from(reference));
        compared += plain.length;
      }
    }
    expect(compared).toBeGreaterThan(0);
    expect(tf.getBackend()).toBe('cpu');
    model.dispose();
  });

  it('exports a tfjs LayersModel that loads back and computes the same outputs', async () => {
    const tf = await initTfjs();
    const layout = networkLayout([21, 30, 4]);
    const genome = randomGenome(layout, createRng('seeded', 3));
    const exported = await exportController(layout, genome);
    expect(exported.modelJson.format).toBe('layers-model');
    expect(exported.weights.length).toBe(layout.genomeLength * 4);
    const loaded = await tf.loadLayersModel(
      tf.io.fromMemory({
        modelTopology: exported.modelJson.modelTopology,
        weightSpecs: exported.modelJson.weightsManifest[0]!.weights,
        weightData: exported.weights.slice().buffer,
      }),
    );
    const input = Float32Array.from({ length: 21 }, (_, i) => i / 21);
    const kernel = new ControllerKernel(layout);
    kernel.input.set(input);
    expect(Array.from(tfjsForward(loaded, input))).toEqual(Array.from(kernel.forward(genome)));
  });
});
