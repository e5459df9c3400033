import * as tf from '@tensorflow/tfjs';
import { tanh } from '../math/detmath.js';
import type { Genome } from './genome.js';
import type { NetworkLayout } from './layout.js';

/**
 * The controller as a tfjs LayersModel: the network's definition of record,
 * the reference forward pass the plain kernel is tested against, and the
 * format a controller is exported in.
 *
 * tfjs's own cpu Tanh kernel calls Math.tanh, whose last bit differs between
 * engines; it is replaced by the deterministic tanh of math/detmath.ts.
 */

let ready: Promise<typeof tf> | undefined;

/** Selects the cpu backend with the deterministic Tanh kernel; idempotent. */
export function initTfjs(): Promise<typeof tf> {
  ready ??= (async () => {
    // PROD silences tfjs's "install tfjs-node" hint in Node and skips debug checks.
    tf.env().set('PROD', true);
    installDeterministicTanh();
    await tf.setBackend('cpu');
    await tf.ready();
    return tf;
  })();
  return ready;
}

function installDeterministicTanh(): void {
  if (tf.getKernel('Tanh', 'cpu') !== undefined) tf.unregisterKernel('Tanh', 'cpu');
  tf.registerKernel({
    kernelName: 'Tanh',
    backendName: 'cpu',
    kernelFunc: ({ inputs, backend }) => {
      const x = (inputs as { x: tf.TensorInfo }).x;
      const cpu = backend as unknown as {
        data: { get(id: object): { values: Float32Array } };
        makeTensorInfo(shape: number[], dtype: tf.DataType, values: Float32Array): tf.TensorInfo;
      };
      const values = cpu.data.get(x.dataId).values;
      const out = new Float32Array(values.length);
      for (let i = 0; i < values.length; i++) out[i] = tanh(values[i]!);
      return cpu.makeTensorInfo(x.shape, 'float32', out);
    },
  });
}

/** Builds the tfjs model for a layout and loads a genome into it. Call initTfjs() first. */
export function buildTfjsModel(layout: NetworkLayout, genome?: Genome): tf.Sequential {
  const model = tf.sequential();
  layout.layers.forEach((layer, l) => {
    model.add(
      tf.layers.dense({
        units: layer.units,
        activation: 'tanh',
        useBias: true,
        // Weights are set from the genome; the initialiser only fixes shapes.
        kernelInitializer: 'zeros',
        ...(l === 0 ? { inputShape: [layer.inputs] } : {}),
      }),
    );
  });
  if (genome) setTfjsWeights(model, layout, genome);
  return model;
}

export function setTfjsWeights(model: tf.LayersModel, layout: NetworkLayout, genome: Genome): void {
  const tensors = layout.layers.flatMap((layer) => [
    tf.tensor2d(genome.subarray(layer.kernelOffset, layer.biasOffset), [layer.inputs, layer.units]),
    tf.tensor1d(genome.subarray(layer.biasOffset, layer.biasOffset + layer.units)),
  ]);
  model.setWeights(tensors);
  tf.dispose(tensors);
}

/** The reference forward pass: tfjs `predict` on one input row. */
export function tfjsForward(model: tf.LayersModel, input: Float32Array): Float32Array {
  return tf.tidy(() => {
    const output = model.predict(tf.tensor2d(input, [1, input.length])) as tf.Tensor;
    return output.dataSync() as Float32Array;
  });
}

/** The artefacts of `model.save`: model.json content and the weights file. */
export interface ExportedController {
  modelJson: {
    modelTopology: object;
    format: 'layers-model';
    generatedBy: string;
    convertedBy: null;
    weightsManifest: { paths: string[]; weights: tf.io.WeightsManifestEntry[] }[];
  };
  weights: Uint8Array;
}

/** Exports a controller in the tfjs LayersModel format (`tf.loadLayersModel` reads it back). */
export async function exportController(layout: NetworkLayout, genome: Genome, weightsFile = 'weights.bin'): Promise<ExportedController> {
  await initTfjs();
  const model = buildTfjsModel(layout, genome);
  let saved: tf.io.ModelArtifacts | undefined;
  await model.save(
    tf.io.withSaveHandler(async (artifacts) => {
      saved = artifacts;
      return { modelArtifactsInfo: { dateSaved: new Date(0), modelTopologyType: 'JSON' } };
    }),
  );
  model.dispose();
  if (!saved?.modelTopology || !saved.weightSpecs || !saved.weightData) throw new Error('tfjs did not produce model artefacts');
  const data = saved.weightData;
  const buffers = Array.isArray(data) ? data : [data];
  const total = buffers.reduce((n, b) => n + b.byteLength, 0);
  const weights = new Uint8Array(total);
  let offset = 0;
  for (const b of buffers) {
    weights.set(new Uint8Array(b), offset);
    offset += b.byteLength;
  }
  return {
    modelJson: {
      modelTopology: saved.modelTopology as object,
      format: 'layers-model',
      generatedBy: `TensorFlow.js tfjs-layers v${tf.version.tfjs}`,
      convertedBy: null,
      weightsManifest: [{ paths: [weightsFile], weights: saved.weightSpecs }],
    },
    weights,
  };
}
