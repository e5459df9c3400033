import type { Genome } from '../controller/genome.js';
import type { NetworkLayout } from '../controller/layout.js';
import type { ObservationPreset } from '../observation/observation.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import type { BodyPlan } from './body-plan.js';

/**
 * The left–right mirror of a controller's world: which observation entry
 * the mirror image of a state puts where, and which output drives the
 * mirrored joint. A controller is symmetric when, shown the mirrored state,
 * it answers the mirrored action: π(M·s) = M'·π(s). The `asymmetry` prior
 * measures how far it is from that, step by step (Yu, Turk & Liu 2018,
 * "Learning symmetric and low-energy locomotion", their mirror symmetry
 * loss), without knowing the gait's period.
 *
 * In a 2D sagittal character the mirrored bodies move in the same plane, so
 * mirroring swaps entries and flips no sign, except the gait clock: the
 * mirror of a state half a cycle later, so its sin and cos change sign.
 */
export interface MirrorMaps {
  /** mirrored[i] = sign[i] · state[source[i]]. */
  source: Int32Array;
  sign: Float32Array;
  /** Output j's mirror: the output of the joint that mirrors joint j (itself for a centre joint). */
  action: Int32Array;
}

const swapMap = (count: number, pairs: readonly [number, number][]): Int32Array => {
  const map = Int32Array.from({ length: count }, (_, i) => i);
  for (const [l, r] of pairs) {
    map[l] = r;
    map[r] = l;
  }
  return map;
};

export function mirrorMaps(spec: SkeletonSpec, preset: ObservationPreset, plan: BodyPlan): MirrorMaps {
  const bodies = swapMap(spec.bodies.length, plan.bodyPairs);
  const joints = swapMap(spec.joints.length, plan.jointPairs);
  const footIndex = new Map(spec.feet.map((name, f) => [spec.bodies.findIndex((b) => b.name === name), f]));
  const feet = Int32Array.from(spec.feet, (_, f) => f);
  for (const [l, r] of plan.bodyPairs) {
    const fl = footIndex.get(l);
    const fr = footIndex.get(r);
    if (fl !== undefined && fr !== undefined) {
      feet[fl] = fr;
      feet[fr] = fl;
    }
  }
  const source: number[] = [];
  const sign: number[] = [];
  const entry = (from: number, s = 1) => {
    source.push(from);
    sign.push(s);
  };
  const B = spec.bodies.length;
  const J = spec.joints.length;
  const F = spec.feet.length;
  if (preset === 'gait') {
    for (let i = 0; i < 5; i++) entry(i);
    for (let j = 0; j < J; j++) for (let k = 0; k < 2; k++) entry(5 + 2 * joints[j]! + k);
    for (let f = 0; f < F; f++) for (let k = 0; k < 3; k++) entry(5 + 2 * J + 3 * feet[f]! + k);
    entry(5 + 2 * J + 3 * F, -1);
    entry(5 + 2 * J + 3 * F + 1, -1);
  } else {
    for (let b = 0; b < B; b++) for (let k = 0; k < 4; k++) entry(4 * bodies[b]! + k);
    entry(4 * B);
    if (preset === 'extended') {
      const base = 4 * B + 1;
      for (let b = 0; b < B; b++) entry(base + bodies[b]!);
      for (let j = 0; j < J; j++) entry(base + B + joints[j]!);
      for (let f = 0; f < F; f++) entry(base + B + J + feet[f]!);
    }
  }
  return { source: Int32Array.from(source), sign: Float32Array.from(sign), action: joints };
}

/** The mirror image of a network's parameters: (M·θ)[i] = sign[i] · θ[index[i]]. */
export interface GenomeMirror {
  index: Int32Array;
  sign: Float32Array;
}

/**
 * The parameters of the mirror-image network: the network that answers the
 * mirrored state with what this one answers the state, mirrored. A network
 * equal to its own mirror image is symmetric (π(M·s) = M'·π(s)) whatever its
 * weights. Hidden units are paired, 2i with 2i + 1 (an odd layer's last unit
 * with itself), so a layer's mirror is the swap of each pair; outputs beyond
 * the joints (the adaptive clock's) are their own mirror.
 *
 * For a layer with input mirror (source, sign) and output mirror `out`,
 * M·W[k][u] = sign[k] · W[source[k]][out[u]] and M·b[u] = b[out[u]].
 */
export function genomeMirror(layout: NetworkLayout, maps: MirrorMaps): GenomeMirror {
  const index = new Int32Array(layout.genomeLength);
  const sign = new Float32Array(layout.genomeLength);
  let inSource: ArrayLike<number> = maps.source;
  let inSign: ArrayLike<number> = maps.sign;
  layout.layers.forEach((layer, l) => {
    const last = l === layout.layers.length - 1;
    const pairedUnit = (u: number) => ((u ^ 1) < layer.units ? u ^ 1 : u);
    const out = Int32Array.from({ length: layer.units }, (_, u) => (!last ? pairedUnit(u) : u < maps.action.length ? maps.action[u]! : u));
    for (let k = 0; k < layer.inputs; k++) {
      for (let u = 0; u < layer.units; u++) {
        index[layer.kernelOffset + k * layer.units + u] = layer.kernelOffset + inSource[k]! * layer.units + out[u]!;
        sign[layer.kernelOffset + k * layer.units + u] = inSign[k]!;
      }
    }
    for (let u = 0; u < layer.units; u++) {
      index[layer.biasOffset + u] = layer.biasOffset + out[u]!;
      sign[layer.biasOffset + u] = 1;
    }
    inSource = out;
    inSign = new Float32Array(layer.units).fill(1);
  });
  return { index, sign };
}

/** The symmetric part of a genome, (θ + M·θ) / 2: a network that is its own mirror image. */
export function symmetrize(genome: Genome, mirror: GenomeMirror): Genome {
  const out = new Float32Array(genome.length);
  for (let i = 0; i < genome.length; i++) out[i] = (genome[i]! + mirror.sign[i]! * genome[mirror.index[i]!]!) / 2;
  return out;
}
