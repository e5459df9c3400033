import type { Rng } from '../rng/types.js';
import { sqrt } from '../math/detmath.js';
import type { NetworkLayout } from './layout.js';

/** A flat vector of network weights, in the order of layout.ts. */
export type Genome = Float32Array;

const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
const DECODE = new Int16Array(128).fill(-1);
for (let i = 0; i < ALPHABET.length; i++) DECODE[ALPHABET.charCodeAt(i)] = i;

const ALPHABET_CODES = Uint8Array.from(ALPHABET, (c) => c.charCodeAt(0));
const PAD = 61; // '='
const ascii = new TextDecoder('utf-8');

/**
 * Standard base64 (RFC 4648, with padding) of bytes; no DOM or Node APIs.
 * Writes character codes into a byte buffer and decodes it once: building
 * the string piece by piece was most of an optimiser generation's cost.
 */
export function bytesToBase64(bytes: Uint8Array): string {
  const out = new Uint8Array(Math.ceil(bytes.length / 3) * 4);
  let o = 0;
  let i = 0;
  for (; i + 2 < bytes.length; i += 3) {
    const n = (bytes[i]! << 16) | (bytes[i + 1]! << 8) | bytes[i + 2]!;
    out[o++] = ALPHABET_CODES[n >>> 18]!;
    out[o++] = ALPHABET_CODES[(n >>> 12) & 63]!;
    out[o++] = ALPHABET_CODES[(n >>> 6) & 63]!;
    out[o++] = ALPHABET_CODES[n & 63]!;
  }
  const rest = bytes.length - i;
  if (rest > 0) {
    const n = (bytes[i]! << 16) | (rest === 2 ? bytes[i + 1]! << 8 : 0);
    out[o++] = ALPHABET_CODES[n >>> 18]!;
    out[o++] = ALPHABET_CODES[(n >>> 12) & 63]!;
    out[o++] = rest === 2 ? ALPHABET_CODES[(n >>> 6) & 63]! : PAD;
    out[o++] = PAD;
  }
  return ascii.decode(out);
}

export function base64ToBytes(text: string): Uint8Array {
  const clean = text.replace(/=+$/, '');
  if (clean.length % 4 === 1) throw new Error('invalid base64: wrong length');
  const bytes = new Uint8Array(Math.floor((clean.length * 3) / 4));
  let bits = 0;
  let value = 0;
  let o = 0;
  for (let i = 0; i < clean.length; i++) {
    const code = clean.charCodeAt(i);
    const digit = code < 128 ? DECODE[code]! : -1;
    if (digit < 0) throw new Error(`invalid base64: unexpected character at ${i}`);
    value = (value << 6) | digit;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes[o++] = (value >>> bits) & 0xff;
    }
  }
  return bytes;
}

/** Little-endian float32 bytes, whatever the platform's byte order. */
export function genomeToBytes(genome: Genome): Uint8Array {
  const bytes = new Uint8Array(genome.length * 4);
  const view = new DataView(bytes.buffer);
  for (let i = 0; i < genome.length; i++) view.setFloat32(i * 4, genome[i]!, true);
  return bytes;
}

export function bytesToGenome(bytes: Uint8Array): Genome {
  if (bytes.length % 4 !== 0) throw new Error(`a genome is whole float32 values; got ${bytes.length} bytes`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const genome = new Float32Array(bytes.length / 4);
  for (let i = 0; i < genome.length; i++) genome[i] = view.getFloat32(i * 4, true);
  return genome;
}

export const encodeGenome = (genome: Genome): string => bytesToBase64(genomeToBytes(genome));
export const decodeGenome = (base64: string): Genome => bytesToGenome(base64ToBytes(base64));

/**
 * Glorot-uniform weights (limit sqrt(6 / (inputs + units))) and zero biases,
 * drawn from the run's Rng, never from tfjs's unseeded initialisers.
 * Draw order: layer by layer, kernel entries in genome order.
 */
export function randomGenome(layout: NetworkLayout, rng: Rng): Genome {
  const genome = new Float32Array(layout.genomeLength);
  for (const layer of layout.layers) {
    const limit = sqrt(6 / (layer.inputs + layer.units));
    const end = layer.kernelOffset + layer.inputs * layer.units;
    for (let i = layer.kernelOffset; i < end; i++) genome[i] = (2 * rng.next() - 1) * limit;
  }
  return genome;
}

/** Throws a clear error for a genome that does not fit the network or holds NaN or infinities. */
export function checkGenome(genome: Genome, layout: NetworkLayout): void {
  if (genome.length !== layout.genomeLength) {
    throw new Error(
      `genome has ${genome.length} values but the network ${layout.sizes.join(':')} needs ${layout.genomeLength}`,
    );
  }
  for (let i = 0; i < genome.length; i++) {
    if (!Number.isFinite(genome[i]!)) throw new Error(`genome value ${i} is ${genome[i]}, not a finite number`);
  }
}
